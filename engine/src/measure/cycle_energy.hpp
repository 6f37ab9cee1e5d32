#pragma once
// The energy split of each loading cycle (physics.md §7.3: λ_d is reported with the energy split,
// because the dashpots' share of the dissipation grows with the loading rate, i.e. time_scale).
// Each column is the difference of the cumulative ledger (or of the stored energy) between the
// cycle's two boundaries (the +q_cyc reversals that start it and the next cycle), in J.

#include <vector>

#include "measure/energy.hpp"

namespace mhdem::measure {

// What a cycle boundary holds: the ledger and the stored (kinetic + elastic) energy.
struct BoundaryEnergy {
  EnergyLedger ledger;
  double stored = 0.0;
};

struct CycleEnergyTable {
  std::vector<double> boundary_work; // done by the walls on the disks
  std::vector<double> fluid_work;    // done by the pore fluid on the disks
  std::vector<double> dissipated;    // EnergyLedger::dissipated: every mechanism below + kinks
  std::vector<double> stored;        // change of the kinetic + elastic energy
  std::vector<double> dashpot;       // normal + tangential + rolling dashpots
  std::vector<double> slip, normal_hysteresis, bond_breakage, local_damping;
  std::vector<double> dashpot_share; // dashpot / dissipated; NaN when nothing was dissipated
};

// Cycle k runs from at_boundaries[k] to at_boundaries[k + 1] (the state when each boundary was
// crossed), so n boundaries give n - 1 cycles. The ledger's balance holds per cycle:
// boundary_work + fluid_work = dissipated + stored.
CycleEnergyTable energy_per_cycle(const std::vector<BoundaryEnergy>& at_boundaries);

} // namespace mhdem::measure
