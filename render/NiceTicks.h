#pragma once
// Axis ticks at "nice" numbers (1, 2, 5 x 10^k): P. S. Heckbert, "Nice numbers for graph
// labels", Graphics Gems (1990), pp. 61-63.
#include <string>
#include <vector>

namespace rotorsim {

// Heckbert's nicenum: a nice number near x > 0, rounded (nearest) or not (ceiling).
double niceNumber(double x, bool round);

struct Ticks {
  double axisMin = 0, axisMax = 1;  // the axis range the ticks belong to
  double step = 1;
  int decimals = 0;                 // digits after the point every label needs
  std::vector<double> values;
  std::vector<std::string> labels;  // fixed decimals, "−" as minus sign, no "-0"
};

// Loose labelling (Heckbert): the axis grows to the enclosing tick marks.
Ticks looseTicks(double min, double max, int targetCount = 5);
// Tight: the axis stays [min, max]; only the nice ticks inside it are kept.
Ticks tightTicks(double min, double max, int targetCount = 5);
// Ticks at multiples of a given step inside [min, max] (e.g. 60° for phi).
Ticks stepTicks(double min, double max, double step);

// A number with the given decimals, the typographic minus (U+2212), never "-0".
std::string formatTick(double value, int decimals);

}  // namespace rotorsim
