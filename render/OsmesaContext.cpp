// OSMesa core-profile context. OSMesa needs a client buffer to be current; a tiny one is
// enough because every frame is drawn into the renderer's framebuffer objects.
// GlApi's glcorearb.h first; then osmesa.h, whose GL/gl.h adds only the same 1.1 names.
#include "render/OffscreenContext.h"

#include <GL/osmesa.h>

#include <array>
#include <stdexcept>

namespace rotorsim {
namespace {

void* osmesaProc(const char* name) { return reinterpret_cast<void*>(OSMesaGetProcAddress(name)); }

class OsmesaContext final : public OffscreenContext {
 public:
  OsmesaContext() {
    // Try 4.5 core (Debian 12's Mesa), then 3.3 core: the renderer needs only 3.3.
    for (auto [major, minor] : {std::pair{4, 5}, std::pair{3, 3}}) {
      const int attribs[] = {OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 0,
                             OSMESA_STENCIL_BITS, 0, OSMESA_PROFILE, OSMESA_CORE_PROFILE,
                             OSMESA_CONTEXT_MAJOR_VERSION, major,
                             OSMESA_CONTEXT_MINOR_VERSION, minor, 0};
      context_ = OSMesaCreateContextAttribs(attribs, nullptr);
      if (context_) break;
    }
    if (!context_) throw std::runtime_error("OSMesa: cannot create a 3.3+ core-profile context");
    makeCurrent();
    loadGlApi(gl_, osmesaProc);
  }
  ~OsmesaContext() override { OSMesaDestroyContext(context_); }

  void makeCurrent() override {
    if (!OSMesaMakeCurrent(context_, buffer_.data(), GL_UNSIGNED_BYTE, kSide, kSide))
      throw std::runtime_error("OSMesa: OSMesaMakeCurrent failed");
  }
  const char* backendName() const override { return "osmesa"; }

 private:
  static constexpr int kSide = 4;
  OSMesaContext context_ = nullptr;
  std::array<unsigned char, kSide * kSide * 4> buffer_{};
};

}  // namespace

std::unique_ptr<OffscreenContext> createOsmesaContext() { return std::make_unique<OsmesaContext>(); }

}  // namespace rotorsim
