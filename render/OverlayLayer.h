#pragma once
// The live panel (an ImGui overlay) kept as a transparent layer of the frame's size and laid
// over each frame's scene with one quad. llvmpipe's cost for the panel is per triangle (1360
// of them, mostly glyphs: 2.4 ms of rasteriser time a frame, a one-quad copy of the same area
// 0.5 ms), and from frame to frame only a few change (the time, the rotor speed, the slider):
// the layer redraws only the rectangles where its triangles differ from the last frame's.
//
// The layer holds the panel's colours premultiplied by its coverage (drawn over transparent
// black with the same "over" blending as on the scene); laid over the scene with
// (1, 1 - alpha), which is the same "over", so the picture is the one the panel drawn
// straight onto the scene gives, to within the 8-bit rounding of one blend instead of several
// (tests/live/SceneReuseTest.cpp measures it).
#include <vector>

#include <imgui.h>

#include "render/GlApi.h"
#include "render/Scene.h"

namespace rotorsim {

class OverlayLayer {
 public:
  OverlayLayer(const GlApi& gl, int width, int height);
  ~OverlayLayer();
  OverlayLayer(const OverlayLayer&) = delete;
  OverlayLayer& operator=(const OverlayLayer&) = delete;

  // Compares `data` with the draw lists of the last call and keeps a copy: the disjoint
  // rectangles to draw again (none: nothing changed; the whole layer when the lists' structure changed:
  // another count of lists, commands, vertices or indices, another clip rectangle, e.g. a
  // text one character longer).
  const std::vector<PixelRect>& update(const ImDrawData& data);
  // Where the layer has anything: the triangles' bounding box within their clip rectangles.
  PixelRect bounds() const { return bounds_; }
  GLuint framebuffer() const { return fbo_; }
  GLuint texture() const { return texture_; }
  int width() const { return width_; }
  int height() const { return height_; }

 private:
  // A command's texture is not compared: the Renderer draws every command with the
  // overlay's one atlas.
  struct Command {
    ImVec4 clip;
    unsigned elements, indexOffset, vertexOffset;
    bool callback;
  };
  struct List {
    std::vector<ImDrawVert> vertices;
    std::vector<ImDrawIdx> indices;
    std::vector<Command> commands;
  };
  const GlApi& gl_;
  int width_, height_;
  GLuint fbo_ = 0, texture_ = 0;
  std::vector<List> lists_;  // the last call's draw lists
  bool kept_ = false;
  PixelRect bounds_;
  std::vector<PixelRect> dirty_;  // update's answer
};

}  // namespace rotorsim
