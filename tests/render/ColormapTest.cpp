// The colour tables, numerically: endpoints against their published definitions,
// lightness monotone (sequential) or rising-then-falling (diverging), steps even in CIELAB.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "render/ColorSpace.h"
#include "render/Colormap.h"
#include "render/Palette.h"

namespace rotorsim {
namespace {

Vec3d lab(Rgba8 c) { return srgbToLab({c.r / 255.0, c.g / 255.0, c.b / 255.0}); }
double deltaE(Vec3d a, Vec3d b) { return std::sqrt(std::pow(a.x - b.x, 2) + std::pow(a.y - b.y, 2) + std::pow(a.z - b.z, 2)); }

TEST(ColorSpace, KnownValues) {
  // sRGB white is L* = 100, a* = b* = 0 with the D65 white (IEC 61966-2-1, CIE 15).
  const Vec3d w = srgbToLab({1, 1, 1});
  EXPECT_NEAR(w.x, 100, 1e-3);
  EXPECT_NEAR(w.y, 0, 1e-3);
  EXPECT_NEAR(w.z, 0, 1e-3);
  // Mid grey 119/255 is L* = 50.0 (a standard sRGB reference value, 50.03).
  EXPECT_NEAR(srgbToLab({119 / 255.0, 119 / 255.0, 119 / 255.0}).x, 50.0, 0.1);
  // Oklab of white is L = 1, a = b = 0 (Ottosson 2020).
  const Vec3d o = srgbToOklab({1, 1, 1});
  EXPECT_NEAR(o.x, 1, 1e-4);
  EXPECT_NEAR(o.y, 0, 1e-4);
  // Round trips.
  const Vec3d c{0.2, 0.5, 0.8}, back = labToSrgb(srgbToLab(c)), back2 = oklabToSrgb(srgbToOklab(c));
  EXPECT_NEAR(back.x, c.x, 1e-6);
  EXPECT_NEAR(back2.z, c.z, 1e-6);
}

TEST(Colormap, ViridisEndpointsAreThePublishedKeyColours) {
  const Colormap& v = colormap(ColormapName::Viridis);
  EXPECT_EQ(v.table[0], (Rgba8{0x44, 0x01, 0x54, 255}));    // #440154
  EXPECT_EQ(v.table[255], (Rgba8{0xFD, 0xE7, 0x25, 255}));  // #FDE725
}

TEST(Colormap, ViridisPassesThroughItsNineKeyColours) {
  // viridisLite::viridis(9); key k sits at t = k/8, between entries: the nearer entry must
  // be within one table step of it (a step is ~1.2 CIELAB units here).
  const unsigned keys[9] = {0x440154, 0x472D7B, 0x3B528B, 0x2C728E, 0x21908C,
                            0x27AD81, 0x5DC863, 0xAADC32, 0xFDE725};
  const Colormap& v = colormap(ColormapName::Viridis);
  for (int k = 0; k < 9; ++k) {
    const Rgba8 key{std::uint8_t(keys[k] >> 16), std::uint8_t(keys[k] >> 8), std::uint8_t(keys[k]), 255};
    const int e = int(std::lround(k * 255.0 / 8));
    EXPECT_LT(deltaE(lab(v.table[e]), lab(key)), 2.0) << "key " << k;
  }
}

// The tables are their definitions rounded to 8 bits: nothing else changes them.
TEST(Colormap, TablesAreTheRoundedDefinitions) {
  for (ColormapName name : {ColormapName::Viridis, ColormapName::CoolWarm}) {
    const Colormap& m = colormap(name);
    for (int k = 0; k < 256; ++k) {
      const Vec3d c = colormapDefinition(name, k / 255.0);
      EXPECT_LE(std::abs(c.x * 255 - m.table[k].r), 0.5 + 1e-9) << m.name << " " << k;
      EXPECT_LE(std::abs(c.y * 255 - m.table[k].g), 0.5 + 1e-9) << m.name << " " << k;
      EXPECT_LE(std::abs(c.z * 255 - m.table[k].b), 0.5 + 1e-9) << m.name << " " << k;
    }
  }
}

double definitionLightness(ColormapName name, double t) { return srgbToLab(colormapDefinition(name, t)).x; }

// Monotone lightness is a property of the map; rounding to 8 bits then moves L* by up to
// ~0.2 per entry, more than one entry's step near viridis' middle (~0.25), so it is
// checked on the definition (2048 samples) and, for the table, over 8-entry strides.
TEST(Colormap, ViridisLightnessRisesMonotonicallyAndEvenly) {
  for (int k = 1; k <= 2048; ++k)
    ASSERT_GT(definitionLightness(ColormapName::Viridis, k / 2048.0),
              definitionLightness(ColormapName::Viridis, (k - 1) / 2048.0)) << k;
  const Colormap& v = colormap(ColormapName::Viridis);
  for (int k = 8; k < 256; ++k) EXPECT_GT(lab(v.table[k]).x, lab(v.table[k - 8]).x) << "entry " << k;
  std::vector<double> steps;
  for (int k = 1; k < 256; ++k) steps.push_back(deltaE(lab(v.table[k]), lab(v.table[k - 1])));
  // Perceptually even: no step more than 3x the median step. (Rounding to 8 bits alone
  // makes steps vary by about +-0.5 unit around a median of ~1.2.)
  std::vector<double> sorted = steps;
  std::nth_element(sorted.begin(), sorted.begin() + sorted.size() / 2, sorted.end());
  const double median = sorted[sorted.size() / 2];
  EXPECT_LT(*std::max_element(steps.begin(), steps.end()), 3 * median);
}

TEST(Colormap, CoolWarmIsMorelandsDivergingMap) {
  const Colormap& m = colormap(ColormapName::CoolWarm);
  // Moreland (2009), Table / section 5: endpoints RGB (59, 76, 192) and (180, 4, 38).
  EXPECT_EQ(m.table[0], (Rgba8{59, 76, 192, 255}));
  EXPECT_EQ(m.table[255], (Rgba8{180, 4, 38, 255}));
  // Lightness rises to the centre and falls after it; the centre is his light grey
  // (M = 88 with s = 0: L* = 88, RGB (221, 221, 221)).
  for (int k = 1; k <= 1024; ++k)
    ASSERT_GT(definitionLightness(ColormapName::CoolWarm, k / 2048.0),
              definitionLightness(ColormapName::CoolWarm, (k - 1) / 2048.0)) << k;
  for (int k = 1025; k <= 2048; ++k)
    ASSERT_LT(definitionLightness(ColormapName::CoolWarm, k / 2048.0),
              definitionLightness(ColormapName::CoolWarm, (k - 1) / 2048.0)) << k;
  EXPECT_LT(deltaE(lab(m.table[128]), lab({221, 221, 221, 255})), 3.0);
  // The two ends are equally light, so neither sign of the field looks more important.
  for (int k = 0; k < 128; ++k) EXPECT_NEAR(lab(m.table[k]).x, lab(m.table[255 - k]).x, 3.0) << k;
}

TEST(Colormap, IndexBinsTheUnitRangeInto256Entries) {
  EXPECT_EQ(Colormap::index(0.0), 0);
  EXPECT_EQ(Colormap::index(-1.0), 0);
  EXPECT_EQ(Colormap::index(std::nan("")), 0);
  EXPECT_EQ(Colormap::index(0.5), 128);
  EXPECT_EQ(Colormap::index(1.0), 255);
  EXPECT_EQ(Colormap::index(255.0 / 256), 255);
  EXPECT_EQ(Colormap::index(254.999 / 256), 254);
}

TEST(Palette, OkabeItoColoursAndFixedModelColours) {
  // Okabe & Ito (2008): orange (230, 159, 0), blue (0, 114, 178), bluish green (0, 158, 115).
  EXPECT_EQ(modelColor("half-sommerfeld"), (Rgba8{230, 159, 0, 255}));
  EXPECT_EQ(modelColor("two-phase"), (Rgba8{0, 114, 178, 255}));
  EXPECT_EQ(modelColor("elrod"), (Rgba8{0, 158, 115, 255}));
  EXPECT_EQ(modelColor("measurement"), (Rgba8{0, 0, 0, 255}));
  // Distinct models, distinct colours.
  EXPECT_FALSE(modelColor("two-phase") == modelColor("elrod"));
}

}  // namespace
}  // namespace rotorsim
