#include "core/film/FilmPatches.h"

#include <algorithm>
#include <cstddef>

namespace rotorsim {

PatchExtremes patchExtremes(const FilmResult& r) {
  constexpr int P = kPatchesCircumferential * kPatchesAxial;
  double fSum[P] = {}, pSum[P] = {};
  int fCount[P] = {}, pCount[P] = {};
  const int N = r.cellsCircumferential, M = r.cellsAxial;
  for (int i = 0; i < N; ++i) {
    const int pi = i * kPatchesCircumferential / N;
    for (int j = 0; j < M; ++j) {
      const int p = pi * kPatchesAxial + j * kPatchesAxial / M;
      const std::size_t c = static_cast<std::size_t>(i) * M + j;
      pSum[p] += r.pressure[c];
      ++pCount[p];
      if (!r.supplyCell[c]) {
        fSum[p] += r.fraction[c];
        ++fCount[p];
      }
    }
  }
  PatchExtremes e;
  e.maxPressure = -1e300;
  for (int p = 0; p < P; ++p) {
    if (pCount[p] > 0) e.maxPressure = std::max(e.maxPressure, pSum[p] / pCount[p]);
    if (fCount[p] > 0) e.minFraction = std::min(e.minFraction, fSum[p] / fCount[p]);
  }
  return e;
}

}  // namespace rotorsim
