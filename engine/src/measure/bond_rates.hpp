#pragma once
// Mean bond strain rates over the intact bonds (physics.md §8) and the paper's "mean strain rate"
// of a test: (max + min)/2 of that series during shearing (Sec. 5.3.1).

#include <limits>
#include <span>

namespace mhdem::measure {

struct BondRateMeans {
  double normal = 0.0, shear = 0.0; // mean |u_n'|/t, mean |u_s'|/t [1/s]; 0 without bonds
};

BondRateMeans mean_bond_strain_rates(std::span<const double> normal_rates,
                                     std::span<const double> shear_rates);

// (max + min)/2 of the values added; NaN before the first.
class MidRange {
public:
  void add(double v) {
    lo_ = v < lo_ ? v : lo_;
    hi_ = v > hi_ ? v : hi_;
    any_ = true;
  }
  double value() const {
    return any_ ? 0.5 * (lo_ + hi_) : std::numeric_limits<double>::quiet_NaN();
  }
  bool empty() const { return !any_; }

private:
  double lo_ = std::numeric_limits<double>::infinity();
  double hi_ = -std::numeric_limits<double>::infinity();
  bool any_ = false;
};

// Simulated 1/s -> physical %/min: x 100 x 60 / time_scale.
inline double percent_per_min(double rate_per_s, double time_scale) {
  return rate_per_s * 6000.0 / time_scale;
}

} // namespace mhdem::measure
