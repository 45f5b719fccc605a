#pragma once
// How alike two images are, for golden-image tests and `rotorsim compare`.
//   rmse : root mean square difference over R, G, B of all pixels, in 8-bit levels
//          (0 = identical, 255 = black vs white everywhere).
//   pixel: fraction of pixels whose largest channel difference exceeds pixelTolerance.
//   ssim : mean structural similarity of the luma (Wang et al. 2004, 11x11 Gaussian
//          window, sigma 1.5, K1 = 0.01, K2 = 0.03); 1 = identical.
// Alpha is ignored: figures are opaque.
#include <string>

#include "render/Image.h"

namespace rotorsim {

enum class CompareMetric { Rmse, Pixel, Ssim };

// "rmse", "pixel", "ssim"; false if unknown.
bool parseCompareMetric(const std::string& name, CompareMetric& out);
const char* compareMetricName(CompareMetric m);

struct CompareOptions {
  CompareMetric metric = CompareMetric::Rmse;
  double threshold = 1.0;   // alike when rmse/pixel <= threshold, or ssim >= threshold
  int pixelTolerance = 32;  // for the pixel metric [8-bit levels]
};

struct CompareResult {
  bool sameSize = false;
  double value = 0.0;      // the chosen metric
  bool alike = false;
  int differingPixels = 0;  // pixels with a channel differing by more than pixelTolerance
};

double rootMeanSquareDifference(const Image& a, const Image& b);
double differingPixelFraction(const Image& a, const Image& b, int tolerance, int* count = nullptr);
double structuralSimilarity(const Image& a, const Image& b);

// Images of different size are "different" (sameSize = false, alike = false).
CompareResult compareImages(const Image& a, const Image& b, const CompareOptions& options);

// A picture of where they differ: grey copy of `a`, differing pixels in red, brightness
// by the size of the difference. Same size as a; requires same-size inputs.
Image differenceImage(const Image& a, const Image& b, int tolerance = 0);

}  // namespace rotorsim
