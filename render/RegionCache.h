#pragma once
// The pixels of one SceneRegion (Scene.h) as a Renderer last drew them into its target, and
// the content they were drawn from. While a frame's region has the same content (vertices
// and texts byte for byte, rectangle, scene size, dpi, background) its pixels are copied back
// instead of drawn: for the dashboard's waterfall, most of a live frame's triangles, which
// change only when a slice arrives. Compared by content, not by a version number, so no
// caller can forget to invalidate it. Single-sample targets only (a resolve cannot be undone).
#include "render/GlApi.h"
#include "render/Scene.h"

namespace rotorsim {

class RegionCache {
 public:
  // A colour buffer of the target's size; the region keeps its place in it.
  RegionCache(const GlApi& gl, int width, int height);
  ~RegionCache();
  RegionCache(const RegionCache&) = delete;
  RegionCache& operator=(const RegionCache&) = delete;

  // The kept pixels are those of `region` in `scene`.
  bool holds(const SceneRegion& region, const Scene& scene) const;
  // Keeps the region's pixels from framebuffer `from` (where it was just drawn) and its content.
  void store(const SceneRegion& region, const Scene& scene, GLuint from);
  // Copies the kept pixels into framebuffer `to` (left bound as GL_FRAMEBUFFER).
  void restore(GLuint to) const;

 private:
  void blit(GLuint from, GLuint to) const;
  const GlApi& gl_;
  int width_, height_;
  GLuint fbo_ = 0, color_ = 0;
  bool valid_ = false;
  // What the kept pixels show.
  PixelRect rect_;
  int sceneWidth_ = 0, sceneHeight_ = 0;
  double dpi_ = 0;
  Rgba8 background_;
  std::vector<ColorVertex> vertices_;
  std::vector<TextItem> texts_;
};

}  // namespace rotorsim
