#include "fluid/band_ldlt.hpp"

#include <algorithm>
#include <stdexcept>

namespace mhdem::fluid {

BandLdlt::BandLdlt(int n, int half_width)
    : n_(n)
    , b_(half_width)
    , stride_(static_cast<std::size_t>(half_width) + 1) {
  if (n < 0 || half_width < 0) throw std::invalid_argument("BandLdlt: negative size");
  // b + 2 padding columns past the last: the factorization's loops run over the full band width.
  band_.assign(static_cast<std::size_t>(n + half_width + 2) * stride_, 0.0);
  inverse_pivot_.assign(static_cast<std::size_t>(n), 0.0);
}

void BandLdlt::set_zero() {
  std::fill(band_.begin(), band_.end(), 0.0);
  factorized_ = false;
}

// Right-looking by columns: column j's multipliers l = a_.j / d_j update each later column of
// the band, a_{p,q} -= l_q a_{p,j}: for column q = j + k a contiguous run of rows in both. Two
// columns at a time (j, then j + 1 once j has updated it): each later column is loaded and
// stored once for both, which halves the loads and stores that bound these short loops (1.2x
// faster than one at a time on the 30 x 60 grid). The band's rows beyond the matrix (padding
// columns past n) hold zeros, so every loop runs over the whole band width without a bound
// check; zeros times finite multipliers keep them zero. Each pivot is inverted once: its
// multipliers and the solve's diagonal step multiply (4 % of the factorization). The updated
// column and the two read are different columns of the band: `omp simd` says so, which spares
// each short loop the compiler's run-time overlap check.
void BandLdlt::factorize() {
  factorized_ = false;
  const int b = b_;
  const auto pivot_of = [](const double* column) {
    if (!(column[0] > 0.0))
      throw std::runtime_error("BandLdlt: the matrix is not positive definite");
    return column[0];
  };
  int j = 0;
  for (; j + 1 < n_; j += 2) {
    double* first = &band_[slot(j, j)];
    double* second = &band_[slot(j + 1, j + 1)];
    const double inv0 = 1.0 / pivot_of(first);
    const double l01 = first[1] * inv0;
#pragma omp simd
    for (int r = 1; r <= b; ++r) second[r - 1] -= l01 * first[r];
    const double inv1 = 1.0 / pivot_of(second);
    for (int k = 2; k <= b; ++k) {
      const double l0 = first[k] * inv0, l1 = second[k - 1] * inv1;
      double* target = &band_[slot(j + k, j + k)];
#pragma omp simd
      for (int r = k; r <= b; ++r) target[r - k] -= l0 * first[r] + l1 * second[r - 1];
      target[b + 1 - k] -= l1 * second[b];
    }
    if (b > 0) band_[slot(j + b + 1, j + b + 1)] -= second[b] * inv1 * second[b];
    for (int r = 1; r <= b; ++r) {
      first[r] *= inv0;
      second[r] *= inv1;
    }
    inverse_pivot_[j] = inv0;
    inverse_pivot_[j + 1] = inv1;
  }
  if (j < n_) { // the last column of an odd count: nothing after it in the matrix
    double* column = &band_[slot(j, j)];
    const double inv0 = 1.0 / pivot_of(column);
    for (int r = 1; r <= b; ++r) column[r] *= inv0;
    inverse_pivot_[j] = inv0;
  }
  factorized_ = true;
}

// Both triangular solves take two columns at a time, as the factorization does: one pass over
// the band's rows of x for the pair halves the loads and stores, and the chain through x[j]
// from one column to the next (the forward solve's, the backward solve's dot products) is half
// as long.
void BandLdlt::solve(std::span<double> x) const {
  if (!factorized_) throw std::logic_error("BandLdlt::solve before factorize");
  if (x.size() != static_cast<std::size_t>(n_))
    throw std::invalid_argument("BandLdlt::solve: the right-hand side has the wrong length");
  const int b = b_;
  if (b > 0) forward_substitution(x);
  for (int j = 0; j < n_; ++j) x[j] *= inverse_pivot_[j]; // D z = y
  if (b > 0) backward_substitution(x);
}

// L y = x, L unit lower: each column j subtracts x_j times its multipliers from the rows below.
void BandLdlt::forward_substitution(std::span<double> x) const {
  const int b = b_;
  for (int j = 0; j + 1 < n_; j += 2) {
    const double* first = &band_[slot(j, j)];
    const double* second = &band_[slot(j + 1, j + 1)];
    const int m = std::min(b, n_ - 1 - j); // rows of column j inside the matrix
    x[j + 1] -= first[1] * x[j];
    const double x0 = x[j], x1 = x[j + 1];
    for (int r = 2; r <= m; ++r) x[j + r] -= first[r] * x0 + second[r - 1] * x1;
    if (j + b + 1 < n_) x[j + b + 1] -= second[b] * x1; // column j + 1's last row
  }
  // An odd count's last column has no rows below it.
}

// L^T x = z, from the last row up: x_j -= sum over the rows r below j of l_rj x_r. The dot
// products as vector reductions (their order is the compiler's, fixed for a build: the same
// results on every run and thread count).
void BandLdlt::backward_substitution(std::span<double> x) const {
  const int b = b_;
  int j = n_ - 1;
  if (n_ % 2 == 1) --j;    // the last column of an odd count: no rows below, nothing to subtract
  for (; j >= 1; j -= 2) { // the pair j - 1, j: column j first, then j - 1, which reads x_j
    const double* upper = &band_[slot(j, j)];
    const double* lower = &band_[slot(j - 1, j - 1)];
    const int shared = std::min(b - 1, n_ - 1 - j); // rows j + 1 .. j + shared in both
    double s = 0.0, t = 0.0;
#pragma omp simd reduction(+ : s, t)
    for (int r = 1; r <= shared; ++r) {
      s += upper[r] * x[j + r];
      t += lower[r + 1] * x[j + r];
    }
    if (j + b < n_) s += upper[b] * x[j + b]; // column j's last row, beyond column j - 1's
    x[j] -= s;
    x[j - 1] -= lower[1] * x[j] + t;
  }
}

} // namespace mhdem::fluid
