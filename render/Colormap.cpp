#include "render/Colormap.h"

#include <algorithm>
#include <cmath>

#include "render/ColorSpace.h"

namespace rotorsim {
namespace {

Rgba8 toRgba8(Vec3d c) {
  auto q = [](double v) { return std::uint8_t(std::lround(std::clamp(v, 0.0, 1.0) * 255.0)); };
  return {q(c.x), q(c.y), q(c.z), 255};
}
Vec3d fromHex(unsigned hex) {
  return {((hex >> 16) & 0xff) / 255.0, ((hex >> 8) & 0xff) / 255.0, (hex & 0xff) / 255.0};
}

// viridis' nine key colours at t = k/8 as published by the viridis authors (R package
// viridisLite, viridis(9)). Catmull-Rom through them in Oklab keeps the lightness ramp
// smooth and monotone.
Vec3d viridisAt(double tUnit) {
  const unsigned keys[9] = {0x440154, 0x472D7B, 0x3B528B, 0x2C728E, 0x21908C,
                            0x27AD81, 0x5DC863, 0xAADC32, 0xFDE725};
  Vec3d p[9];
  for (int k = 0; k < 9; ++k) p[k] = srgbToOklab(fromHex(keys[k]));
  {
    const double t = std::clamp(tUnit, 0.0, 1.0) * 8.0;
    const int k = std::min(int(t), 7);
    const double s = t - k;
    const Vec3d& p1 = p[k];
    const Vec3d& p2 = p[k + 1];
    // End tangents by reflection, so the spline is defined on the first and last span.
    const Vec3d p0 = k > 0 ? p[k - 1] : Vec3d{2 * p1.x - p2.x, 2 * p1.y - p2.y, 2 * p1.z - p2.z};
    const Vec3d p3 = k < 7 ? p[k + 2] : Vec3d{2 * p2.x - p1.x, 2 * p2.y - p1.y, 2 * p2.z - p1.z};
    auto cr = [s](double a, double b, double c, double d) {
      return 0.5 * ((2 * b) + (-a + c) * s + (2 * a - 5 * b + 4 * c - d) * s * s + (-a + 3 * b - 3 * c + d) * s * s * s);
    };
    return oklabToSrgb({cr(p0.x, p1.x, p2.x, p3.x), cr(p0.y, p1.y, p2.y, p3.y), cr(p0.z, p1.z, p2.z, p3.z)});
  }
}

Colormap buildViridis() {
  Colormap map{"viridis", {}};
  for (int e = 0; e < 256; ++e) map.table[e] = toRgba8(viridisAt(e / 255.0));
  return map;
}

// Moreland's Msh: polar form of CIELAB, M = |Lab|, s = angle from the L axis, h = hue.
struct Msh {
  double M, s, h;
};
Msh toMsh(Vec3d lab) {
  const double M = std::sqrt(lab.x * lab.x + lab.y * lab.y + lab.z * lab.z);
  return {M, M > 0 ? std::acos(lab.x / M) : 0.0, std::atan2(lab.z, lab.y)};
}
Vec3d fromMsh(Msh c) {
  return {c.M * std::cos(c.s), c.M * std::sin(c.s) * std::cos(c.h), c.M * std::sin(c.s) * std::sin(c.h)};
}
// Moreland (2009) section 4: the hue an unsaturated end takes so the path does not spin.
double adjustHue(Msh saturated, double unsaturatedM) {
  if (saturated.M >= unsaturatedM) return saturated.h;
  const double spin = saturated.s * std::sqrt(unsaturatedM * unsaturatedM - saturated.M * saturated.M) /
                      (saturated.M * std::sin(saturated.s));
  return saturated.h > -M_PI / 3 ? saturated.h + spin : saturated.h - spin;
}

Vec3d morelandInterpolate(Vec3d rgb1, Vec3d rgb2, double t) {
  Msh a = toMsh(srgbToLab(rgb1)), b = toMsh(srgbToLab(rgb2));
  if (a.s > 0.05 && b.s > 0.05 && std::abs(a.h - b.h) > M_PI / 3) {
    const double mid = std::max({a.M, b.M, 88.0});
    if (t < 0.5) {
      b = {mid, 0.0, 0.0};
      t = 2 * t;
    } else {
      a = {mid, 0.0, 0.0};
      t = 2 * t - 1;
    }
  }
  if (a.s < 0.05 && b.s > 0.05) a.h = adjustHue(b, a.M);
  else if (b.s < 0.05 && a.s > 0.05) b.h = adjustHue(a, b.M);
  return labToSrgb(fromMsh({(1 - t) * a.M + t * b.M, (1 - t) * a.s + t * b.s, (1 - t) * a.h + t * b.h}));
}

Vec3d coolWarmAt(double t) {
  const Vec3d blue{59 / 255.0, 76 / 255.0, 192 / 255.0}, red{180 / 255.0, 4 / 255.0, 38 / 255.0};
  return morelandInterpolate(blue, red, std::clamp(t, 0.0, 1.0));
}

Colormap buildCoolWarm() {
  Colormap map{"cool-warm", {}};
  for (int e = 0; e < 256; ++e) map.table[e] = toRgba8(coolWarmAt(e / 255.0));
  return map;
}

}  // namespace

const Colormap& colormap(ColormapName name) {
  // Built on first use and never changed: immutable tables, not mutable global state.
  static const Colormap viridis = buildViridis();
  static const Colormap coolWarm = buildCoolWarm();
  return name == ColormapName::CoolWarm ? coolWarm : viridis;
}

Vec3d colormapDefinition(ColormapName name, double t) {
  return name == ColormapName::CoolWarm ? coolWarmAt(t) : viridisAt(t);
}

bool parseColormapName(const std::string& text, ColormapName& out) {
  if (text == "viridis") out = ColormapName::Viridis;
  else if (text == "cool-warm") out = ColormapName::CoolWarm;
  else return false;
  return true;
}

}  // namespace rotorsim
