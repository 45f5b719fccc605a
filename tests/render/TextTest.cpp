// Text is sized in points at print size: 9 pt at 300 dpi is 37.5 px (9 / 72 * 300), the
// same on paper at any resolution; vertical labels occupy the rotated box.
#include <gtest/gtest.h>

#include <algorithm>

#include "render/FontSet.h"
#include "render/Renderer.h"

namespace rotorsim {
namespace {

TEST(FontSet, PointsBecomePixelsAtTheResolution) {
  FontSet f300(300), f150(150);
  EXPECT_FLOAT_EQ(f300.pixels(9), 37.5f);
  // ImGui's line height is the font size in pixels.
  EXPECT_NEAR(f300.measure("Ag", 9).height, 37.5, 1e-3);
  EXPECT_NEAR(f150.measure("Ag", 9).height, 18.75, 1e-3);
  // The same text is half as wide at half the resolution (within glyph rounding).
  const float w300 = f300.measure("Pressure p [MPa]", 9).width, w150 = f150.measure("Pressure p [MPa]", 9).width;
  EXPECT_NEAR(w150 / w300, 0.5, 0.02);
}

struct InkBox {
  int x0 = 1 << 30, y0 = 1 << 30, x1 = -1, y1 = -1;
};
InkBox ink(const Image& im) {
  InkBox b;
  for (int y = 0; y < im.height; ++y)
    for (int x = 0; x < im.width; ++x)
      if (im.at(x, y).r < 128) {
        b.x0 = std::min(b.x0, x);
        b.x1 = std::max(b.x1, x);
        b.y0 = std::min(b.y0, y);
        b.y1 = std::max(b.y1, y);
      }
  return b;
}

TEST(TextRendering, HorizontalAndVerticalLabelsSwapTheirInkBox) {
  Renderer r;
  Scene s;
  s.width = 300;
  s.height = 300;
  s.dpi = 144;
  s.texts.push_back({150, 150, "Frequency [Hz]", 9, 0.5f, 0.5f});
  const InkBox h = ink(r.render(s));
  s.texts[0].vertical = true;
  const InkBox v = ink(r.render(s));
  ASSERT_GE(h.x1, 0);
  ASSERT_GE(v.x1, 0);
  const int hw = h.x1 - h.x0, hh = h.y1 - h.y0, vw = v.x1 - v.x0, vh = v.y1 - v.y0;
  EXPECT_GT(hw, 3 * hh);  // a horizontal line of text
  EXPECT_NEAR(vw, hh, 2);  // rotated: the box's sides swap
  EXPECT_NEAR(vh, hw, 2);
  // Both centred on the anchor (within the glyphs' ascent/descent asymmetry).
  EXPECT_NEAR((h.x0 + h.x1) / 2.0, 150, 3);
  EXPECT_NEAR((v.y0 + v.y1) / 2.0, 150, 3);
}

}  // namespace
}  // namespace rotorsim
