#include "measure/bond_rates.hpp"

namespace mhdem::measure {

BondRateMeans mean_bond_strain_rates(std::span<const double> normal_rates,
                                     std::span<const double> shear_rates) {
  BondRateMeans m;
  if (normal_rates.empty()) return m;
  for (double v : normal_rates) m.normal += v;
  for (double v : shear_rates) m.shear += v;
  m.normal /= static_cast<double>(normal_rates.size());
  m.shear /= static_cast<double>(shear_rates.size());
  return m;
}

} // namespace mhdem::measure
