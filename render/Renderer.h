#pragma once
// Draws Scenes into images with the project's shaders on an off-screen context. One
// Renderer per render thread (it owns its GL context and makes it current when drawing).
// Text goes through a Dear ImGui context of its own (imgui.ini off, fixed DeltaTime);
// ImGui's current-context pointer is process-wide, so two Renderers must not draw text
// at the same time on different threads.
#include <map>
#include <memory>

struct ImDrawData;
struct ImFontAtlas;

#include "render/CpuMeter.h"
#include "render/FontSet.h"
#include "render/Image.h"
#include "render/OffscreenContext.h"
#include "render/Scene.h"

namespace rotorsim {

// A user interface drawn over a scene (the live session's control panel): the draw lists of
// the caller's own ImGui context (made on this render thread) and the font atlas they use.
struct ImGuiOverlay {
  const ImDrawData* drawData = nullptr;
  ImFontAtlas* atlas = nullptr;  // uploaded once per atlas, kept for the Renderer's life
  // Kept as a layer between frames, only what changed drawn again (render/OverlayLayer.h);
  // false: every triangle blended straight onto the scene (the reference the tests compare with).
  bool layered = true;
};

// One part of a render [s]: wall time, the render thread's CPU and llvmpipe's rasteriser
// threads' CPU (CpuMeter.h) while it ran.
struct RenderPart {
  double wall = 0, thread = 0, rasterisers = 0;
};

// Where the last render's time went: the scene, the overlay (each until llvmpipe has
// finished it), and reading the pixels back into the Image. A reused scene's part is the
// copy of its kept pixels.
struct RenderTimes {
  RenderPart scene, overlay, readback;
  int regionsDrawn = 0, regionsReused = 0;  // scene regions drawn, and copied from the last frame's
  double overlayRedrawnPx = 0;  // pixels of the overlay layer drawn again (its changed rectangle)
  double draw() const { return scene.wall + overlay.wall; }
};

class Renderer {
 public:
  explicit Renderer(ContextBackend backend = ContextBackend::Auto, int samples = 4);
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  // Fonts for layout at a resolution (built once per dpi, kept for the Renderer's life).
  const FontSet& fonts(double dpi);
  // Draws the scene; `out` is resized. Reuses the framebuffer while the size stays.
  void render(const Scene& scene, Image& out);
  // The scene with an ImGui overlay on top (after the scene's text). `sameScene`: the scene
  // is the one of the last call with an overlay, so its pixels (kept then, single-sample
  // scenes only) are reused and only the overlay is drawn.
  void render(const Scene& scene, const ImGuiOverlay& overlay, Image& out, bool sameScene = false);
  Image render(const Scene& scene) {
    Image out;
    render(scene, out);
    return out;
  }
  const OffscreenContext& context() const { return *context_; }
  int samples() const;
  const RenderTimes& lastTimes() const { return times_; }

 private:
  struct Impl;
  std::unique_ptr<OffscreenContext> context_;
  std::unique_ptr<Impl> impl_;
  CpuMeter meter_;  // after the context: llvmpipe's threads exist then
  RenderTimes times_;
};

}  // namespace rotorsim
