#pragma once
// Cumulative energy terms of a run (record: energy; docs/model.md "Energy terms"), in J from the
// run start. Filled by Simulation::account_energy after each step from the per-contact work the
// energy kernels write; the sums run in a fixed order (fixed blocks of slots, then the blocks in
// order), so they do not depend on the thread count.

namespace mhdem::measure {

// Adds the six disk-disk contact terms of `w` to the fields of the same names of `to` (partial
// sums or the ledger), always in this order.
template <typename Totals, typename Terms> void add_contact_terms(Totals& to, const Terms& w) {
  to.slip += w.slip;
  to.normal_hysteresis += w.normal_hysteresis;
  to.contact_kinks += w.contact_kinks;
  to.dashpot_normal += w.dashpot_normal;
  to.dashpot_tangential += w.dashpot_tangential;
  to.dashpot_rolling += w.dashpot_rolling;
}

// The disk-disk contact terms of one step over a stretch of contact slots (pairs or bonds).
struct ContactWorkSums {
  double slip = 0.0, normal_hysteresis = 0.0, contact_kinks = 0.0;
  double dashpot_normal = 0.0, dashpot_tangential = 0.0, dashpot_rolling = 0.0;
  void add(const ContactWorkSums& o) { add_contact_terms(*this, o); }
};

struct EnergyLedger {
  double dashpot_normal = 0.0;     // normal dashpots (disk-disk, bonds, walls)
  double dashpot_tangential = 0.0; // tangential dashpots
  double dashpot_rolling = 0.0;    // rolling dashpots
  double local_damping = 0.0;      // non-viscous local damping
  double slip = 0.0;               // Coulomb sliding + rolling limit (+ springs reset on opening)
  double normal_hysteresis = 0.0;  // Walton–Braun loading/unloading hysteresis
  double bond_breakage = 0.0;      // elastic energy stored in bonds when they broke
  double contact_kinks = 0.0;      // integrator work at the kinks of the normal law (opening: < 0)
  double boundary_work = 0.0;      // work done by the walls (contact forces) on the disks
  double fluid_work = 0.0;         // work done by the pore fluid on the disks (not the walls)

  void add(const ContactWorkSums& w) { add_contact_terms(*this, w); }

  // Everything that left the disks' mechanical energy (KE + elastic) for good.
  double dissipated() const {
    return dashpot_normal + dashpot_tangential + dashpot_rolling + local_damping + slip +
           normal_hysteresis + bond_breakage + contact_kinks;
  }
};

} // namespace mhdem::measure
