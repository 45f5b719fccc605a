#pragma once
// The figure font (DejaVu Sans, the bold face for titles) rasterised by Dear ImGui at the
// point sizes figures use, for one resolution. CPU only: text is measured for layout
// here; the Renderer uploads the atlas as a texture.
#include <memory>
#include <string>

struct ImFontAtlas;
struct ImFont;

namespace rotorsim {

struct TextSize {
  float width = 0, height = 0;  // [px]
};

class FontSet {
 public:
  // Throws std::runtime_error naming the font file if it cannot be loaded.
  explicit FontSet(double dpi);
  ~FontSet();
  FontSet(const FontSet&) = delete;
  FontSet& operator=(const FontSet&) = delete;

  double dpi() const { return dpi_; }
  float pixels(float points) const { return float(points * dpi_ / 72.0); }
  TextSize measure(const std::string& text, float sizePt, bool bold = false) const;
  // The rasterised font closest to the size; drawn scaled to exactly pixels(sizePt).
  ImFont* font(float sizePt, bool bold) const;
  ImFontAtlas& atlas() const { return *atlas_; }

  static std::string fontPath(bool bold);

 private:
  double dpi_;
  std::unique_ptr<ImFontAtlas> atlas_;
  static constexpr int kSizes = 5;
  static constexpr float kPoints[kSizes] = {7, 8, 9, 10, 12};
  ImFont* regular_[kSizes] = {};
  ImFont* bold_[kSizes] = {};
};

}  // namespace rotorsim
