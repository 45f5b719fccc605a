#include "render/RegionCache.h"

#include "render/RenderTarget.h"

#include <cmath>
#include <cstring>
#include <stdexcept>

namespace rotorsim {

RegionCache::RegionCache(const GlApi& gl, int width, int height) : gl_(gl), width_(width), height_(height) {
  makeColorTarget(gl_, width, height, fbo_, color_, "region cache");
}

RegionCache::~RegionCache() {
  gl_.DeleteFramebuffers(1, &fbo_);
  gl_.DeleteRenderbuffers(1, &color_);
}

bool RegionCache::holds(const SceneRegion& r, const Scene& s) const {
  if (!valid_ || !(r.rect == rect_) || s.width != sceneWidth_ || s.height != sceneHeight_ || s.dpi != dpi_ ||
      !(s.background == background_))
    return false;
  const std::vector<ColorVertex>& v = r.canvas.vertices;
  // ColorVertex is floats and bytes without padding: equal bytes, equal triangles.
  static_assert(sizeof(ColorVertex) == 5 * sizeof(float));
  return v.size() == vertices_.size() && (v.empty() || std::memcmp(v.data(), vertices_.data(), v.size() * sizeof v[0]) == 0) &&
         r.texts == texts_;
}

// The region's rectangle in GL's framebuffer coordinates (origin bottom-left); nothing outside
// it is copied. Scissoring must be off (it clips blits too).
void RegionCache::blit(GLuint from, GLuint to) const {
  const GLint x0 = GLint(rect_.x0), x1 = GLint(rect_.x1);
  const GLint y0 = GLint(sceneHeight_ - rect_.y1), y1 = GLint(sceneHeight_ - rect_.y0);
  gl_.BindFramebuffer(GL_READ_FRAMEBUFFER, from);
  gl_.BindFramebuffer(GL_DRAW_FRAMEBUFFER, to);
  gl_.BlitFramebuffer(x0, y0, x1, y1, x0, y0, x1, y1, GL_COLOR_BUFFER_BIT, GL_NEAREST);
}

void RegionCache::store(const SceneRegion& r, const Scene& s, GLuint from) {
  if (s.width != width_ || s.height != height_) throw std::logic_error("RegionCache: the scene's size is not the target's");
  rect_ = r.rect;
  sceneWidth_ = s.width;
  sceneHeight_ = s.height;
  dpi_ = s.dpi;
  background_ = s.background;
  vertices_.assign(r.canvas.vertices.begin(), r.canvas.vertices.end());  // reuses the capacity
  texts_ = r.texts;
  blit(from, fbo_);
  gl_.BindFramebuffer(GL_FRAMEBUFFER, from);
  valid_ = true;
}

void RegionCache::restore(GLuint to) const {
  blit(fbo_, to);
  gl_.BindFramebuffer(GL_FRAMEBUFFER, to);
}

}  // namespace rotorsim
