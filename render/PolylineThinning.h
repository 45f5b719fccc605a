#pragma once
// Long polylines thinned to what the pixel grid can show. A time series of 10^6 samples
// over 1000 px keeps at most four points per pixel column (first, min, max, last), so
// its envelope and every peak survive exactly; a curve (orbit) drops points closer than
// a given distance to the last point kept.
#include <vector>

namespace rotorsim {

struct Point2 {
  float x = 0, y = 0;
};

// Points in pixel coordinates with x non-decreasing (a time series or spectrum).
std::vector<Point2> thinToPixelColumns(const std::vector<Point2>& points);
// Any curve; the first and last point are always kept.
std::vector<Point2> thinByDistance(const std::vector<Point2>& points, float minDistance);

}  // namespace rotorsim
