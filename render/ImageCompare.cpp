#include "render/ImageCompare.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <stdexcept>
#include <vector>

namespace rotorsim {

bool parseCompareMetric(const std::string& name, CompareMetric& out) {
  if (name == "rmse") out = CompareMetric::Rmse;
  else if (name == "pixel") out = CompareMetric::Pixel;
  else if (name == "ssim") out = CompareMetric::Ssim;
  else return false;
  return true;
}

const char* compareMetricName(CompareMetric m) {
  switch (m) {
    case CompareMetric::Rmse: return "rmse";
    case CompareMetric::Pixel: return "pixel";
    case CompareMetric::Ssim: return "ssim";
  }
  return "?";
}

namespace {
void requireSameSize(const Image& a, const Image& b) {
  if (a.width != b.width || a.height != b.height) throw std::invalid_argument("images differ in size");
}
}  // namespace

double rootMeanSquareDifference(const Image& a, const Image& b) {
  requireSameSize(a, b);
  double sum = 0.0;
  const std::size_t n = std::size_t(a.width) * a.height;
  for (std::size_t p = 0; p < n; ++p)
    for (int c = 0; c < 3; ++c) {
      const double d = double(a.rgba[p * 4 + c]) - double(b.rgba[p * 4 + c]);
      sum += d * d;
    }
  return n ? std::sqrt(sum / double(3 * n)) : 0.0;
}

double differingPixelFraction(const Image& a, const Image& b, int tolerance, int* count) {
  requireSameSize(a, b);
  const std::size_t n = std::size_t(a.width) * a.height;
  int differing = 0;
  for (std::size_t p = 0; p < n; ++p) {
    int largest = 0;
    for (int c = 0; c < 3; ++c) largest = std::max(largest, std::abs(int(a.rgba[p * 4 + c]) - int(b.rgba[p * 4 + c])));
    if (largest > tolerance) ++differing;
  }
  if (count) *count = differing;
  return n ? double(differing) / double(n) : 0.0;
}

namespace {

// Luma Y' = 0.299 R + 0.587 G + 0.114 B (ITU-R BT.601), as in the SSIM paper's grey images.
std::vector<double> luma(const Image& im) {
  std::vector<double> y(std::size_t(im.width) * im.height);
  for (std::size_t p = 0; p < y.size(); ++p)
    y[p] = 0.299 * im.rgba[p * 4] + 0.587 * im.rgba[p * 4 + 1] + 0.114 * im.rgba[p * 4 + 2];
  return y;
}

// Separable Gaussian blur (11 taps, sigma 1.5) with the window renormalised at the borders.
std::vector<double> blur(const std::vector<double>& in, int w, int h) {
  constexpr int R = 5;
  double kernel[2 * R + 1];
  for (int k = -R; k <= R; ++k) kernel[k + R] = std::exp(-0.5 * k * k / (1.5 * 1.5));
  std::vector<double> tmp(in.size()), out(in.size());
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      double s = 0.0, wsum = 0.0;
      for (int k = -R; k <= R; ++k) {
        const int xx = x + k;
        if (xx < 0 || xx >= w) continue;
        s += kernel[k + R] * in[std::size_t(y) * w + xx];
        wsum += kernel[k + R];
      }
      tmp[std::size_t(y) * w + x] = s / wsum;
    }
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      double s = 0.0, wsum = 0.0;
      for (int k = -R; k <= R; ++k) {
        const int yy = y + k;
        if (yy < 0 || yy >= h) continue;
        s += kernel[k + R] * tmp[std::size_t(yy) * w + x];
        wsum += kernel[k + R];
      }
      out[std::size_t(y) * w + x] = s / wsum;
    }
  return out;
}

}  // namespace

double structuralSimilarity(const Image& a, const Image& b) {
  requireSameSize(a, b);
  const int w = a.width, h = a.height;
  const std::vector<double> x = luma(a), y = luma(b);
  std::vector<double> xx(x.size()), yy(x.size()), xy(x.size());
  for (std::size_t p = 0; p < x.size(); ++p) {
    xx[p] = x[p] * x[p];
    yy[p] = y[p] * y[p];
    xy[p] = x[p] * y[p];
  }
  const auto mx = blur(x, w, h), my = blur(y, w, h);
  const auto sxx = blur(xx, w, h), syy = blur(yy, w, h), sxy = blur(xy, w, h);
  // Wang, Bovik, Sheikh, Simoncelli (2004), Eq. 13, dynamic range L = 255.
  const double c1 = (0.01 * 255) * (0.01 * 255), c2 = (0.03 * 255) * (0.03 * 255);
  double sum = 0.0;
  for (std::size_t p = 0; p < x.size(); ++p) {
    const double varX = std::max(sxx[p] - mx[p] * mx[p], 0.0);
    const double varY = std::max(syy[p] - my[p] * my[p], 0.0);
    const double cov = sxy[p] - mx[p] * my[p];
    sum += ((2 * mx[p] * my[p] + c1) * (2 * cov + c2)) /
           ((mx[p] * mx[p] + my[p] * my[p] + c1) * (varX + varY + c2));
  }
  return x.empty() ? 1.0 : sum / double(x.size());
}

CompareResult compareImages(const Image& a, const Image& b, const CompareOptions& options) {
  CompareResult r;
  r.sameSize = a.width == b.width && a.height == b.height;
  if (!r.sameSize) {
    r.value = options.metric == CompareMetric::Ssim ? 0.0 : INFINITY;
    return r;
  }
  differingPixelFraction(a, b, options.pixelTolerance, &r.differingPixels);
  switch (options.metric) {
    case CompareMetric::Rmse:
      r.value = rootMeanSquareDifference(a, b);
      r.alike = r.value <= options.threshold;
      break;
    case CompareMetric::Pixel:
      r.value = double(r.differingPixels) / (double(a.width) * a.height);
      r.alike = r.value <= options.threshold;
      break;
    case CompareMetric::Ssim:
      r.value = structuralSimilarity(a, b);
      r.alike = r.value >= options.threshold;
      break;
  }
  return r;
}

Image differenceImage(const Image& a, const Image& b, int tolerance) {
  requireSameSize(a, b);
  Image d(a.width, a.height);
  for (int y = 0; y < a.height; ++y)
    for (int x = 0; x < a.width; ++x) {
      const Rgba8 p = a.at(x, y), q = b.at(x, y);
      const int largest = std::max({std::abs(p.r - q.r), std::abs(p.g - q.g), std::abs(p.b - q.b)});
      if (largest > tolerance) {
        d.set(x, y, {255, std::uint8_t(std::max(0, 160 - largest / 2)), 0, 255});
      } else {
        // Faded grey context so the red stands out.
        const int grey = 255 - (255 - (p.r * 299 + p.g * 587 + p.b * 114) / 1000) / 4;
        d.set(x, y, {std::uint8_t(grey), std::uint8_t(grey), std::uint8_t(grey), 255});
      }
    }
  return d;
}

}  // namespace rotorsim
