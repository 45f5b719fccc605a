#include "core/film/SupplyMask.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace rotorsim {

namespace {
constexpr double kTwoPi = 2.0 * std::numbers::pi;
// A free cell's centre closer to an edge than this share of the spacing is treated as this
// close, so that its conductance stays bounded (single-precision factors: a row 1000x the
// others still factorises without pivoting). The floor is a jump in the film as a turning
// hole's edge crosses a cell centre, of the floor's order in the cell's flows: at 0.05 it was
// 0.5 % of the force at every crossing, and the run-up's error control saw it (22 % more
// steps in the resonance window than at 1e-3; no fewer below 1e-3).
constexpr double kMinShare = 1e-3;

double wrapAngle(double a) {  // to (-pi, pi]
  a = std::fmod(a, kTwoPi);
  if (a > std::numbers::pi) a -= kTwoPi;
  if (a <= -std::numbers::pi) a += kTwoPi;
  return a;
}

int nearestColumn(const FilmGrid& g, double angle) {
  double a = std::fmod(angle, kTwoPi);
  if (a < 0) a += kTwoPi;
  const int i = static_cast<int>(std::floor(a / g.dphi));
  return ((i % g.columns) + g.columns) % g.columns;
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

// A feature as a test "is this point inside" plus the distance to its edge along a line.
// Marks held cells, then the edge shares of every face between a held and a free cell.
// Only columns first .. first + count - 1 (wrapping) can hold the feature.
template <class Inside, class EdgeEast, class EdgeNorth>
bool markFeature(const FilmGrid& g, SupplyMask& m, SupplyKind kind, double p, Inside inside,
                 EdgeEast eastEdge, EdgeNorth northEdge, int first = 0, int count = -1) {
  if (count < 0 || count > g.columns) {
    first = 0;
    count = g.columns;
  }
  bool any = false;
  for (int n = 0; n < count; ++n) {
    const int i = (first + n) % g.columns;
    for (int j = 0; j < g.solvedAxial; ++j)
      if (inside(i, j)) {
        m.kind[g.cell(i, j)] = kind;
        m.pressure[g.cell(i, j)] = p;
        any = true;
      }
  }
  if (!any) return false;
  // Faces from the column before the range to the last column of the range.
  for (int n = -1; n < count; ++n) {
    const int i = ((first + n) % g.columns + g.columns) % g.columns;
    const int iE = (i + 1) % g.columns;
    for (int j = 0; j < g.solvedAxial; ++j) {
      const bool a = inside(i, j), b = inside(iE, j);
      if (a != b) m.eastShare[g.cell(i, j)] = std::max(kMinShare, eastEdge(i, j, a));
      if (j + 1 < g.solvedAxial && inside(i, j) != inside(i, j + 1))
        m.northShare[g.cell(i, j)] = std::max(kMinShare, northEdge(i, j, inside(i, j)));
    }
  }
  return true;
}
}  // namespace

void markGrooves(const FilmSpec& spec, const FilmGrid& g, SupplyMask& m) {
  const int n = g.solverCells();
  m.kind.assign(n, SupplyKind::None);
  m.pressure.assign(n, 0.0);
  m.eastShare.assign(n, 1.0);
  m.northShare.assign(n, 1.0);
  for (const CircumferentialGroove& groove : spec.supply.circumferentialGrooves) {
    const double half = 0.5 * groove.width;
    auto inside = [&](int, int j) { return std::abs(g.zCentre(j)) <= half; };
    auto east = [&](int, int, bool) { return 1.0; };
    // Face between j and j+1: the edge at z = -half or +half, measured from the free cell.
    auto north = [&](int, int j, bool lowerHeld) {
      const double zFree = lowerHeld ? g.zCentre(j + 1) : g.zCentre(j);
      const double zEdge = zFree < 0 ? -half : half;
      return std::abs(zFree - zEdge) / g.dz;
    };
    if (!markFeature(g, m, SupplyKind::Groove, groove.pressure, inside, east, north))
      forCentralCells(g, [&](int j) {
        for (int i = 0; i < g.columns; ++i) {
          m.kind[g.cell(i, j)] = SupplyKind::Groove;
          m.pressure[g.cell(i, j)] = groove.pressure;
        }
      });
  }
  for (const AxialGroove& groove : spec.supply.axialGrooves) {
    const double half = 0.5 * groove.angularWidth;
    auto inside = [&](int i, int) { return std::abs(wrapAngle(g.phiCentre(i) - groove.angle)) <= half; };
    auto east = [&](int i, int, bool westHeld) {
      const int iFree = westHeld ? (i + 1) % g.columns : i;
      const double d = wrapAngle(g.phiCentre(iFree) - groove.angle);
      return (std::abs(d) - half) / g.dphi;
    };
    auto north = [&](int, int, bool) { return 1.0; };
    if (!markFeature(g, m, SupplyKind::Groove, groove.pressure, inside, east, north)) {
      const int i = nearestColumn(g, groove.angle);
      for (int j = 0; j < g.solvedAxial; ++j) {
        m.kind[g.cell(i, j)] = SupplyKind::Groove;
        m.pressure[g.cell(i, j)] = groove.pressure;
      }
    }
  }
  m.grooveKind = m.kind;
  m.groovePressure = m.pressure;
  m.grooveEastShare = m.eastShare;
  m.grooveNorthShare = m.northShare;
  m.holeColumns.clear();
  m.holeColumns.reserve(g.columns);
  m.holeColumnListed.assign(g.columns, 0);
  m.holeOffset.assign(g.columns, 0.0);
}

void markHoles(const FilmSpec& spec, const FilmGrid& g, const FilmKinematics& k, SupplyMask& m) {
  // Back to the grooves' part in the columns the last marking wrote (markGrooves leaves the
  // mask equal to its grooves' part, with no such columns).
  for (int i : m.holeColumns) {
    for (int j = 0; j < g.solvedAxial; ++j) {
      const int c = g.cell(i, j);
      m.kind[c] = m.grooveKind[c];
      m.pressure[c] = m.groovePressure[c];
      m.eastShare[c] = m.grooveEastShare[c];
      m.northShare[c] = m.grooveNorthShare[c];
    }
    m.holeColumnListed[i] = 0;
  }
  m.holeColumns.clear();
  const double R = spec.radius;
  for (const SupplyHoles& holes : spec.supply.holes) {
    const double bodyAngle = holes.onOuterBody ? k.outerAngle : k.innerAngle;
    const double r = 0.5 * holes.diameter;
    const bool listed = !holes.angles.empty();
    const int count = listed ? static_cast<int>(holes.angles.size()) : holes.count;
    for (int n = 0; n < count; ++n) {
      const double local = listed ? holes.angles[n] : holes.firstAngle + kTwoPi * n / holes.count;
      const double centre = local + bodyAngle;
      // Columns within the hole's angular half-width (+1 for safety) of its centre; the
      // faces reach one column further on either side.
      const int reach = static_cast<int>(std::ceil(r / g.dx)) + 1;
      const int first = ((nearestColumn(g, centre) - reach) % g.columns + g.columns) % g.columns;
      const int span = std::min(2 * reach + 1, g.columns);
      for (int q = -1; q <= span; ++q) {
        const int i = ((first + q) % g.columns + g.columns) % g.columns;
        m.holeOffset[i] = R * wrapAngle(g.phiCentre(i) - centre);
        if (q < span && !m.holeColumnListed[i]) {
          m.holeColumnListed[i] = 1;
          m.holeColumns.push_back(i);
        }
      }
      const double* x = m.holeOffset.data();
      auto inside = [&](int i, int j) {
        const double xi = x[i], z = g.zCentre(j);
        return std::abs(xi) <= r && xi * xi + z * z <= r * r;
      };
      // Along the line z = z_j the circle spans |x| <= sqrt(r^2 - z^2).
      auto east = [&](int i, int j, bool westHeld) {
        const int iFree = westHeld ? (i + 1) % g.columns : i;
        const double z = g.zCentre(j);
        const double xEdge = std::sqrt(std::max(0.0, r * r - z * z));
        return (std::abs(x[iFree]) - xEdge) / g.dx;
      };
      auto north = [&](int i, int j, bool lowerHeld) {
        const double zFree = lowerHeld ? g.zCentre(j + 1) : g.zCentre(j);
        const double xi = x[i];
        const double zEdge = std::sqrt(std::max(0.0, r * r - xi * xi));
        return (std::abs(zFree) - zEdge) / g.dz;
      };
      if (!markFeature(g, m, SupplyKind::Hole, holes.pressure, inside, east, north, first, 2 * reach + 1)) {
        const int i = nearestColumn(g, centre);
        forCentralCells(g, [&](int j) {
          m.kind[g.cell(i, j)] = SupplyKind::Hole;
          m.pressure[g.cell(i, j)] = holes.pressure;
        });
      }
    }
  }
}

}  // namespace rotorsim
