#pragma once
// An 8-bit RGBA raster, rows top-down (row 0 is the top of the picture, as in PNG files).
#include <cstdint>
#include <vector>

namespace rotorsim {

struct Rgba8 {
  std::uint8_t r = 0, g = 0, b = 0, a = 255;
  friend bool operator==(const Rgba8&, const Rgba8&) = default;
};

struct Image {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgba;  // width * height * 4 bytes

  Image() = default;
  Image(int w, int h, Rgba8 fill = {255, 255, 255, 255}) : width(w), height(h), rgba(std::size_t(w) * h * 4) {
    for (std::size_t k = 0; k < rgba.size(); k += 4) {
      rgba[k] = fill.r; rgba[k + 1] = fill.g; rgba[k + 2] = fill.b; rgba[k + 3] = fill.a;
    }
  }
  Rgba8 at(int x, int y) const {
    const std::uint8_t* p = &rgba[(std::size_t(y) * width + x) * 4];
    return {p[0], p[1], p[2], p[3]};
  }
  void set(int x, int y, Rgba8 c) {
    std::uint8_t* p = &rgba[(std::size_t(y) * width + x) * 4];
    p[0] = c.r; p[1] = c.g; p[2] = c.b; p[3] = c.a;
  }
};

}  // namespace rotorsim
