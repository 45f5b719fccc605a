#pragma once
// A film's lubricant fraction and pressure averaged over fixed patches of its surface: 1/16 of
// the circumference by 1/4 of the length (22.5 deg x L/4), whatever the grid. The one-cell
// F_min and p_max of a solve (FilmResult) are a single cell's values, and a cell shrinks with
// the grid: beside a cavitation boundary or a hole edge they need not converge as the grid is
// refined. A patch's mean is an integral over a fixed area and does (at the order of the
// midpoint rule, 2, where the field is smooth).
//
// Cell (i, j) of an N_phi x N_z grid belongs to patch (floor(16 i / N_phi), floor(4 j / N_z));
// on grids whose sizes are multiples of 16 and 4 every patch has the same cells' area.
#include "core/film/FilmResult.h"

namespace rotorsim {

inline constexpr int kPatchesCircumferential = 16, kPatchesAxial = 4;

// The first of `cells` cells (along one direction) that lies in patch p of `patches`: cell c
// is in patch floor(patches c / cells), so patch p holds cells firstCellOfPatch(p) ..
// firstCellOfPatch(p + 1) - 1, a contiguous range.
constexpr int firstCellOfPatch(int p, int patches, int cells) { return (p * cells + patches - 1) / patches; }

struct PatchExtremes {
  double minFraction = 1.0;  // smallest patch mean of F [-] (cells held by a supply left out)
  double maxPressure = 0.0;  // largest patch mean of p [Pa, absolute]
};

// From a result's fields. No allocation.
PatchExtremes patchExtremes(const FilmResult& result);

}  // namespace rotorsim
