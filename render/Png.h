#pragma once
// PNG files through libpng: 8-bit RGB(A), the print resolution in a pHYs chunk and text
// chunks (tEXt) with the program version and the figure's parameters.
#include <string>
#include <utility>
#include <vector>

#include "render/Image.h"

namespace rotorsim {

struct PngMetadata {
  double dpi = 300.0;  // written as pixels per metre in pHYs
  // Key/value pairs written as tEXt chunks; "Software" = "rotorsim <version>" is added.
  std::vector<std::pair<std::string, std::string>> text;
};

// Pixel size of a print: millimetres at a resolution, rounded to whole pixels.
int pixelsFromMillimetres(double mm, double dpi);

// Writes RGB when every pixel is opaque, else RGBA. Throws InputError naming the file if it
// cannot be opened, std::runtime_error on a libpng failure.
void writePng(const std::string& path, const Image& image, const PngMetadata& meta = {});

struct PngFile {
  Image image;  // converted to RGBA8
  double dpi = 0.0;  // from pHYs, 0 if absent
  std::vector<std::pair<std::string, std::string>> text;
};

// Throws InputError ("FILE: not a PNG file" / "cannot open") on bad input.
PngFile readPng(const std::string& path);

}  // namespace rotorsim
