#pragma once
// Which solver cells a supply feature holds at its pressure: grooves are fixed in the
// film's frame and marked once; holes turn with their body and are marked again for every
// solve. Each cell gets the fraction of its area the feature covers: a fully covered cell is
// held (Dirichlet), a partly covered one blends its flow balance with the held pressure in
// proportion, so the supply's size does not jump from one grid to the next (a feature that
// only holds whole cells makes the load converge erratically under refinement). A feature
// that covers no cell at all still holds the nearest cell(s), so a coarse grid never loses
// its supply.
#include <vector>

#include "core/film/FilmGrid.h"
#include "core/film/FilmKinematics.h"
#include "core/film/FilmSpec.h"

namespace rotorsim {

enum class SupplyKind : unsigned char { None = 0, Groove = 1, Hole = 2 };

struct SupplyMask {
  std::vector<SupplyKind> kind;  // per solver cell
  std::vector<double> pressure;  // held pressure [Pa, absolute] where kind != None
  std::vector<double> coverage;  // covered share of the cell's area [0, 1]
};

void markGrooves(const FilmSpec& spec, const FilmGrid& grid, SupplyMask& mask);
void markHoles(const FilmSpec& spec, const FilmGrid& grid, const FilmKinematics& k,
               SupplyMask& mask);

}  // namespace rotorsim
