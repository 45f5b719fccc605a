#include "render/RenderTarget.h"

#include <algorithm>
#include <cstring>
#include <stdexcept>
#include <string>

namespace rotorsim {

RenderTarget::RenderTarget(const GlApi& gl, int width, int height, int samples)
    : gl_(gl), width_(width), height_(height), requested_(samples) {
  GLint maxSize = 0, maxSamples = 1;
  gl_.GetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &maxSize);
  gl_.GetIntegerv(GL_MAX_SAMPLES, &maxSamples);
  if (width < 1 || height < 1 || width > maxSize || height > maxSize)
    throw std::runtime_error("render target " + std::to_string(width) + "x" + std::to_string(height) +
                             ": each side must be in [1, " + std::to_string(maxSize) + "] px");
  samples_ = std::clamp(samples, 1, int(maxSamples));
  // One sample: a plain (non-multisampled) buffer, read directly, no resolve.
  const int storageSamples = samples_ > 1 ? samples_ : 0;

  gl_.GenRenderbuffers(1, &msColor_);
  gl_.BindRenderbuffer(GL_RENDERBUFFER, msColor_);
  gl_.RenderbufferStorageMultisample(GL_RENDERBUFFER, storageSamples, GL_RGBA8, width, height);
  gl_.GenRenderbuffers(1, &msDepth_);
  gl_.BindRenderbuffer(GL_RENDERBUFFER, msDepth_);
  gl_.RenderbufferStorageMultisample(GL_RENDERBUFFER, storageSamples, GL_DEPTH_COMPONENT24, width, height);
  gl_.GenFramebuffers(1, &msFbo_);
  gl_.BindFramebuffer(GL_FRAMEBUFFER, msFbo_);
  gl_.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, msColor_);
  gl_.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, msDepth_);
  if (gl_.CheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
    throw std::runtime_error("cannot draw a " + std::to_string(width) + "x" + std::to_string(height) + " px image with " +
                             std::to_string(samples_) + " samples: the GL framebuffer is incomplete (out of memory?)");

  if (samples_ == 1) {
    gl_.BindFramebuffer(GL_FRAMEBUFFER, 0);
    rowBuffer_.resize(std::size_t(width) * 4);
    return;
  }
  makeColorTarget(gl_, width_, height_, resolveFbo_, resolveColor_, "resolve");
  gl_.BindFramebuffer(GL_FRAMEBUFFER, 0);
  rowBuffer_.resize(std::size_t(width) * 4);
}

void makeColorTarget(const GlApi& gl, int width, int height, GLuint& fbo, GLuint& color, const char* what) {
  gl.GenRenderbuffers(1, &color);
  gl.BindRenderbuffer(GL_RENDERBUFFER, color);
  gl.RenderbufferStorageMultisample(GL_RENDERBUFFER, 0, GL_RGBA8, width, height);
  gl.GenFramebuffers(1, &fbo);
  gl.BindFramebuffer(GL_FRAMEBUFFER, fbo);
  gl.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, color);
  if (gl.CheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
    throw std::runtime_error(std::string(what) + " framebuffer incomplete");
}

void RenderTarget::keepScene() {
  if (samples_ != 1) return;
  if (!keptFbo_) makeColorTarget(gl_, width_, height_, keptFbo_, keptColor_, "kept-scene");
  gl_.BindFramebuffer(GL_READ_FRAMEBUFFER, msFbo_);
  gl_.BindFramebuffer(GL_DRAW_FRAMEBUFFER, keptFbo_);
  gl_.BlitFramebuffer(0, 0, width_, height_, 0, 0, width_, height_, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  gl_.BindFramebuffer(GL_FRAMEBUFFER, msFbo_);
  kept_ = true;
}

bool RenderTarget::restoreScene() {
  if (samples_ != 1 || !kept_) return false;
  gl_.BindFramebuffer(GL_READ_FRAMEBUFFER, keptFbo_);
  gl_.BindFramebuffer(GL_DRAW_FRAMEBUFFER, msFbo_);
  gl_.BlitFramebuffer(0, 0, width_, height_, 0, 0, width_, height_, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  gl_.BindFramebuffer(GL_FRAMEBUFFER, msFbo_);
  return true;
}

RenderTarget::~RenderTarget() {
  if (keptFbo_) gl_.DeleteFramebuffers(1, &keptFbo_);
  if (keptColor_) gl_.DeleteRenderbuffers(1, &keptColor_);
  gl_.DeleteFramebuffers(1, &msFbo_);
  if (resolveFbo_) gl_.DeleteFramebuffers(1, &resolveFbo_);
  gl_.DeleteRenderbuffers(1, &msColor_);
  gl_.DeleteRenderbuffers(1, &msDepth_);
  if (resolveColor_) gl_.DeleteRenderbuffers(1, &resolveColor_);
}

void RenderTarget::bind() {
  gl_.BindFramebuffer(GL_FRAMEBUFFER, msFbo_);
  gl_.Viewport(0, 0, width_, height_);
}

void RenderTarget::readPixels(Image& out) {
  if (samples_ > 1) {  // resolve: average the samples of each pixel
    gl_.BindFramebuffer(GL_READ_FRAMEBUFFER, msFbo_);
    gl_.BindFramebuffer(GL_DRAW_FRAMEBUFFER, resolveFbo_);
    gl_.BlitFramebuffer(0, 0, width_, height_, 0, 0, width_, height_, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    gl_.BindFramebuffer(GL_READ_FRAMEBUFFER, resolveFbo_);
  } else {
    gl_.BindFramebuffer(GL_READ_FRAMEBUFFER, msFbo_);
  }
  gl_.ReadBuffer(GL_COLOR_ATTACHMENT0);
  gl_.PixelStorei(GL_PACK_ALIGNMENT, 1);
  out.width = width_;
  out.height = height_;
  out.rgba.resize(std::size_t(width_) * height_ * 4);
  gl_.ReadPixels(0, 0, width_, height_, GL_RGBA, GL_UNSIGNED_BYTE, out.rgba.data());
  // GL's row 0 is the bottom; files and Image are top-down.
  const std::size_t stride = std::size_t(width_) * 4;
  for (int y = 0; y < height_ / 2; ++y) {
    std::uint8_t* a = &out.rgba[y * stride];
    std::uint8_t* b = &out.rgba[(height_ - 1 - y) * stride];
    std::memcpy(rowBuffer_.data(), a, stride);
    std::memcpy(a, b, stride);
    std::memcpy(b, rowBuffer_.data(), stride);
  }
  gl_.BindFramebuffer(GL_FRAMEBUFFER, msFbo_);
}

}  // namespace rotorsim
