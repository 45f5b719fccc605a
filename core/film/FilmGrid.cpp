#include "core/film/FilmGrid.h"

#include <cmath>
#include <numbers>

namespace rotorsim {

double FilmGrid::zCentre(int j) const {
  const double L = dz * cellsAxial;
  return -0.5 * L + (j + 0.5) * dz;
}

int FilmGrid::solverCellOfFull(int i, int jFull) const {
  const int j = (symmetric && jFull >= solvedAxial) ? cellsAxial - 1 - jFull : jFull;
  return cell(i, j);
}

FilmGrid makeFilmGrid(const FilmSpec& spec) {
  FilmGrid g;
  g.columns = spec.cellsCircumferential;
  g.cellsAxial = spec.cellsAxial;
  // Every supply feature rotorsim models sits at the mid-plane or spans the whole length
  // and the gap has no tilt, so the film is symmetric about z = 0 whenever N_z is even.
  g.symmetric = spec.useMidPlaneSymmetry && spec.cellsAxial % 2 == 0;
  g.solvedAxial = g.symmetric ? spec.cellsAxial / 2 : spec.cellsAxial;
  g.dphi = 2.0 * std::numbers::pi / g.columns;
  g.dx = spec.radius * g.dphi;
  g.dz = spec.length / spec.cellsAxial;
  g.cellArea = g.dx * g.dz;
  g.cosCentre.resize(g.columns);
  g.sinCentre.resize(g.columns);
  g.cosFace.resize(g.columns);
  g.sinFace.resize(g.columns);
  g.foldedColumn.resize(g.columns);
  const int N = g.columns;
  for (int i = 0; i < N; ++i) {
    g.cosCentre[i] = std::cos(g.phiCentre(i));
    g.sinCentre[i] = std::sin(g.phiCentre(i));
    g.cosFace[i] = std::cos((i + 1) * g.dphi);
    g.sinFace[i] = std::sin((i + 1) * g.dphi);
    g.foldedColumn[i] = (i <= (N - 1) / 2) ? 2 * i : 2 * (N - 1 - i) + 1;
  }
  return g;
}

}  // namespace rotorsim
