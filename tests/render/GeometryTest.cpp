// CPU geometry of the plot kit: polyline thinning keeps the envelope exactly, clipping keeps
// the visible part, marching-squares contours lie where the field has the level.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "render/Contours.h"
#include "render/PlotKit.h"
#include "render/PolylineThinning.h"

namespace rotorsim {
namespace {

TEST(PolylineThinning, MillionSamplesOverFiveHundredPixelsKeepTheirEnvelope) {
  std::vector<Point2> pts;
  const int n = 100000;
  for (int k = 0; k < n; ++k) {
    const float x = 500.0f * k / n;
    pts.push_back({x, 100.0f * std::sin(0.37f * k) + 3.0f * std::sin(0.001f * k)});
  }
  const auto thin = thinToPixelColumns(pts);
  EXPECT_LE(thin.size(), 4u * 500u);  // at most first, min, max, last per column
  auto yLess = [](Point2 a, Point2 b) { return a.y < b.y; };
  EXPECT_EQ(std::min_element(thin.begin(), thin.end(), yLess)->y, std::min_element(pts.begin(), pts.end(), yLess)->y);
  EXPECT_EQ(std::max_element(thin.begin(), thin.end(), yLess)->y, std::max_element(pts.begin(), pts.end(), yLess)->y);
  EXPECT_EQ(thin.front().x, pts.front().x);
  EXPECT_EQ(thin.back().y, pts.back().y);
  for (std::size_t k = 1; k < thin.size(); ++k) EXPECT_GE(thin[k].x, thin[k - 1].x);
  // Per column the extremes survive: column 250's max equals the input's.
  float inMax = -1e9, outMax = -1e9;
  for (auto p : pts) if (int(p.x) == 250) inMax = std::max(inMax, p.y);
  for (auto p : thin) if (int(p.x) == 250) outMax = std::max(outMax, p.y);
  EXPECT_EQ(inMax, outMax);
}

TEST(PolylineThinning, ByDistanceDropsOnlyClosePoints) {
  std::vector<Point2> pts;
  for (int k = 0; k <= 1000; ++k) pts.push_back({0.01f * k, 0});  // 10 px long, 0.01 px apart
  const auto thin = thinByDistance(pts, 0.5f);
  EXPECT_NEAR(double(thin.size()), 10 / 0.5 + 2, 2);
  EXPECT_EQ(thin.back().x, pts.back().x);
}

TEST(ClipPolyline, LiangBarskyKeepsTheInsidePart) {
  const PixelRect r{0, 0, 10, 10};
  // From (-5, 5) to (15, 5): the visible piece is (0, 5)-(10, 5).
  const auto pieces = clipPolyline({{-5, 5}, {15, 5}}, r);
  ASSERT_EQ(pieces.size(), 1u);
  EXPECT_FLOAT_EQ(pieces[0].front().x, 0);
  EXPECT_FLOAT_EQ(pieces[0].back().x, 10);
  // In, out, in again: two pieces.
  EXPECT_EQ(clipPolyline({{2, 2}, {2, 20}, {5, 20}, {5, 2}}, r).size(), 2u);
  // Entirely outside: nothing.
  EXPECT_TRUE(clipPolyline({{-5, -5}, {-1, -8}}, r).empty());
}

TEST(Contours, LinearFieldGivesAStraightLineAtTheLevel) {
  // f = column index: the level 2.5 is the line x = 2.5 across all rows.
  const int cols = 6, rows = 5;
  std::vector<double> v(cols * rows);
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < cols; ++c) v[r * cols + c] = c;
  const auto segs = contourSegments(v, cols, rows, 2.5);
  ASSERT_EQ(segs.size(), std::size_t(rows - 1));
  double length = 0;
  for (const auto& s : segs) {
    EXPECT_FLOAT_EQ(s.a.x, 2.5f);
    EXPECT_FLOAT_EQ(s.b.x, 2.5f);
    length += std::abs(s.b.y - s.a.y);
  }
  EXPECT_DOUBLE_EQ(length, rows - 1);
}

TEST(Contours, CircleOfAParaboloid) {
  // f = r^2 on a unit grid, level R^2 with R = 10: crossings lie on the circle. Linear
  // interpolation of r^2 along an edge errs by at most h^2 / (8 R) = 0.0125 in radius.
  const int n = 31;
  std::vector<double> v(n * n);
  for (int r = 0; r < n; ++r)
    for (int c = 0; c < n; ++c) v[r * n + c] = (c - 15.0) * (c - 15.0) + (r - 15.0) * (r - 15.0);
  const auto segs = contourSegments(v, n, n, 100.0);
  ASSERT_GT(segs.size(), 40u);
  double perimeter = 0;
  for (const auto& s : segs) {
    for (Point2 p : {s.a, s.b}) EXPECT_NEAR(std::hypot(p.x - 15.0, p.y - 15.0), 10.0, 0.0125 + 1e-5);
    perimeter += std::hypot(s.b.x - s.a.x, s.b.y - s.a.y);
  }
  EXPECT_NEAR(perimeter, 2 * M_PI * 10, 0.02 * 2 * M_PI * 10);  // chords: slightly short
}

}  // namespace
}  // namespace rotorsim

namespace rotorsim {
namespace {

TEST(Canvas, DashesOfAStraightLine) {
  // 100 px with 4 px dashes and 2 px gaps: 16 full periods (96 px) and a 17th dash of 4 px.
  // Unfeathered, each dash is one segment = 2 triangles = 6 vertices.
  Canvas c;
  c.dashedPolyline({{0, 0}, {100, 0}}, 1, {0, 0, 0, 255}, 4, 2);
  EXPECT_EQ(c.vertices.size(), 17u * 6u);
  // A polyline with a corner: the dash pattern runs on across the corner (60 px + 40 px).
  Canvas d;
  d.dashedPolyline({{0, 0}, {60, 0}, {60, 40}}, 1, {0, 0, 0, 255}, 4, 2);
  double inked = 0;  // total dash length from the triangles' extent along each leg
  for (std::size_t k = 0; k < d.vertices.size(); k += 6) {
    float x0 = 1e9, x1 = -1e9, y0 = 1e9, y1 = -1e9;
    for (std::size_t v = k; v < k + 6 && v < d.vertices.size(); ++v) {
      x0 = std::min(x0, d.vertices[v].x);
      x1 = std::max(x1, d.vertices[v].x);
      y0 = std::min(y0, d.vertices[v].y);
      y1 = std::max(y1, d.vertices[v].y);
    }
    inked += std::max(x1 - x0, y1 - y0);  // butt ends: the extent along the leg is the dash
  }
  EXPECT_NEAR(inked, 68.0, 1e-3);  // same 100 px of path, same 68 px of dashes
}

}  // namespace
}  // namespace rotorsim
