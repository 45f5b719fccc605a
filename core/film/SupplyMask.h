#pragma once
// Which solver cells a supply feature holds at its pressure, and where its edge lies.
// Grooves are fixed in the film's frame and marked once; holes turn with their body and are
// marked again for every solve. A cell whose centre lies inside a feature is held
// (Dirichlet). Between a free cell and a held one, the feature's edge generally does not sit
// on the cell face: the pressure-flow conductance of that face then uses the true distance
// from the free cell's centre to the edge (a Shortley-Weller boundary), so the supply's
// size is seen exactly on every grid and the load converges at second order instead of the
// first (a feature made of whole cells makes the load converge erratically). A feature
// that holds no cell centre at all still holds the nearest cell(s), so a coarse grid never
// loses its supply.
#include <vector>

#include "core/film/FilmGrid.h"
#include "core/film/FilmKinematics.h"
#include "core/film/FilmSpec.h"

namespace rotorsim {

enum class SupplyKind : unsigned char { None = 0, Groove = 1, Hole = 2 };

struct SupplyMask {
  std::vector<SupplyKind> kind;  // per solver cell
  std::vector<double> pressure;  // held pressure [Pa, absolute] where kind != None
  // Per solver cell c = (i, j): for the face to (i+1, j) ("east") and to (i, j+1)
  // ("north"), the distance from the free cell's centre to the feature's edge as a share
  // of the centre spacing, in (0, 1]; 1 where the face is not a feature edge.
  std::vector<double> eastShare, northShare;
  // The grooves' part, kept so holes can be re-marked over it.
  std::vector<SupplyKind> grooveKind;
  std::vector<double> groovePressure, grooveEastShare, grooveNorthShare;
  // What markHoles changed over the grooves' part: the columns it wrote (the next marking
  // restores only these; a hole spans a few columns of a film's hundreds of cells), and each
  // column's angle to the hole being marked, R * (phi_i - hole centre), wrapped once per
  // column instead of once per cell and face. Sized by markGrooves.
  std::vector<int> holeColumns;
  std::vector<char> holeColumnListed;  // per column: in holeColumns
  std::vector<double> holeOffset;
};

void markGrooves(const FilmSpec& spec, const FilmGrid& grid, SupplyMask& mask);
void markHoles(const FilmSpec& spec, const FilmGrid& grid, const FilmKinematics& k,
               SupplyMask& mask);

}  // namespace rotorsim
