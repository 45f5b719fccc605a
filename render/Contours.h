#pragma once
// Iso-lines of a scalar field on a regular grid of nodes (marching squares, linear
// interpolation along cell edges). Segments come back in grid coordinates: x = column
// index, y = row index (fractional).
#include <vector>

#include "render/PolylineThinning.h"

namespace rotorsim {

struct ContourSegment {
  Point2 a, b;
};

// values[row * columns + column]; saddle cells are split by the cell's mean value.
std::vector<ContourSegment> contourSegments(const std::vector<double>& values, int columns, int rows, double level);

}  // namespace rotorsim
