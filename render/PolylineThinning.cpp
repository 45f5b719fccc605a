#include "render/PolylineThinning.h"

#include <cmath>

namespace rotorsim {

std::vector<Point2> thinToPixelColumns(const std::vector<Point2>& points) {
  std::vector<Point2> out;
  if (points.size() <= 4) return points;
  out.reserve(points.size() < 4096 ? points.size() : 4096);
  std::size_t start = 0;
  while (start < points.size()) {
    const float column = std::floor(points[start].x);
    std::size_t end = start, lo = start, hi = start;
    while (end < points.size() && std::floor(points[end].x) == column) {
      if (points[end].y < points[lo].y) lo = end;
      if (points[end].y > points[hi].y) hi = end;
      ++end;
    }
    // Keep first, min, max, last of the column in the order they occur.
    std::size_t keep[4] = {start, lo < hi ? lo : hi, lo < hi ? hi : lo, end - 1};
    for (int k = 0; k < 4; ++k)
      if (k == 0 || keep[k] != keep[k - 1]) out.push_back(points[keep[k]]);
    start = end;
  }
  return out;
}

std::vector<Point2> thinByDistance(const std::vector<Point2>& points, float minDistance) {
  if (points.size() <= 2) return points;
  std::vector<Point2> out{points.front()};
  const float d2 = minDistance * minDistance;
  for (std::size_t k = 1; k + 1 < points.size(); ++k) {
    const float dx = points[k].x - out.back().x, dy = points[k].y - out.back().y;
    if (dx * dx + dy * dy >= d2) out.push_back(points[k]);
  }
  out.push_back(points.back());
  return out;
}

}  // namespace rotorsim
