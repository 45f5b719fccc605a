#include "render/RunUpFigures.h"

#include <algorithm>
#include <cmath>

#include "render/PlotFigures.h"
#include "render/ThreeDFigures.h"

namespace rotorsim {
namespace {

Scene blankScene(const FigureSize& size) {
  Scene s;
  s.width = size.width();
  s.height = size.height();
  s.dpi = size.dpi;
  return s;
}

PngMetadata metadataFor(const char* figure, const std::string& title, const FigureSize& size) {
  return {size.dpi, {{"Figure", figure}, {"Title", title}}};
}

}  // namespace

Figure renderRunUpWaterfall(Renderer& renderer, const SpectrumMap& d, const std::string& title,
                            const FigureSize& size) {
  const FontSet& fonts = renderer.fonts(size.dpi);
  Scene s = blankScene(size);
  drawWaterfall(s, fonts, {0, 0, float(s.width), float(s.height)}, d, title);
  return {renderer.render(s), metadataFor("waterfall", title, size)};
}

Figure renderRunUpSpectrogram(Renderer& renderer, const SpectrumMap& d, const std::string& title,
                              const FigureSize& size) {
  const FontSet& fonts = renderer.fonts(size.dpi);
  Scene s = blankScene(size);
  drawSpectrogram(s, fonts, {0, 0, float(s.width), float(s.height)}, d, title);
  return {renderer.render(s), metadataFor("spectrogram", title, size)};
}

Figure renderSideBySideWaterfalls(Renderer& renderer, const SpectrumMap& left, const std::string& leftTitle,
                                  const SpectrumMap& right, const std::string& rightTitle, const FigureSize& size) {
  checkSpectrum(left);
  checkSpectrum(right);
  const SpectrumRange a = spectrumRange(left), b = spectrumRange(right);
  auto peak = [](const SpectrumMap& m) { return *std::max_element(m.amplitude.begin(), m.amplitude.end()); };
  SpectrumMap l = left, r = right;
  for (SpectrumMap* m : {&l, &r}) {
    m->speedMin = std::min(a.speedMin, b.speedMin);
    m->speedMax = std::max(a.speedMax, b.speedMax);
    m->frequencyMax = std::max(a.frequencyMax, b.frequencyMax);
    m->amplitudeMax = std::max({peak(left), peak(right), left.amplitudeMax, right.amplitudeMax});
  }
  const FontSet& fonts = renderer.fonts(size.dpi);
  Scene s = blankScene(size);
  const float half = std::floor(float(s.width) / 2);
  drawWaterfall(s, fonts, {0, 0, half, float(s.height)}, l, leftTitle);
  drawWaterfall(s, fonts, {half, 0, float(s.width), float(s.height)}, r, rightTitle);
  return {renderer.render(s), metadataFor("waterfall-comparison", leftTitle + " | " + rightTitle, size)};
}

}  // namespace rotorsim
