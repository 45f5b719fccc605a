#include "core/film/SupplyMask.h"

#include <cmath>
#include <numbers>

namespace rotorsim {

namespace {
constexpr double kTwoPi = 2.0 * std::numbers::pi;

double wrapAngle(double a) {  // to (-pi, pi]
  a = std::fmod(a, kTwoPi);
  if (a > std::numbers::pi) a -= kTwoPi;
  if (a <= -std::numbers::pi) a += kTwoPi;
  return a;
}

int nearestColumn(const FilmGrid& g, double angle) {
  double a = std::fmod(angle, kTwoPi);
  if (a < 0) a += kTwoPi;
  int i = static_cast<int>(std::floor(a / g.dphi));
  return ((i % g.columns) + g.columns) % g.columns;
}

void hold(SupplyMask& m, int cell, SupplyKind kind, double p) {
  m.kind[cell] = kind;
  m.pressure[cell] = p;
}

// The solved cells next to the mid-plane: one when symmetric (the top solved cell), else
// the one or two cells nearest z = 0.
template <class F>
void forCentralCells(const FilmGrid& g, F&& f) {
  if (g.symmetric) {
    f(g.solvedAxial - 1);
  } else if (g.cellsAxial % 2 == 0) {
    f(g.cellsAxial / 2 - 1);
    f(g.cellsAxial / 2);
  } else {
    f(g.cellsAxial / 2);
  }
}
}  // namespace

void markGrooves(const FilmSpec& spec, const FilmGrid& g, SupplyMask& m) {
  m.kind.assign(g.solverCells(), SupplyKind::None);
  m.pressure.assign(g.solverCells(), 0.0);
  for (const CircumferentialGroove& groove : spec.supply.circumferentialGrooves) {
    bool any = false;
    for (int j = 0; j < g.solvedAxial; ++j) {
      if (std::abs(g.zCentre(j)) <= 0.5 * groove.width) {
        any = true;
        for (int i = 0; i < g.columns; ++i) hold(m, g.cell(i, j), SupplyKind::Groove, groove.pressure);
      }
    }
    if (!any)
      forCentralCells(g, [&](int j) {
        for (int i = 0; i < g.columns; ++i) hold(m, g.cell(i, j), SupplyKind::Groove, groove.pressure);
      });
  }
  for (const AxialGroove& groove : spec.supply.axialGrooves) {
    bool any = false;
    for (int i = 0; i < g.columns; ++i) {
      if (std::abs(wrapAngle(g.phiCentre(i) - groove.angle)) <= 0.5 * groove.angularWidth) {
        any = true;
        for (int j = 0; j < g.solvedAxial; ++j) hold(m, g.cell(i, j), SupplyKind::Groove, groove.pressure);
      }
    }
    if (!any) {
      const int i = nearestColumn(g, groove.angle);
      for (int j = 0; j < g.solvedAxial; ++j) hold(m, g.cell(i, j), SupplyKind::Groove, groove.pressure);
    }
  }
}

void markHoles(const FilmSpec& spec, const FilmGrid& g, const FilmKinematics& k, SupplyMask& m) {
  // Clear the holes of the previous solve; grooves stay.
  for (size_t c = 0; c < m.kind.size(); ++c)
    if (m.kind[c] == SupplyKind::Hole) m.kind[c] = SupplyKind::None;
  for (const SupplyHoles& holes : spec.supply.holes) {
    const double bodyAngle = holes.onOuterBody ? k.outerAngle : k.innerAngle;
    const double r = 0.5 * holes.diameter;
    for (int n = 0; n < holes.count; ++n) {
      const double centre = holes.firstAngle + bodyAngle + kTwoPi * n / holes.count;
      bool any = false;
      for (int i = 0; i < g.columns; ++i) {
        const double x = spec.radius * wrapAngle(g.phiCentre(i) - centre);
        if (std::abs(x) > r) continue;
        for (int j = 0; j < g.solvedAxial; ++j) {
          const double z = g.zCentre(j);
          if (x * x + z * z <= r * r && m.kind[g.cell(i, j)] != SupplyKind::Groove) {
            hold(m, g.cell(i, j), SupplyKind::Hole, holes.pressure);
            any = true;
          }
        }
      }
      if (!any) {
        const int i = nearestColumn(g, centre);
        forCentralCells(g, [&](int j) {
          if (m.kind[g.cell(i, j)] != SupplyKind::Groove)
            hold(m, g.cell(i, j), SupplyKind::Hole, holes.pressure);
        });
      }
    }
  }
}

}  // namespace rotorsim
