#pragma once
// Line colours: the Okabe & Ito (2008) colour-universal-design palette, safe for the common
// colour-vision deficiencies. Each model keeps its colour in every figure.
#include <string>

#include "render/Image.h"

namespace rotorsim {

namespace okabeIto {
inline constexpr Rgba8 black{0, 0, 0, 255};
inline constexpr Rgba8 orange{230, 159, 0, 255};
inline constexpr Rgba8 skyBlue{86, 180, 233, 255};
inline constexpr Rgba8 bluishGreen{0, 158, 115, 255};
inline constexpr Rgba8 yellow{240, 228, 66, 255};
inline constexpr Rgba8 blue{0, 114, 178, 255};
inline constexpr Rgba8 vermillion{213, 94, 0, 255};
inline constexpr Rgba8 reddishPurple{204, 121, 167, 255};
}  // namespace okabeIto

// The k-th colour for series without a model (black excluded, it is kept for axes).
Rgba8 seriesColor(int k);

// "two-phase" blue, "half-sommerfeld" orange, "elrod" bluish green, "short-bearing"
// reddish purple, "measurement" black; anything else vermillion.
Rgba8 modelColor(const std::string& model);

}  // namespace rotorsim
