// Mean bond strain rates and the (max + min)/2 summary (physics.md §8), S_MH from bond areas.

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "measure/bond_rates.hpp"
#include "measure/saturation.hpp"

namespace mhdem::measure {
namespace {

TEST(BondRates, MeansAndMidRange) {
  const std::vector<double> n = {1.0, 2.0, 6.0}, s = {0.5, 0.5, 2.0};
  const BondRateMeans m = mean_bond_strain_rates(n, s);
  EXPECT_DOUBLE_EQ(m.normal, 3.0);
  EXPECT_DOUBLE_EQ(m.shear, 1.0);
  EXPECT_EQ(mean_bond_strain_rates({}, {}).normal, 0.0);
  MidRange r;
  EXPECT_TRUE(std::isnan(r.value()));
  for (double v : {0.4, 2.0, 0.1, 1.0}) r.add(v);
  EXPECT_DOUBLE_EQ(r.value(), 1.05); // (2.0 + 0.1) / 2
  // 1e-3 /s simulated at time_scale 1000 is 1e-6 /s physical = 6e-3 %/min.
  EXPECT_DOUBLE_EQ(percent_per_min(1e-3, 1000.0), 6e-3);
}

TEST(Saturation, Eq28FromBondAreas) {
  // A = 0.02 m^2, n = 0.2: pore area 0.004 m^2; bonds filling 0.001 m^2 give 25 % + S_MH0.
  const std::vector<double> areas = {0.0004, 0.0006};
  EXPECT_NEAR(saturation_from_bonds(areas, 0.02, 0.2, 0.0), 0.25, 1e-15);
  EXPECT_NEAR(saturation_from_bonds(areas, 0.02, 0.2, 0.05), 0.30, 1e-15);
  EXPECT_EQ(saturation_from_bonds({}, 0.02, 0.2, 0.0), 0.0);
}

} // namespace
} // namespace mhdem::measure
