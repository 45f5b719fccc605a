// Image comparison against pairs whose difference is known in closed form.
#include <gtest/gtest.h>

#include <cmath>

#include "render/ImageCompare.h"

namespace rotorsim {
namespace {

Image stripes(int w, int h, int shift) {
  Image im(w, h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const std::uint8_t v = ((x + shift) % 2) ? 255 : 0;
      im.set(x, y, {v, v, v, 255});
    }
  return im;
}

Image gradient(int w, int h) {
  Image im(w, h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) im.set(x, y, {std::uint8_t(40 + x), std::uint8_t(60 + y), std::uint8_t(100), 255});
  return im;
}

TEST(ImageCompare, IdenticalImages) {
  const Image a = gradient(64, 48);
  EXPECT_EQ(rootMeanSquareDifference(a, a), 0.0);
  EXPECT_EQ(differingPixelFraction(a, a, 0), 0.0);
  EXPECT_NEAR(structuralSimilarity(a, a), 1.0, 1e-12);
  const CompareResult r = compareImages(a, a, {CompareMetric::Rmse, 0.0});
  EXPECT_TRUE(r.alike);
}

TEST(ImageCompare, ConstantOffsetGivesThatRmse) {
  // Every channel of every pixel +10 levels: rmse = sqrt(mean(10^2)) = 10 exactly.
  const Image a = gradient(64, 48);
  Image b = a;
  for (std::size_t k = 0; k < b.rgba.size(); k += 4)
    for (int c = 0; c < 3; ++c) b.rgba[k + c] += 10;
  EXPECT_DOUBLE_EQ(rootMeanSquareDifference(a, b), 10.0);
  EXPECT_EQ(differingPixelFraction(a, b, 9), 1.0);
  EXPECT_EQ(differingPixelFraction(a, b, 10), 0.0);
  EXPECT_FALSE(compareImages(a, b, {CompareMetric::Rmse, 5.0}).alike);
  EXPECT_TRUE(compareImages(a, b, {CompareMetric::Rmse, 10.0}).alike);
}

TEST(ImageCompare, CheckerboardNoiseOfKnownAmplitude) {
  // +-d on alternating pixels (all channels): every difference has magnitude d, rmse = d.
  const Image a = gradient(50, 40);
  Image b = a;
  const int d = 7;
  for (int y = 0; y < 40; ++y)
    for (int x = 0; x < 50; ++x) {
      Rgba8 p = b.at(x, y);
      const int s = ((x + y) % 2) ? d : -d;
      p.r = std::uint8_t(p.r + s);
      p.g = std::uint8_t(p.g + s);
      p.b = std::uint8_t(p.b + s);
      b.set(x, y, p);
    }
  EXPECT_DOUBLE_EQ(rootMeanSquareDifference(a, b), d);
}

TEST(ImageCompare, OnePixelShiftOfBlackWhiteStripes) {
  // Shifting 0/255 stripes of period 2 by one pixel swaps every pixel: rmse = 255.
  const Image a = stripes(40, 10, 0), b = stripes(40, 10, 1);
  EXPECT_DOUBLE_EQ(rootMeanSquareDifference(a, b), 255.0);
  EXPECT_EQ(differingPixelFraction(a, b, 32), 1.0);
  const Image d = differenceImage(a, b, 0);
  EXPECT_EQ(d.at(3, 3).r, 255);
  EXPECT_LT(d.at(3, 3).g, 255);  // red: differs
}

TEST(ImageCompare, SsimOfUniformImagesIsTheLuminanceTerm) {
  // Uniform grey a and b: variances and covariance vanish, so SSIM = (2ab + C1)/(a^2 + b^2 + C1)
  // with C1 = (0.01 * 255)^2 (Wang et al. 2004, Eq. 13).
  const double a = 100, b = 110, c1 = std::pow(0.01 * 255, 2);
  const Image A(16, 16, {100, 100, 100, 255}), B(16, 16, {110, 110, 110, 255});
  EXPECT_NEAR(structuralSimilarity(A, B), (2 * a * b + c1) / (a * a + b * b + c1), 1e-9);
  // Structure matters: stripes vs their shift share mean and variance but anti-correlate.
  EXPECT_LT(structuralSimilarity(stripes(40, 20, 0), stripes(40, 20, 1)), 0.0);
}

TEST(ImageCompare, DifferentSizesAreDifferent) {
  const CompareResult r = compareImages(Image(4, 4), Image(5, 4), {});
  EXPECT_FALSE(r.sameSize);
  EXPECT_FALSE(r.alike);
}

TEST(ImageCompare, MetricNames) {
  CompareMetric m;
  EXPECT_TRUE(parseCompareMetric("ssim", m));
  EXPECT_EQ(m, CompareMetric::Ssim);
  EXPECT_FALSE(parseCompareMetric("psnr", m));
}

}  // namespace
}  // namespace rotorsim
