#include "measure/cycle_energy.hpp"

#include <cmath>

namespace mhdem::measure {

namespace {
double dashpots(const EnergyLedger& e) {
  return e.dashpot_normal + e.dashpot_tangential + e.dashpot_rolling;
}
} // namespace

CycleEnergyTable energy_per_cycle(const std::vector<BoundaryEnergy>& at_boundaries) {
  CycleEnergyTable t;
  for (std::size_t k = 0; k + 1 < at_boundaries.size(); ++k) {
    const EnergyLedger &a = at_boundaries[k].ledger, &b = at_boundaries[k + 1].ledger;
    const double dissipated = b.dissipated() - a.dissipated();
    const double dashpot = dashpots(b) - dashpots(a);
    t.boundary_work.push_back(b.boundary_work - a.boundary_work);
    t.fluid_work.push_back(b.fluid_work - a.fluid_work);
    t.dissipated.push_back(dissipated);
    t.stored.push_back(at_boundaries[k + 1].stored - at_boundaries[k].stored);
    t.dashpot.push_back(dashpot);
    t.slip.push_back(b.slip - a.slip);
    t.normal_hysteresis.push_back(b.normal_hysteresis - a.normal_hysteresis);
    t.bond_breakage.push_back(b.bond_breakage - a.bond_breakage);
    t.local_damping.push_back(b.local_damping - a.local_damping);
    t.dashpot_share.push_back(dissipated > 0.0 ? dashpot / dissipated : NAN);
  }
  return t;
}

} // namespace mhdem::measure
