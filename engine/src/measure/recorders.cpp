#include "measure/recorders.hpp"

#include "measure/apr.hpp"
#include "measure/bond_rates.hpp"
#include "measure/fabric.hpp"
#include "measure/force_chains.hpp"
#include "measure/saturation.hpp"
#include "sim/simulation.hpp"

namespace mhdem::measure {

std::vector<SeriesChannel> RecorderSet::channels() const {
  std::vector<SeriesChannel> c;
  if (record_.saturation) {
    c.push_back({"saturation_mh", "1", "S_MH of the intact bonds (Eq. 28), a fraction"});
    c.push_back({"bonds", "1", "intact MH bonds"});
    c.push_back({"bonds_broken_tension", "1", "bonds broken in tension so far"});
    c.push_back({"bonds_broken_compression", "1", "bonds broken in compression so far"});
    c.push_back({"bonds_broken_shear", "1", "bonds broken in shear/rolling so far"});
  }
  if (record_.bond_rates) {
    c.push_back(
        {"bond_normal_strain_rate", "1/s", "mean |u_n'|/t over intact bonds (simulated time)"});
    c.push_back(
        {"bond_shear_strain_rate", "1/s", "mean |u_s'|/t over intact bonds (simulated time)"});
  }
  if (record_.fabric) {
    c.push_back({"fabric_anisotropy", "1", "2 (F_1 - F_2) of all disk-disk contacts"});
    c.push_back({"fabric_direction", "rad", "direction of F_1 in [0, pi), all contacts"});
    c.push_back({"fabric_anisotropy_force", "1", "2 (F_1 - F_2) of the force-carrying contacts"});
    c.push_back({"fabric_direction_force", "rad", "direction of F_1, force-carrying contacts"});
  }
  if (record_.energy) {
    c.push_back({"energy_dashpot_normal", "J", "work dissipated in normal dashpots (cumulative)"});
    c.push_back({"energy_dashpot_tangential", "J", "work dissipated in tangential dashpots"});
    c.push_back({"energy_dashpot_rolling", "J", "work dissipated in rolling dashpots"});
    c.push_back({"energy_local_damping", "J", "work dissipated by local damping"});
    c.push_back({"energy_slip", "J", "work dissipated in Coulomb sliding and rolling slip"});
    c.push_back({"energy_bond_breakage", "J", "elastic energy held by bonds when they broke"});
    c.push_back({"boundary_work", "J", "work done by the walls on the disks"});
    c.push_back(
        {"fluid_work", "J",
         "work done by the pore fluid on the disks (drag, pressure gradient, boundary pressure)"});
    c.push_back({"energy_normal_hysteresis", "J", "energy lost in the normal spring hysteresis"});
    c.push_back({"energy_contact_kinks", "J",
                 "integrator work at the kinks of the normal law (contacts closing - opening)"});
  }
  return c;
}

void RecorderSet::append_series(const Simulation& sim, double threshold_saturation,
                                std::vector<double>& row) {
  const contact::BondStore& b = sim.bonds;
  if (record_.saturation) {
    ++invocations_;
    row.push_back(b.size() ? saturation_from_bonds(b.area, sim.walls.area(), sim.porosity(),
                                                   threshold_saturation)
                           : threshold_saturation);
    row.push_back(static_cast<double>(b.size()));
    row.push_back(static_cast<double>(b.broken_count(contact::BondBreak::tension)));
    row.push_back(static_cast<double>(b.broken_count(contact::BondBreak::compression)));
    row.push_back(static_cast<double>(b.broken_count(contact::BondBreak::shear_rolling)));
  }
  if (record_.bond_rates) {
    ++invocations_;
    const BondRateMeans m = mean_bond_strain_rates(b.normal_strain_rate, b.shear_strain_rate);
    row.push_back(m.normal);
    row.push_back(m.shear);
  }
  if (record_.fabric) {
    ++invocations_;
    const FabricSnapshot f = fabric_snapshot(sim.contact_snapshot(), bins_);
    row.push_back(f.all.anisotropy);
    row.push_back(f.all.principal_direction);
    row.push_back(f.force.anisotropy);
    row.push_back(f.force.principal_direction);
  }
  if (record_.energy) {
    ++invocations_;
    const EnergyLedger& e = sim.energy;
    for (double v :
         {e.dashpot_normal, e.dashpot_tangential, e.dashpot_rolling, e.local_damping, e.slip,
          e.bond_breakage, e.boundary_work, e.fluid_work, e.normal_hysteresis, e.contact_kinks})
      row.push_back(v);
  }
}

void RecorderSet::decorate(const Simulation& sim, Snapshot& s) {
  if (record_.force_chains) {
    ++invocations_;
    s.force_chains = force_chains(s);
  }
  if (record_.fabric) {
    ++invocations_;
    s.fabric = fabric_snapshot(s.contacts, bins_);
  }
  if (record_.apr) {
    ++invocations_;
    const PoreFluidCoupling* fluid = sim.pore_fluid();
    const fluid::GridSolver* grid = fluid ? fluid->grid() : nullptr;
    s.apr = grid ? apr_map(s, grid->nx(), grid->ny()) : apr_map(s, apr_cells_[0], apr_cells_[1]);
  }
}

} // namespace mhdem::measure
