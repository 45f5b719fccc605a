#include "render/FontSet.h"

#include <imgui.h>

#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace rotorsim {

namespace {
// Latin-1 (°, µ, ²), Greek (φ, ε, ω, η), general punctuation (–, …), super/subscripts,
// arrows (↻) and the minus sign U+2212.
// Only what labels use: rasterising the atlas is most of a cold start at 300 dpi.
const ImWchar kGlyphRanges[] = {0x0020, 0x00FF, 0x0391, 0x03C9, 0x2010, 0x2026, 0x2070, 0x2089,
                                0x2190, 0x2193, 0x21BA, 0x21BB, 0x2212, 0x2212, 0};
}  // namespace

std::string FontSet::fontPath(bool bold) {
  return std::string(ROTORSIM_FONT_DIR) + (bold ? "/DejaVuSans-Bold.ttf" : "/DejaVuSans.ttf");
}

FontSet::FontSet(double dpi) : dpi_(dpi), atlas_(std::make_unique<ImFontAtlas>()) {
  for (bool bold : {false, true}) {
    const std::string path = fontPath(bold);
    if (std::FILE* f = std::fopen(path.c_str(), "rb")) std::fclose(f);
    else throw std::runtime_error(path + ": font file not found (install fonts-dejavu-core)");
    for (int k = 0; k < kSizes; ++k) {
      if (bold && kPoints[k] < 10) continue;  // bold is for titles only
      ImFontConfig config;
      config.OversampleH = 2;  // horizontal subpixel positions; text is not hinted
      config.OversampleV = 1;
      config.PixelSnapH = false;
      ImFont* f = atlas_->AddFontFromFileTTF(path.c_str(), pixels(kPoints[k]), &config, kGlyphRanges);
      if (!f) throw std::runtime_error(path + ": cannot load font");
      (bold ? bold_ : regular_)[k] = f;
    }
  }
  atlas_->Flags |= ImFontAtlasFlags_NoMouseCursors;
  if (!atlas_->Build()) throw std::runtime_error("cannot build the font atlas");
}

FontSet::~FontSet() = default;

ImFont* FontSet::font(float sizePt, bool bold) const {
  int best = 0;
  for (int k = 1; k < kSizes; ++k)
    if (std::abs(kPoints[k] - sizePt) < std::abs(kPoints[best] - sizePt)) best = k;
  if (bold) {
    best = 0;
    for (int k = 0; k < kSizes; ++k)
      if (bold_[k] && (!bold_[best] || std::abs(kPoints[k] - sizePt) < std::abs(kPoints[best] - sizePt))) best = k;
  }
  return (bold ? bold_ : regular_)[best];
}

TextSize FontSet::measure(const std::string& text, float sizePt, bool bold) const {
  const ImVec2 s = font(sizePt, bold)->CalcTextSizeA(pixels(sizePt), 1e9f, 0.0f, text.c_str());
  return {s.x, s.y};
}

}  // namespace rotorsim
