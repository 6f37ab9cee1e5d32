#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "measure/cycle_energy.hpp"

namespace mhdem::measure {
namespace {

// A Kelvin-Voigt contact (spring k, dashpot c) driven at x = a sin(w t) dissipates pi c w a^2 per
// cycle in its dashpot; a Coulomb slider carrying F_s over a slip path 4 a per cycle dissipates
// 4 a F_s. The ledger at each cycle boundary is the running sum of those, as Simulation keeps it;
// the stored energy grows by a fixed amount per cycle (a sample that compacts).
constexpr double kDashpotPerCycle = std::numbers::pi * 2.0 * 3.0 * 0.5 * 0.5; // c 2, w 3, a 0.5
constexpr double kSlipPerCycle = 4.0 * 0.5 * 1.5;                             // F_s 1.5
constexpr double kStoredPerCycle = 0.125;

std::vector<BoundaryEnergy> at_boundaries(int cycles) {
  std::vector<BoundaryEnergy> at;
  EnergyLedger e;
  e.boundary_work = 10.0; // work before the first boundary (consolidation): not in any cycle
  double stored = 2.0;
  for (int k = 0; k <= cycles; ++k) {
    at.push_back({e, stored});
    e.dashpot_normal += 0.75 * kDashpotPerCycle;
    e.dashpot_tangential += 0.25 * kDashpotPerCycle;
    e.slip += kSlipPerCycle;
    e.boundary_work += kDashpotPerCycle + kSlipPerCycle + kStoredPerCycle;
    stored += kStoredPerCycle;
  }
  return at;
}

TEST(CycleEnergy, EachCycleGetsTheWorkOfItsOwnMechanisms) {
  const CycleEnergyTable t = energy_per_cycle(at_boundaries(3));
  ASSERT_EQ(t.dissipated.size(), 3u); // 4 boundaries, 3 cycles
  // Differences of running sums of O(10) J: exact to a few ulps of the sum.
  const double tol = 1e-12;
  for (std::size_t k = 0; k < 3; ++k) {
    EXPECT_NEAR(t.dashpot[k], kDashpotPerCycle, tol);
    EXPECT_NEAR(t.slip[k], kSlipPerCycle, tol);
    EXPECT_NEAR(t.dissipated[k], kDashpotPerCycle + kSlipPerCycle, tol);
    EXPECT_NEAR(t.stored[k], kStoredPerCycle, tol);
    // The balance the ledger closes: work in = dissipated + stored.
    EXPECT_NEAR(t.boundary_work[k] + t.fluid_work[k], t.dissipated[k] + t.stored[k], tol);
    EXPECT_NEAR(t.dashpot_share[k], kDashpotPerCycle / (kDashpotPerCycle + kSlipPerCycle), tol);
    EXPECT_EQ(t.bond_breakage[k], 0.0);
    EXPECT_EQ(t.fluid_work[k], 0.0);
  }
}

TEST(CycleEnergy, FewerThanTwoBoundariesHaveNoCycleAndNoDissipationNoShare) {
  EXPECT_TRUE(energy_per_cycle({}).dissipated.empty());
  EXPECT_TRUE(energy_per_cycle(at_boundaries(0)).dissipated.empty());
  const CycleEnergyTable still = energy_per_cycle({BoundaryEnergy{}, BoundaryEnergy{}});
  ASSERT_EQ(still.dashpot_share.size(), 1u);
  EXPECT_TRUE(std::isnan(still.dashpot_share[0])); // 0/0 is not a share
}

} // namespace
} // namespace mhdem::measure
