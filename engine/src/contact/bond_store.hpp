#pragma once
// The MH bonds of a run (physics.md §1): structure of arrays over intact bonds. A bond joins two
// disks for good: it is created by the activate_bonds stage, never re-formed, and removed (with a
// log entry) when it breaks. Independent of the neighbour list, so bonds survive its rebuilds.

#include <cstddef>
#include <cstdint>
#include <vector>

#include "contact/pair_load.hpp"
#include "material/bond_geometry.hpp"
#include "material/bond_resistance.hpp"

namespace mhdem::contact {

using BondBreak = material::BondFailure;

struct BondBreakEvent {
  std::int64_t id_i = 0, id_j = 0; // disk ids (input order)
  BondBreak type = BondBreak::intact;
  double x = 0.0, y = 0.0; // bond centre [m]
  double time = 0.0;       // [s]
  std::int64_t step = 0;
  double normal_force = 0.0, shear_force = 0.0, moment = 0.0; // bond part just before breaking
};

// Constant per-bond properties, fixed at activation (physics.md §1.1, §1.4, §1.5).
struct BondConstants {
  double kn = 0.0, ks = 0.0, kr = 0.0; // K_n^b, K_s^b [N/m], K_r^b [N*m/rad]
  double width = 0.0;                  // B [m]
  double mean_thickness = 0.0;         // t = A_b / B [m]
  double min_thickness = 0.0;          // t0 = h_min [m]
  double area = 0.0;                   // A_b [m^2]
  double shear_factor = 0.0;           // f_s g_s (h_min): R_s = shear_factor X(F)
  double rolling_factor = 0.0;         // f_r g_r (h_min) L_r [m]: R_r = rolling_factor X(F)
};

// The constants of one bond from its geometry and stiffness (physics.md §1.1, §1.4, §1.5).
inline BondConstants bond_constants(const material::BondGeometry& g,
                                    const material::BondStiffness& s,
                                    RollingLengthFactor rolling_length) {
  BondConstants b;
  b.kn = s.normal;
  b.ks = s.shear;
  b.kr = s.rolling;
  b.width = g.width;
  b.mean_thickness = g.mean_thickness;
  b.min_thickness = g.min_thickness;
  b.area = g.area;
  b.shear_factor = material::shear_thickness_factor(g.min_thickness);
  b.rolling_factor = material::rolling_thickness_factor(g.min_thickness) *
                     material::rolling_length(rolling_length, g.width, g.common_radius);
  return b;
}

class BondStore {
public:
  // Storage indices of the two disks, i < j; bonds sorted by (i, j) (the pair list's order of
  // its bonded pairs, ContactStore).
  std::vector<std::int32_t> i, j;
  // Constants.
  std::vector<double> kn, ks, kr, width, mean_thickness, min_thickness, area, shear_factor,
      rolling_factor;
  // 1 / width, derived from width (never stored in a checkpoint): the force pass's strength
  // bound multiplies by it instead of dividing per bond and step.
  std::vector<double> inv_width;
  // The dashpot coefficients of each bond's disks (pair_dashpots: the bond carries its contact's
  // dashpots while the disks are apart), derived from the disks and the contact parameters by
  // prepare_bond_dashpots (mh_bond_law.hpp), never stored in a checkpoint. Shorter than the
  // store (empty) after bonds are added or restored, until prepared again.
  std::vector<double> dashpot_normal, dashpot_shear, dashpot_rolling;
  // Spring state: normal displacement u_n^b (compression +), shear force, moment.
  std::vector<double> normal_displacement, shear_force, moment;
  // The bond part's force plus the dashpots the bond carries while the disks are apart: written
  // only by the bond part's own pass (bond_forces, the tests' reference); the engine's pass adds
  // it into the pair's load (ContactStore::load, bonded_pair_forces) instead.
  std::vector<PairLoad> load;
  // Written by the force pass every step: the bond part F_n^b (compression +) [N]; the bond
  // strain rates |u_n'|/t and |u_s'|/t [1/s].
  std::vector<double> normal_force;
  std::vector<double> normal_strain_rate, shear_strain_rate;
  // Set by the force pass in the step a bond breaks, intact otherwise: the pass writes only the
  // bonds that break, and remove_broken drops them (add and remove_broken keep the others intact).
  std::vector<BondBreak> broke;
  // Force pass scratch: 1 where the strength bound could not clear the bond this step.
  std::vector<std::int32_t> needs_exact_check; // int32: the vectorised pass's lane width
  // Energy kernels only: the dashpot parts the bond pass adds while the disks are apart.
  std::vector<double> fn_damp, fs_damp, m_damp;

  std::vector<BondBreakEvent> breaks; // the whole run, in (time, bond index) order
  std::int64_t activated = 0;         // bonds created by activation
  // Changes whenever bonds are added, removed or restored: the pair list lays its bonded pairs
  // out again when it was laid out for another version (ContactStore::bond_layout_version).
  std::uint64_t version = 1;

  std::size_t size() const { return i.size(); }
  bool dashpots_prepared() const {
    return dashpot_normal.size() == size() && dashpot_shear.size() == size() &&
           dashpot_rolling.size() == size();
  }
  void add(std::int32_t a, std::int32_t b, const BondConstants& k);
  // Recomputes inv_width from the stored columns and drops the dashpot columns (their disks are
  // not known here), e.g. after a restore.
  void derive();
  // Removes the bonds flagged in `broke` (keeping the order of the others); returns how many.
  std::size_t remove_broken();
  // Sorts the bonds by (i, j) (every column with them); bonds are added in any order.
  void sort_by_pair();
  void clear();
  std::int64_t broken_count(BondBreak type) const;

private:
  void drop_dashpots(); // until prepare_bond_dashpots fills them for the current bonds
};

} // namespace mhdem::contact
