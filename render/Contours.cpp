#include "render/Contours.h"

namespace rotorsim {

std::vector<ContourSegment> contourSegments(const std::vector<double>& v, int columns, int rows, double level) {
  std::vector<ContourSegment> out;
  auto at = [&](int c, int r) { return v[std::size_t(r) * columns + c]; };
  for (int r = 0; r + 1 < rows; ++r)
    for (int c = 0; c + 1 < columns; ++c) {
      // Corners counter-clockwise: 0 (c,r), 1 (c+1,r), 2 (c+1,r+1), 3 (c,r+1).
      const double f[4] = {at(c, r), at(c + 1, r), at(c + 1, r + 1), at(c, r + 1)};
      const Point2 p[4] = {{float(c), float(r)}, {float(c + 1), float(r)}, {float(c + 1), float(r + 1)},
                           {float(c), float(r + 1)}};
      int mask = 0;
      for (int k = 0; k < 4; ++k) mask |= (f[k] > level) << k;
      if (mask == 0 || mask == 15) continue;
      // The crossing on edge k (corner k to corner k+1).
      auto cross = [&](int k) {
        const int m = (k + 1) % 4;
        const double t = (level - f[k]) / (f[m] - f[k]);
        return Point2{float(p[k].x + t * (p[m].x - p[k].x)), float(p[k].y + t * (p[m].y - p[k].y))};
      };
      std::vector<int> edges;
      for (int k = 0; k < 4; ++k)
        if (((mask >> k) & 1) != ((mask >> ((k + 1) % 4)) & 1)) edges.push_back(k);
      if (edges.size() == 2) {
        out.push_back({cross(edges[0]), cross(edges[1])});
      } else {
        // Saddle (corners 0,2 on one side, 1,3 on the other): the mean decides which
        // pairs of edges connect.
        const double mean = (f[0] + f[1] + f[2] + f[3]) / 4;
        const bool centreAbove = mean > level;
        const bool corner0Above = mask & 1;
        if (centreAbove == corner0Above) {
          out.push_back({cross(0), cross(1)});
          out.push_back({cross(2), cross(3)});
        } else {
          out.push_back({cross(3), cross(0)});
          out.push_back({cross(1), cross(2)});
        }
      }
    }
  return out;
}

}  // namespace rotorsim
