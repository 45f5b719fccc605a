#include "core/film/SupplyMask.h"

#include <algorithm>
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

void hold(SupplyMask& m, int cell, SupplyKind kind, double p, double coverage = 1.0) {
  if (coverage <= m.coverage[cell]) return;  // the larger cover wins where features overlap
  m.kind[cell] = kind;
  m.pressure[cell] = p;
  m.coverage[cell] = std::min(coverage, 1.0);
}

double overlap(double a0, double a1, double b0, double b1) {
  return std::max(0.0, std::min(a1, b1) - std::max(a0, b0));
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
  m.coverage.assign(g.solverCells(), 0.0);
  for (const CircumferentialGroove& groove : spec.supply.circumferentialGrooves) {
    bool any = false;
    for (int j = 0; j < g.solvedAxial; ++j) {
      const double z = g.zCentre(j);
      const double share = overlap(z - 0.5 * g.dz, z + 0.5 * g.dz, -0.5 * groove.width, 0.5 * groove.width) / g.dz;
      if (share > 0.0) {
        any = true;
        for (int i = 0; i < g.columns; ++i) hold(m, g.cell(i, j), SupplyKind::Groove, groove.pressure, share);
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
      const double d = wrapAngle(g.phiCentre(i) - groove.angle);
      const double share =
          overlap(d - 0.5 * g.dphi, d + 0.5 * g.dphi, -0.5 * groove.angularWidth, 0.5 * groove.angularWidth) / g.dphi;
      if (share > 0.0) {
        any = true;
        for (int j = 0; j < g.solvedAxial; ++j) hold(m, g.cell(i, j), SupplyKind::Groove, groove.pressure, share);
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
    if (m.kind[c] == SupplyKind::Hole) {
      m.kind[c] = SupplyKind::None;
      m.coverage[c] = 0.0;
    }
  constexpr int kSamples = 8;  // per direction, for the covered share of a cell
  for (const SupplyHoles& holes : spec.supply.holes) {
    const double bodyAngle = holes.onOuterBody ? k.outerAngle : k.innerAngle;
    const double r = 0.5 * holes.diameter;
    for (int n = 0; n < holes.count; ++n) {
      const double centre = holes.firstAngle + bodyAngle + kTwoPi * n / holes.count;
      bool any = false;
      for (int i = 0; i < g.columns; ++i) {
        const double x = spec.radius * wrapAngle(g.phiCentre(i) - centre);
        if (std::abs(x) > r + g.dx) continue;
        for (int j = 0; j < g.solvedAxial; ++j) {
          const double z = g.zCentre(j);
          if (std::abs(z) > r + g.dz) continue;
          int inside = 0;
          for (int a = 0; a < kSamples; ++a)
            for (int b = 0; b < kSamples; ++b) {
              const double xs = x + ((a + 0.5) / kSamples - 0.5) * g.dx;
              const double zs = z + ((b + 0.5) / kSamples - 0.5) * g.dz;
              inside += xs * xs + zs * zs <= r * r;
            }
          if (inside > 0) {
            hold(m, g.cell(i, j), SupplyKind::Hole, holes.pressure, double(inside) / (kSamples * kSamples));
            any = true;
          }
        }
      }
      if (!any) {
        const int i = nearestColumn(g, centre);
        forCentralCells(g, [&](int j) { hold(m, g.cell(i, j), SupplyKind::Hole, holes.pressure); });
      }
    }
  }
}

}  // namespace rotorsim
