#include "core/film/BandedLU.h"

#include <algorithm>
#include <cmath>

namespace rotorsim {

void BandedLU::resize(int n, int kl, int ku) {
  n_ = n;
  kl_ = kl;
  ku_ = ku;
  width_ = kl + ku + 1;
  a_.assign(static_cast<std::size_t>(n) * width_, 0.0);
  inversePivot_.assign(n, 0.0);
}

void BandedLU::setZero() { std::fill(a_.begin(), a_.end(), 0.0); }

// The elimination's inner loop is an axpy over a contiguous row: it vectorises, and with
// no fused multiply-add (-ffp-contract=off) every element rounds the same whatever the
// vector width, so the AVX2 clone gives the same bits as the baseline.
__attribute__((target_clones("avx2", "default"))) bool BandedLU::factorize() {
  for (int k = 0; k < n_; ++k) {
    float* rowK = &a_[static_cast<std::size_t>(k) * width_];
    const float pivot = rowK[kl_];
    if (!std::isfinite(pivot) || pivot == 0.0) return false;
    const float inv = 1.0f / pivot;
    const int lastRow = std::min(n_ - 1, k + kl_);
    const int lastCol = std::min(n_ - 1, k + ku_);
    const int count = lastCol - k;  // columns k+1 .. lastCol
    for (int r = k + 1; r <= lastRow; ++r) {
      float* rowR = &a_[static_cast<std::size_t>(r) * width_];
      float& lrk = rowR[k - r + kl_];
      if (lrk == 0.0) continue;  // no fill from this row: skip (common near the band edge)
      const float l = lrk * inv;
      lrk = l;
      // Columns k+1.. of row r start at offset (k+1-r+kl) and of row k at kl+1.
      float* dst = rowR + (k + 1 - r + kl_);
      const float* src = rowK + kl_ + 1;
      for (int c = 0; c < count; ++c) dst[c] -= l * src[c];
    }
  }
  for (int k = 0; k < n_; ++k) inversePivot_[k] = 1.0 / a_[static_cast<std::size_t>(k) * width_ + kl_];
  return true;
}

bool BandedLU::factorize(const BandMatrix& a) {
  if (a.size() != n_ || a.lower() != kl_ || a.upper() != ku_) return false;
  const double* src = a.data();
  for (std::size_t k = 0; k < a_.size(); ++k) a_[k] = static_cast<float>(src[k]);
  return factorize();
}

// The substitutions are dot products along a row; `omp simd reduction` lets them
// vectorise (a fixed summation order per build, so runs stay reproducible). Each row's
// unknown depends on the one just before it, so that term is kept out of the vector sum and
// added after it: the sum over the rest of the band does not wait for the previous row, and
// the chain from row to row is one multiply and one subtract (a multiply by the stored
// reciprocal of the pivot on the way back) instead of a whole reduction (measured below in
// tests/bench/bench_film.cpp, BM_BandSolve).
void BandedLU::solve(double* b) const {
  // Forward: L y = b (unit lower).
  for (int r = 0; r < n_; ++r) {
    const float* row = &a_[static_cast<std::size_t>(r) * width_] + kl_ - r;
    const int first = std::max(0, r - kl_);
    double s = 0.0;
#pragma omp simd reduction(+ : s)
    for (int c = first; c < r - 1; ++c) s += row[c] * b[c];
    b[r] -= s;
    if (r > first) b[r] -= row[r - 1] * b[r - 1];
  }
  // Backward: U x = y.
  for (int r = n_ - 1; r >= 0; --r) {
    const float* row = &a_[static_cast<std::size_t>(r) * width_] + kl_ - r;
    const int last = std::min(n_ - 1, r + ku_);
    double s = 0.0;
#pragma omp simd reduction(+ : s)
    for (int c = r + 2; c <= last; ++c) s += row[c] * b[c];
    b[r] -= s;
    if (r < last) b[r] -= row[r + 1] * b[r + 1];
    b[r] *= inversePivot_[r];
  }
}

// A^t = U^t L^t: a forward substitution with U^t, then a backward one with the unit L^t.
// Both walk the stored rows of the factors as axpy updates (row k of U is column k of U^t),
// with kBlock interleaved right-hand sides: each factor entry is loaded once and applied to a
// short contiguous vector (one AVX2 register of doubles).
__attribute__((target_clones("avx2", "default"))) void BandedLU::solveTransposedBlock(double* b) const {
  constexpr int K = kBlock;
  for (int k = 0; k < n_; ++k) {
    const float* row = &a_[static_cast<std::size_t>(k) * width_] + kl_ - k;
    double* bk = b + static_cast<std::size_t>(k) * K;
    const double inv = 1.0 / row[k];
    for (int q = 0; q < K; ++q) bk[q] *= inv;
    const int last = std::min(n_ - 1, k + ku_);
    for (int c = k + 1; c <= last; ++c) {
      const double u = row[c];
      double* bc = b + static_cast<std::size_t>(c) * K;
      for (int q = 0; q < K; ++q) bc[q] -= u * bk[q];
    }
  }
  for (int k = n_ - 1; k >= 0; --k) {
    const float* row = &a_[static_cast<std::size_t>(k) * width_] + kl_ - k;
    const double* bk = b + static_cast<std::size_t>(k) * K;
    const int first = std::max(0, k - kl_);
    for (int c = first; c < k; ++c) {
      const double l = row[c];
      double* bc = b + static_cast<std::size_t>(c) * K;
      for (int q = 0; q < K; ++q) bc[q] -= l * bk[q];
    }
  }
}

}  // namespace rotorsim
