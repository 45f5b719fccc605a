#pragma once
// LU factorisation without pivoting of a square band matrix, stored row by row with
// kl sub- and ku super-diagonals (row r holds columns r-kl .. r+ku contiguously).
// The film Jacobians it serves are diagonally dominant by columns (Poiseuille: an
// M-matrix; upwind Couette and storage add to the diagonal), so no pivoting is needed;
// a vanishing pivot is reported instead. Storage is allocated once, in resize().
//
// The factors are stored in single precision: the factorisation is most of a film solve's
// time and float halves its memory traffic and doubles the SIMD width. It only serves
// Newton's correction, so the residual, assembled in double, still converges to the
// double-precision tolerance (an inexact Newton; measured: the same iteration counts).
#include <cstddef>
#include <vector>

#include "core/film/BandMatrix.h"

namespace rotorsim {

class BandedLU {
 public:
  void resize(int n, int kl, int ku);
  void setZero();
  float& at(int row, int col) { return a_[static_cast<std::size_t>(row) * width_ + (col - row + kl_)]; }
  // In place; false if a pivot is not finite or below tiny * |row scale|.
  bool factorize();
  // The factors of a double-precision matrix of the same shape (rounded to float).
  bool factorize(const BandMatrix& a);
  void solve(double* rhs) const;            // A x = rhs; overwrites rhs with x
  // A^t X = B for kBlock right-hand sides at once (the adjoint sensitivities), interleaved
  // (rhs[r * kBlock + k]): one pass over the factors serves all of them.
  static constexpr int kBlock = 4;
  void solveTransposedBlock(double* rhs) const;
  int size() const { return n_; }

 private:
  int n_ = 0, kl_ = 0, ku_ = 0, width_ = 0;
  std::vector<float> a_;
  std::vector<double> inversePivot_;  // 1 / U_kk, for the backward substitution
};

}  // namespace rotorsim
