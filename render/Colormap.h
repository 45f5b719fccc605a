#pragma once
// Colour maps as 256-entry tables, built once from their definitions (Colormap.cpp):
//   viridis  : sequential (p >= 0, F, amplitude); the matplotlib/R map (van der Walt &
//              Smith 2015) through its nine published key colours, interpolated in Oklab.
//   cool-warm: diverging for signed fields (gauge pressure), Moreland (2009) "Diverging
//              colour maps for scientific visualization": blue (59,76,192) to red
//              (180,4,38) through a light grey, interpolated in his Msh space.
#include <array>
#include <string>

#include "render/ColorSpace.h"
#include "render/Image.h"

namespace rotorsim {

enum class ColormapName { Viridis, CoolWarm };

struct Colormap {
  const char* name;
  std::array<Rgba8, 256> table;

  // Entry k holds [k, k+1)/256 of the unit range (same binning as shaders/field.frag.glsl).
  static int index(double u) {
    if (!(u > 0.0)) return 0;  // also NaN
    const int k = int(u * 256.0);
    return k > 255 ? 255 : k;
  }
  Rgba8 operator()(double u) const { return table[index(u)]; }
};

const Colormap& colormap(ColormapName name);
// The map's continuous definition at t in [0, 1] as sRGB in [0, 1], before rounding to
// 8 bits: table entry k is this at t = k / 255, rounded.
Vec3d colormapDefinition(ColormapName name, double t);
// "viridis", "cool-warm"; false if unknown.
bool parseColormapName(const std::string& text, ColormapName& out);

}  // namespace rotorsim
