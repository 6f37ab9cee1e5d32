#pragma once
// LDL^T factorization of a symmetric positive definite band matrix: the gridded fluid's pressure
// Jacobian, a 5-point stencil whose cells numbered along the grid's shorter side give a band of
// half-width min(nx, ny). Dense within the band (every entry fills there anyway), stored by
// columns so that the factorization's updates and the forward solve are contiguous
// multiply-adds, which vectorize: 2.4-2.9 times faster than Eigen's sparse SimplicialLDLT on
// the 30 x 60 grid (docs/performance.md, round 15). Serial, with a fixed order of operations:
// the same factors and solutions on every run.

#include <cstddef>
#include <span>
#include <vector>

namespace mhdem::fluid {

class BandLdlt {
public:
  BandLdlt() = default;
  // An n x n matrix whose entries (i, j) are zero for |i - j| > half_width; all zero at first.
  BandLdlt(int n, int half_width);

  void set_zero();
  // The entry (row, column) of the lower triangle, column <= row <= min(column + half_width,
  // n - 1): set once per symmetric pair (the upper triangle is implied). Rows past the matrix
  // are padding that must stay zero.
  double& lower(int row, int column) { return band_[slot(row, column)]; }

  // Overwrites the stored triangle with the factors (unit lower L below the diagonal, D on it;
  // the multipliers are the entries times 1 / D, within an ulp of the quotients).
  // Throws std::runtime_error if a pivot is not positive (the matrix is not positive definite).
  void factorize();
  bool factorized() const { return factorized_; }
  // Solves A x = rhs in place with the factors.
  void solve(std::span<double> x) const;

private:
  void forward_substitution(std::span<double> x) const;
  void backward_substitution(std::span<double> x) const;
  std::size_t slot(int row, int column) const {
    return static_cast<std::size_t>(column) * stride_ + static_cast<std::size_t>(row - column);
  }

  int n_ = 0, b_ = 0;
  std::size_t stride_ = 1;            // entries per stored column: b + 1
  std::vector<double> band_;          // column j: rows j .. j + b (zero beyond row n - 1)
  std::vector<double> inverse_pivot_; // 1 / D_jj
  bool factorized_ = false;
};

} // namespace mhdem::fluid
