#include "core/film/FilmPatches.h"

#include <algorithm>
#include <cstddef>

namespace rotorsim {

// The rows and the columns of a patch are contiguous ranges (firstCellOfPatch), so the sums
// run over contiguous stretches of each row without a division per cell.
PatchExtremes patchExtremes(const FilmResult& r) {
  constexpr int P = kPatchesCircumferential * kPatchesAxial;
  double fSum[P] = {}, pSum[P] = {};
  int fCount[P] = {}, pCount[P] = {};
  const int N = r.cellsCircumferential, M = r.cellsAxial;
  int axialStart[kPatchesAxial + 1];
  for (int b = 0; b <= kPatchesAxial; ++b) axialStart[b] = firstCellOfPatch(b, kPatchesAxial, M);
  int a = 0;
  for (int i = 0; i < N; ++i) {
    while (i >= firstCellOfPatch(a + 1, kPatchesCircumferential, N)) ++a;
    const std::size_t row = static_cast<std::size_t>(i) * M;
    const double* p = r.pressure.data() + row;
    const double* F = r.fraction.data() + row;
    const unsigned char* held = r.supplyCell.data() + row;
    for (int b = 0; b < kPatchesAxial; ++b) {
      const int k = a * kPatchesAxial + b;
      double ps = 0.0, fs = 0.0;
      int fc = 0;
      for (int j = axialStart[b]; j < axialStart[b + 1]; ++j) {
        ps += p[j];
        if (!held[j]) {
          fs += F[j];
          ++fc;
        }
      }
      pSum[k] += ps;
      pCount[k] += axialStart[b + 1] - axialStart[b];
      fSum[k] += fs;
      fCount[k] += fc;
    }
  }
  PatchExtremes e;
  e.maxPressure = -1e300;
  for (int k = 0; k < P; ++k) {
    if (pCount[k] > 0) e.maxPressure = std::max(e.maxPressure, pSum[k] / pCount[k]);
    if (fCount[k] > 0) e.minFraction = std::min(e.minFraction, fSum[k] / fCount[k]);
  }
  return e;
}

}  // namespace rotorsim
