#pragma once
// Builds a SceneRegion (Scene.h): a part of a figure drawn apart from the rest so that a
// Renderer can keep its pixels while it does not change.
#include <functional>

#include "render/Scene.h"

namespace rotorsim {

// Runs `draw` on a scene like `scene` (size, dpi, samples, feathering) and adds what it drew
// as a region over `outer` (rounded out to whole pixels, within the scene): its canvas and
// text; its read-out records (plot areas, waterfalls) go to `scene` itself, in call order.
// `draw` may add only canvas and text (std::logic_error otherwise: fields and surfaces are
// not kept as region pixels).
void drawAsRegion(Scene& scene, PixelRect outer, const std::function<void(Scene&)>& draw);

}  // namespace rotorsim
