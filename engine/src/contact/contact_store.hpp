#pragma once
// Neighbour pairs (gap < skin) with the spring history of each pair, kept across neighbour-list
// rebuilds. The bonded pairs come first, in the order of the bond store (sorted by (i, j)), so
// that pair slot q < bonded_count is bond q and one pass evaluates both parts of a bonded contact
// (bonded_pair_forces); the unbonded pairs follow, sorted by (i, j), i < j. Both runs sorted, a
// rebuild merges old history in linear time.

#include <cstdint>
#include <vector>

#include "contact/pair_load.hpp"

namespace mhdem::contact {

// Per-step energy bookkeeping of the force pass (only with `record: [energy]`, see
// Simulation::account_energy): the dashpot parts of the force, and the energy released this step
// by the Coulomb and rolling limits (and by springs reset when a contact opens), by the normal
// hysteresis and at the kinks of the normal law (normal_kink_work). Written, not accumulated, by
// the kernel at the slot of each pair or wall contact.
struct ContactWork {
  std::vector<double> fn_damp, fs_damp, m_damp; // [N], [N], [N*m]
  std::vector<double> slip, hysteresis;         // [J] this step
  std::vector<double> kink;                     // [J] this step, normal_kink_work
  void resize(std::size_t n) {
    for (auto* v : {&fn_damp, &fs_damp, &m_damp, &slip, &hysteresis, &kink}) v->resize(n);
  }
};

struct PairHistory {
  std::vector<double> shear_force;    // F_s^p spring part [N]
  std::vector<double> rolling_moment; // M^p spring part [N*m]
  std::vector<double> delta_max;      // largest overlap this contact episode [m]
  // 1 once the MH bond of this pair has broken: the pair then slides with mu^b (§1.6). int32, not
  // a byte: the vectorised force pass reads it in lanes as wide as its pair indices.
  std::vector<std::int32_t> bond_broken;
};

class ContactStore {
public:
  // Per pair: storage indices (i < j) and history.
  std::vector<std::int32_t> i, j;
  PairHistory history;

  // Per pair, written by the force pass every step.
  std::vector<PairLoad> load;            // force on i (j gets the opposite), torques
  std::vector<double> normal_force;      // total, compression + [N]
  std::vector<double> shear_force_total; // spring + dashpot [N]
  std::vector<double> moment_total;      // rolling spring + dashpot [N*m]
  ContactWork work;                      // energy kernels only

  // Per pair, constants of the force law that depend only on the two disks and the contact
  // parameters (filled by contact::prepare_pair_constants after a rebuild; cleared by rebuild).
  // While empty, or where the radii they were made for differ from the pair's (a store restored
  // field by field), the kernels compute them on the fly, with the same expressions and results.
  struct Constants {
    double ri, rj;     // the radii they were made for (masses follow from them)
    double rbar;       // common radius R̄
    double km;         // rolling stiffness K_m
    double cn, cs, cm; // normal, shear and rolling dashpot coefficients
  };
  // Stored as columns, one per field: the vectorised force pass loads each for 8 pairs at once.
  struct ConstantColumns {
    std::vector<double> ri, rj, rbar, km, cn, cs, cm;
    std::size_t size() const { return ri.size(); }
    void resize(std::size_t n) {
      for (auto* v : {&ri, &rj, &rbar, &km, &cn, &cs, &cm}) v->resize(n);
    }
    void clear() { resize(0); }
    void set(std::size_t q, const Constants& c) {
      ri[q] = c.ri;
      rj[q] = c.rj;
      rbar[q] = c.rbar;
      km[q] = c.km;
      cn[q] = c.cn;
      cs[q] = c.cs;
      cm[q] = c.cm;
    }
    Constants get(std::size_t q) const {
      return {ri[q], rj[q], rbar[q], km[q], cn[q], cs[q], cm[q]};
    }
  };
  ConstantColumns constants;
  // Per pair, per-step scratch of the vectorised force pass (sized with `constants`): what the
  // scalar pass after it does for the pair: kStaleConstants the whole law (constants made for
  // other radii), kKinkWork the energy kernels' kink work only, 0 nothing. int32: the pass's lane
  // width.
  std::vector<std::int32_t> needs_scalar_pass;
  static constexpr std::int32_t kStaleConstants = 1, kKinkWork = 2;

  // Per particle, the pairs that touch it (CSR): entries encode pair*2 + (0 for i side, 1 for j).
  std::vector<std::int32_t> pairs_of_particle_offset, pairs_of_particle;

  std::size_t size() const { return i.size(); }

  // Slots [0, bonded_count) are the bonds given to the last rebuild or lay_out_bonds, in their
  // order; bond_layout_version is the BondStore::version they were laid out for.
  std::size_t bonded_count = 0;
  std::uint64_t bond_layout_version = 0;

  // Replaces the pair list (new_i, new_j sorted by (i, j)) by the union of it and the bonded
  // pairs (bond_i, bond_j sorted by (i, j), every bonded pair in the list whatever its gap),
  // bonded pairs first; pairs present before keep their history.
  void rebuild(std::vector<std::int32_t> new_i, std::vector<std::int32_t> new_j,
               std::size_t particle_count, const std::vector<std::int32_t>& bond_i = {},
               const std::vector<std::int32_t>& bond_j = {});
  // The same pairs laid out again for another set of bonds (after bonds were added or broke).
  void lay_out_bonds(const std::vector<std::int32_t>& bond_i,
                     const std::vector<std::int32_t>& bond_j, std::size_t particle_count);

  std::int64_t active_count() const; // pairs whose total normal force is positive
  // The slot of pair (a, b), a < b, or -1.
  std::int64_t find(std::int32_t a, std::int32_t b) const;
  // The slots in (i, j) order (the two sorted runs merged).
  std::vector<std::int32_t> slots_in_pair_order() const;

private:
  void build_particle_index(std::size_t particle_count);
};

// Disk–wall candidates of one wall (particles within r + skin), sorted, with shear history.
struct WallContacts {
  std::vector<std::int32_t> particle;
  std::vector<double> shear_force;
  std::vector<double> normal_force; // total, written every step
  std::vector<double> shear_force_total;
  ContactWork work; // energy kernels only

  void rebuild(std::vector<std::int32_t> new_particles);
};

} // namespace mhdem::contact
