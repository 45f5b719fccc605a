#include "render/SceneRegion.h"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <stdexcept>

namespace rotorsim {

void drawAsRegion(Scene& scene, PixelRect outer, const std::function<void(Scene&)>& draw) {
  Scene part;
  part.width = scene.width;
  part.height = scene.height;
  part.dpi = scene.dpi;
  part.samples = scene.samples;
  part.background = scene.background;
  part.canvas.feather = scene.canvas.feather;
  part.underlay.feather = scene.underlay.feather;
  draw(part);
  if (!part.underlay.vertices.empty() || !part.surfaces.empty() || !part.fields.empty() || !part.regions.empty())
    throw std::logic_error("drawAsRegion: a region holds canvas and text only");
  const float w = float(scene.width), h = float(scene.height);
  SceneRegion region;
  region.rect = {std::clamp(std::floor(outer.x0), 0.0f, w), std::clamp(std::floor(outer.y0), 0.0f, h),
                 std::clamp(std::ceil(outer.x1), 0.0f, w), std::clamp(std::ceil(outer.y1), 0.0f, h)};
  region.canvas = std::move(part.canvas);
  region.texts = std::move(part.texts);
  scene.regions.push_back(std::move(region));
  std::move(part.plotAreas.begin(), part.plotAreas.end(), std::back_inserter(scene.plotAreas));
  std::move(part.waterfalls.begin(), part.waterfalls.end(), std::back_inserter(scene.waterfalls));
}

}  // namespace rotorsim
