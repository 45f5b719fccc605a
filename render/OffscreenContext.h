#pragma once
// An OpenGL 3.3+ core-profile context with no window and no display: OSMesa (Mesa's
// llvmpipe on the CPU) or EGL on the surfaceless platform. Rendering goes to the
// renderer's own framebuffer objects, never to a default framebuffer.
#include <memory>
#include <string>

#include "render/GlApi.h"

namespace rotorsim {

enum class ContextBackend {
  Auto,     // OSMesa first, EGL surfaceless if OSMesa cannot make a core context
  OSMesa,
  EGL
};

class OffscreenContext {
 public:
  virtual ~OffscreenContext() = default;
  // Makes the context current on the calling thread (one context per render thread).
  virtual void makeCurrent() = 0;
  virtual const char* backendName() const = 0;
  const GlApi& gl() const { return gl_; }
  std::string version() const;   // GL_VERSION, e.g. "4.5 (Core Profile) Mesa 22.3.6"
  std::string renderer() const;  // GL_RENDERER, e.g. "llvmpipe (LLVM 15.0.6, 256 bits)"

 protected:
  GlApi gl_;
};

// Throws std::runtime_error with the reason when no core-profile context can be made.
std::unique_ptr<OffscreenContext> createOsmesaContext();
std::unique_ptr<OffscreenContext> createEglContext();
std::unique_ptr<OffscreenContext> createOffscreenContext(ContextBackend backend = ContextBackend::Auto);

}  // namespace rotorsim
