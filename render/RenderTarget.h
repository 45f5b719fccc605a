#pragma once
// A multisampled framebuffer (colour + depth renderbuffers) and a single-sample one it is
// resolved into before read-back. Read-back flips GL's bottom-up rows to top-down.
#include "render/GlApi.h"
#include "render/Image.h"

namespace rotorsim {

// A single-sample RGBA8 colour renderbuffer of width x height with its framebuffer, left
// bound; throws naming `what` if the framebuffer is incomplete. The resolve and kept-scene
// buffers here, and render/RegionCache's copy of a region.
void makeColorTarget(const GlApi& gl, int width, int height, GLuint& fbo, GLuint& color, const char* what);

class RenderTarget {
 public:
  // samples is clamped to GL_MAX_SAMPLES (4 on llvmpipe); 1 = no multisampling.
  RenderTarget(const GlApi& gl, int width, int height, int samples);
  ~RenderTarget();
  RenderTarget(const RenderTarget&) = delete;
  RenderTarget& operator=(const RenderTarget&) = delete;

  void bind();  // draw into the multisampled buffer, viewport = whole target
  // Resolves the samples and reads the pixels into `out` (resized to width x height).
  void readPixels(Image& out);
  // A copy of the colour buffer as drawn so far (single-sample targets only): a frame whose
  // scene is unchanged restores it and draws only what goes on top (the live panel).
  void keepScene();
  bool restoreScene();  // false when nothing is kept (or the target is multisampled)

  GLuint framebuffer() const { return msFbo_; }  // the one drawn into
  int width() const { return width_; }
  int height() const { return height_; }
  int samples() const { return samples_; }
  int requestedSamples() const { return requested_; }

 private:
  const GlApi& gl_;
  int width_, height_, samples_, requested_;
  GLuint msFbo_ = 0, msColor_ = 0, msDepth_ = 0;
  GLuint resolveFbo_ = 0, resolveColor_ = 0;
  GLuint keptFbo_ = 0, keptColor_ = 0;
  bool kept_ = false;
  std::vector<std::uint8_t> rowBuffer_;
};

}  // namespace rotorsim
