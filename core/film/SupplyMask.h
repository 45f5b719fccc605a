#pragma once
// Which solver cells a supply feature holds at its pressure (Dirichlet cells): grooves are
// fixed in the film's frame and marked once; holes turn with their body and are marked
// again for every solve. A feature narrower than a cell still holds the nearest cell(s),
// so a coarse grid never loses its supply.
#include <vector>

#include "core/film/FilmGrid.h"
#include "core/film/FilmKinematics.h"
#include "core/film/FilmSpec.h"

namespace rotorsim {

enum class SupplyKind : unsigned char { None = 0, Groove = 1, Hole = 2 };

struct SupplyMask {
  std::vector<SupplyKind> kind;  // per solver cell
  std::vector<double> pressure;  // held pressure [Pa, absolute] where kind != None
};

void markGrooves(const FilmSpec& spec, const FilmGrid& grid, SupplyMask& mask);
void markHoles(const FilmSpec& spec, const FilmGrid& grid, const FilmKinematics& k,
               SupplyMask& mask);

}  // namespace rotorsim
