#pragma once
// The bond part of a bonded contact (physics.md §1.3–1.8): linear springs in parallel with the
// particle part, a rate-, pressure- and temperature-dependent strength, and the failure order of
// §1.6. The particle part (and its dashpots while the disks overlap) is the unbonded pair law;
// the bond part (bond_lane) adds the bond springs, and the dashpots while the bonded disks are
// apart. The engine evaluates both parts in one pass (bonded_pair_forces.hpp); bond_forces here
// evaluates the bond part alone, as the reference of its tests.

#include <algorithm>
#include <array>
#include <cmath>

#include <omp.h>

#include "contact/bond_store.hpp"
#include "contact/contact_parameters.hpp"
#include "contact/pair_dashpots.hpp"
#include "contact/pair_kinematics.hpp"
#include "contact/unbonded_law.hpp"
#include "core/particle_set.hpp"
#include "material/bond_resistance.hpp"
#include "mhdem/mh_parameters.hpp"

namespace mhdem::contact {

// The strength law of one run: the MH parameters plus how the rate of Eq. 8 is measured.
struct BondStrengthLaw {
  MhBondParameters mh;
  // Simulated 1/s -> physical %/min: 6000 / time_scale (§1.7 "time scaling").
  double rate_to_percent_per_min = 6000.0;
  double macroscopic_rate = 0.0; // physical axial rate [%/min] (measure macroscopic_axial)
  double thickness = 1.0;        // L_z [m]
  // Stages without a physical loading rate (consolidate, hold, ...) run at an arbitrary,
  // servo-limited speed: their bonds are evaluated at the reference rate 1 %/min, q = q*
  // [ASSUMPTION, docs/calibration.md].
  bool reference_rate = false;
  // Skip the exact strength evaluation (log10, log, pow) of bonds provably far inside their
  // envelope (strength_floor, envelope_floor below). Results are bitwise the same either way
  // (tests/unit/contact/test_strength_bound.cpp); off only for that test.
  bool strength_bound = true;
};

// A lower bound on q_max of Eq. 8 for any strain rate: q_max is nondecreasing in the rate when
// xi >= 0 (then log10 is smallest at the rate floor min_rate), and never below the clamp
// min_strength_fraction q* (nor 0). log10_min_rate = log10(mh.rate.min_rate).
inline double strength_floor(double water_pressure, const MhBondParameters& mh,
                             double log10_min_rate) {
  const double q_star = material::peak_strength(water_pressure, mh);
  const double xi = material::rate_coefficient(water_pressure, mh.temperature, mh.rate);
  const double q = std::max(mh.rate.min_strength_fraction * q_star, 0.0);
  return xi >= 0.0 ? std::max(q, q_star + xi * log10_min_rate) : q; // a select: vectorisable
}

// X(F) = S g(u), S = R_c + R_t, u = (F + R_t)/S, g(u) = u (-ln u)^0.59 (bond_resistance.hpp).
// g is unimodal on (0, 1) (rising up to u = e^-0.59, falling after), so on the interval
// [k/N, (k+1)/N) it is at least the smaller of its end values; the table holds that, less a
// relative margin of 1e-6 (far above the rounding of the exact evaluation), and 0 on the first
// and last interval (there the tension or compression limit is close: the exact path decides).
inline constexpr int kEnvelopeFloorIntervals = 64;
inline const double* envelope_floor_table() {
  static const auto table = [] {
    std::array<double, kEnvelopeFloorIntervals> t{};
    const auto g = [](double u) { return u * std::pow(-std::log(u), material::envelope_exponent); };
    for (int k = 1; k + 1 < kEnvelopeFloorIntervals; ++k)
      t[k] = std::min(g(static_cast<double>(k) / kEnvelopeFloorIntervals),
                      g(static_cast<double>(k + 1) / kEnvelopeFloorIntervals)) *
             (1.0 - 1e-6);
    return t;
  }();
  return table.data();
}

// The step's part of the bound: the smaller resistances per unit bond area at q_floor
// (R_c/A = q_floor, R_t/A = q_floor / N_phi) and the reciprocal of their sum, so that the
// per-bond test needs no division. usable = false (q_floor = 0 or NaN, or no finite sum) leaves
// every decision to the exact path.
struct StrengthFloorScales {
  double tension_per_area = 0.0, sum_per_area = 0.0, inv_sum_per_area = 0.0;
  bool usable = false;
};
inline StrengthFloorScales strength_floor_scales(double q_floor, double n_phi) {
  // Branch-free (grid mode evaluates it per bond in the vectorised pass): the values of an
  // unusable floor are never read.
  StrengthFloorScales s;
  s.tension_per_area = q_floor / n_phi;
  s.sum_per_area = q_floor + s.tension_per_area;
  s.inv_sum_per_area = 1.0 / s.sum_per_area;
  s.usable = (q_floor > 0.0) & (s.sum_per_area > 0.0) & (s.inv_sum_per_area > 0.0) &
             (s.inv_sum_per_area < 1e300);
  return s;
}

// True only if the exact check (§1.6, classify_bond_failure with the strength at the bond's
// rate) would find the bond intact: R_t, R_c and X(F) all grow with q_max (X is increasing in
// R_t and in R_c for a fixed F), so their values at q_floor <= q_max bound them below, and the
// shear/rolling ellipse with those smaller resistances is checked instead. area = B L_z,
// inv_area = 1 / area. The few ulps by which the products here differ from the exact path's
// quotients are far inside the table's 1e-6 margin, and u near 0 or 1 (a tension or compression
// limit close) falls in an interval whose floor is 0, which fails the test.
inline bool surely_intact(double fn, double fs, double m, double area, double inv_area,
                          const StrengthFloorScales& s, double shear_factor, double rolling_factor,
                          const double* floor_table) {
  // Branch-free (the force pass evaluates it for 4-8 bonds at once): every test is a mask, and
  // the table is read at a clamped index whether or not u is in range.
  const double rt = area * s.tension_per_area, sum = area * s.sum_per_area;
  const double u = (fn + rt) * (inv_area * s.inv_sum_per_area);
  const bool u_inside = (u > 0.0) & (u < 1.0);
  const double u_read = u_inside ? u : 0.0;
  const double x = sum * floor_table[static_cast<int>(u_read * kEnvelopeFloorIntervals)];
  const double rs = shear_factor * x, rr = rolling_factor * x;
  // (F_s/R_s)^2 + (M/R_r)^2 < 1 without divisions; 1e-60 < R_s, R_r < 1e60 keeps (R_s R_r)^2
  // normal, so an underflow on the left only makes a load that is negligible anyway smaller, and
  // an overflow (inf) or NaN fails the test.
  const bool normal_range = (rs > 1e-60) & (rr > 1e-60) & (rs < 1e60) & (rr < 1e60);
  const double rsr = rs * rr;
  const bool inside = fs * fs * (rr * rr) + m * m * (rs * rs) < rsr * rsr;
  return s.usable & u_inside & normal_range & inside;
}

// Fills the dashpot columns of b (pair_dashpots of each bond's disks) for the disks of p and the
// parameters k; the force pass with dashpots reads them (b.dashpots_prepared()). Outside
// parallel regions.
inline void prepare_bond_dashpots(const ParticleSet& p, BondStore& b, const ContactParameters& k) {
  const std::size_t n = b.size();
  for (auto* v : {&b.dashpot_normal, &b.dashpot_shear, &b.dashpot_rolling}) v->resize(n);
  for (std::size_t q = 0; q < n; ++q) {
    const std::int32_t i = b.i[q], j = b.j[q];
    const PairDashpots c = pair_dashpots(p.mass[i], p.mass[j], common_radius(p.r[i], p.r[j]), k);
    b.dashpot_normal[q] = c.normal;
    b.dashpot_shear[q] = c.shear;
    b.dashpot_rolling[q] = c.rolling;
  }
}

struct BondForceArgs {
  const ParticleSet* particles;
  BondStore* bonds;
  const BondStrengthLaw* law;
  double water_pressure;             // sigma_w [Pa] (lumped or dry mode)
  const double* bond_water_pressure; // per bond (grid mode), or nullptr
  double dt;
};

// Bonds per chunk of the force pass (see there): a few KiB of each column, so that the strength
// bound reads the forces just written from L1.
inline constexpr std::int64_t kBondChunk = 256;

// mh with the rate coefficient's sign chosen (the same xi): GCC 12 does not vectorise a select
// on a loop-invariant flag, which rate_coefficient's sign fix otherwise is in the loop below.
inline MhBondParameters resolved_rate_sign(MhBondParameters mh) {
  mh.rate = material::with_sign_fix_applied(mh.rate, mh.temperature);
  return mh;
}

// What the strength bound of the force pass reads besides the bond store.
struct ExactCheckArgs {
  const MhBondParameters* mh;        // grid mode: for each bond's floor
  const double* bond_water_pressure; // grid mode: per bond
  StrengthFloorScales shared_scales; // lumped or dry mode: one floor for all bonds
  const double* floor_table;
  double log10_min_rate, n_phi, lz, inv_lz;
  bool bound;
};

// The strength bound over bonds [begin, end), their forces written: flags in needs_exact_check
// the bonds it cannot clear, and says whether there were any. Vectorised, in grid mode too (each
// bond's floor branch-free). Not inlined into the force pass: there GCC 12 contracted the force
// loop's expressions into FMAs differently in its vector body and its scalar remainder
// (BondPass.* caught it).
template <bool PerBondFloor>
[[gnu::noinline]] bool flag_exact_checks(BondStore& b, std::int64_t begin, std::int64_t end,
                                         const ExactCheckArgs& g) {
  const double *const fn = b.normal_force.data(), *const fs = b.shear_force.data(),
                      *const m = b.moment.data(), *const width = b.width.data(),
                      *const inv_width = b.inv_width.data(),
                      *const shear_factor = b.shear_factor.data(),
                      *const rolling_factor = b.rolling_factor.data();
  [[maybe_unused]] const double* const pressure = g.bond_water_pressure;
  std::int32_t* const exact = b.needs_exact_check.data();
  // A local copy (the stores below cannot change it), its rate sign chosen here so that the
  // compiler sees sign_fix off.
  const MhBondParameters mh = resolved_rate_sign(*g.mh);
  const StrengthFloorScales shared = g.shared_scales;
  const double* const table = g.floor_table;
  const double lz = g.lz, inv_lz = g.inv_lz, log10_min_rate = g.log10_min_rate, n_phi = g.n_phi;
  const bool bound = g.bound;
  std::int32_t any_flagged = 0;
#pragma omp simd reduction(| : any_flagged)
  for (std::int64_t q = begin; q < end; ++q) {
    bool cleared;
    if constexpr (PerBondFloor)
      cleared = bound & surely_intact(fn[q], fs[q], m[q], width[q] * lz, inv_width[q] * inv_lz,
                                      strength_floor_scales(
                                          strength_floor(pressure[q], mh, log10_min_rate), n_phi),
                                      shear_factor[q], rolling_factor[q], table);
    else
      cleared = surely_intact(fn[q], fs[q], m[q], width[q] * lz, inv_width[q] * inv_lz, shared,
                              shear_factor[q], rolling_factor[q], table);
    exact[q] = !cleared;
    any_flagged |= exact[q];
  }
  return any_flagged != 0;
}

// The exact strength (log10, log, pow) of the bonds [begin, end) that flag_exact_checks flagged:
// zeroes the force of those that break, says how in `broke` (the others are left intact: the
// store keeps `broke` intact but in the step a bond breaks) and calls drop_load(q) to take the
// bond part out of the load of bond q. Each bond's outcome depends on its
// own columns only, so it is evaluated right after its chunk (still in L1), on the thread that
// wrote it. Not inlined, as flag_exact_checks.
template <bool Energy, bool PerBondFloor, class DropLoad>
[[gnu::noinline]] void break_flagged_bonds(const BondForceArgs& a, std::int64_t begin,
                                           std::int64_t end, const DropLoad& drop_load) {
  BondStore& b = *a.bonds;
  const BondStrengthLaw& law = *a.law;
  for (std::int64_t q = begin; q < end; ++q) {
    if (!b.needs_exact_check[q]) continue;
    const double sigma_w = PerBondFloor ? a.bond_water_pressure[q] : a.water_pressure;
    const double normal_rate = b.normal_strain_rate[q], shear_rate = b.shear_strain_rate[q];
    double rate = law.macroscopic_rate;
    if (law.reference_rate)
      rate = 1.0;
    else if (law.mh.rate_measure == RateMeasure::bond_normal)
      rate = normal_rate * law.rate_to_percent_per_min;
    else if (law.mh.rate_measure == RateMeasure::bond_equivalent)
      rate = std::hypot(normal_rate, shear_rate) * law.rate_to_percent_per_min;
    const material::BondNormalStrength r = material::bond_normal_strength(
        b.width[q], law.thickness, material::bond_strength_limits(sigma_w, rate, law.mh));
    const double fn = b.normal_force[q], fs = b.shear_force[q], m = b.moment[q];
    const double xf = material::envelope_factor(fn, r.tension, r.compression);
    const BondBreak failure = material::classify_bond_failure(
        fn, fs, m, r.tension, r.compression, b.shear_factor[q] * xf, b.rolling_factor[q] * xf);
    if (failure == BondBreak::intact) continue;
    b.broke[q] = failure;
    b.normal_force[q] = 0.0;
    drop_load(q);
    if constexpr (Energy) b.fn_damp[q] = b.fs_damp[q] = b.m_damp[q] = 0.0;
  }
}

// The bond columns the bond part reads and writes, read once into locals: the stores through
// double* would otherwise make the compiler reload every column's data pointer on each bond.
struct BondLaneView {
  const double *kn, *ks, *kr, *mean_thickness, *dashpot_normal, *dashpot_shear, *dashpot_rolling;
  double *normal_displacement, *shear_force, *moment, *normal_strain_rate, *shear_strain_rate,
      *normal_force, *fn_damp, *fs_damp, *m_damp;
  double dt;
};

inline BondLaneView bond_lane_view(BondStore& b, double dt) {
  return {b.kn.data(),
          b.ks.data(),
          b.kr.data(),
          b.mean_thickness.data(),
          b.dashpot_normal.data(),
          b.dashpot_shear.data(),
          b.dashpot_rolling.data(),
          b.normal_displacement.data(),
          b.shear_force.data(),
          b.moment.data(),
          b.normal_strain_rate.data(),
          b.shear_strain_rate.data(),
          b.normal_force.data(),
          b.fn_damp.data(),
          b.fs_damp.data(),
          b.m_damp.data(),
          dt};
}

// The bond part of bond q (physics.md §1.3–1.5) given its disks' relative motion: advances its
// springs, writes its strain rates and normal force (and its dashpot parts when Energy) and
// returns its load, as if intact (the strength check follows per chunk). Inlined into each loop
// that calls it (the bond pass alone, bonded_pair_forces), so each evaluates it alike.
template <bool Damping, bool Energy>
[[gnu::always_inline]] inline PairLoad bond_lane(const BondLaneView& v, std::int64_t q,
                                                 PairKinematics kin, double ri, double rj,
                                                 double wi, double wj) {
  const double dt = v.dt;
  const double d = kin.d, nx = kin.nx, ny = kin.ny, tx = kin.tx, ty = kin.ty;
  const double approach_rate = kin.approach_rate, slip_rate = kin.slip_rate;
  const double rotation_rate = wi - wj;

  const double un = v.normal_displacement[q] + approach_rate * dt;
  v.normal_displacement[q] = un;
  const double fn = v.kn[q] * un;
  const double fs = v.shear_force[q] - v.ks[q] * slip_rate * dt;
  v.shear_force[q] = fs;
  const double m = v.moment[q] - v.kr[q] * rotation_rate * dt;
  v.moment[q] = m;

  const double t = v.mean_thickness[q];
  v.normal_strain_rate[q] = std::abs(approach_rate) / t;
  v.shear_strain_rate[q] = std::abs(slip_rate) / t;
  v.normal_force[q] = fn;
  double f_normal = fn, f_shear = fs, moment = m;
  if constexpr (Damping) {
    // While the disks overlap, the particle kernel carries the dashpots of this contact.
    const bool apart = d >= ri + rj;
    // Each sum as x + a * b, then a select: one contraction into an FMA in every loop that
    // inlines this (the vector and scalar ones alike: BondedPairPass.*).
    const double fn_damped = f_normal + v.dashpot_normal[q] * approach_rate;
    const double fs_damped = f_shear - v.dashpot_shear[q] * slip_rate;
    const double m_damped = moment - v.dashpot_rolling[q] * rotation_rate;
    f_normal = apart ? fn_damped : f_normal;
    f_shear = apart ? fs_damped : f_shear;
    moment = apart ? m_damped : moment;
  }
  if constexpr (Energy) {
    v.fn_damp[q] = f_normal - fn;
    v.fs_damp[q] = f_shear - fs;
    v.m_damp[q] = moment - m;
  }
  PairLoad load;
  load.fx = -f_normal * nx + f_shear * tx;
  load.fy = -f_normal * ny + f_shear * ty;
  load.torque[0] = ri * f_shear + moment;
  load.torque[1] = rj * f_shear - moment;
  return load;
}

// The strength bound's arguments for the bonds of `a` this step: one floor for all bonds when
// they share sigma_w (lumped or dry mode), else each bond's own (grid mode).
inline ExactCheckArgs exact_check_args(const BondForceArgs& a, bool per_bond_floor) {
  const BondStrengthLaw& law = *a.law;
  const double log10_min_rate = std::log10(law.mh.rate.min_rate);
  const double n_phi = material::mohr_coulomb_n_phi(law.mh);
  const StrengthFloorScales shared_scales =
      law.strength_bound && !per_bond_floor
          ? strength_floor_scales(strength_floor(a.water_pressure, law.mh, log10_min_rate), n_phi)
          : StrengthFloorScales{};
  return {
      &law.mh, a.bond_water_pressure, shared_scales,       envelope_floor_table(), log10_min_rate,
      n_phi,   law.thickness,         1.0 / law.thickness, law.strength_bound};
}

// The bond part alone, each bond's kinematics from its disks: writes each bond's force into
// b.load and flags in `broke` the bonds that break this step (their force is already zero).
// The engine evaluates bonds with their pairs (bonded_pair_forces, the same bond_lane); this pass
// is the reference its tests compare with, and what the bond law's unit tests step.
// Called inside a parallel region (orphaned: ends with a barrier). Damping: needs the dashpot
// columns prepared (prepare_bond_dashpots). Energy: also writes the dashpot parts into
// bonds->fn_damp, fs_damp, m_damp (sized by the caller). Per chunk of each thread's share: the
// springs advanced and the forces written as if intact (a vectorised loop), the bonds the
// strength bound cannot clear flagged (flag_exact_checks), and those alone given the exact
// strength (break_flagged_bonds).
template <bool Damping, bool Energy, bool PerBondFloor>
void bond_forces_pass(const BondForceArgs& a) {
  const ParticleSet& p = *a.particles;
  BondStore& b = *a.bonds;
  const std::int64_t n = static_cast<std::int64_t>(b.size());
  const double *const x = p.x.data(), *const y = p.y.data(), *const vx = p.vx.data(),
                      *const vy = p.vy.data(), *const omega = p.omega.data(),
                      *const radius = p.r.data();
  const std::int32_t *const bi = b.i.data(), *const bj = b.j.data();
  PairLoad* const load = b.load.data();
  const BondLaneView lanes = bond_lane_view(b, a.dt);
  const ExactCheckArgs checks = exact_check_args(a, PerBondFloor);
  const auto drop_load = [load](std::int64_t q) { load[q] = PairLoad{}; };
  // Each thread's share in chunks, each through two vector loops: the springs and forces, then
  // the strength bound on the forces just written (still in L1); then the exact strength of the
  // bonds the bound did not clear (a few a step). As one loop the body needed
  // more registers than AVX2 has, and in grid mode it was not vectorised at all
  // (docs/performance.md, round 7).
  const std::int64_t threads = omp_get_num_threads(), thread = omp_get_thread_num();
  const std::int64_t share_begin = n * thread / threads, share_end = n * (thread + 1) / threads;
  for (std::int64_t chunk = share_begin; chunk < share_end; chunk += kBondChunk) {
    const std::int64_t chunk_end = std::min(share_end, chunk + kBondChunk);
#pragma omp simd
    for (std::int64_t q = chunk; q < chunk_end; ++q) {
      const std::int32_t i = bi[q], j = bj[q];
      // Each particle value read once, into a local (docs/performance.md round 8).
      const double ri = radius[i], rj = radius[j], wi = omega[i], wj = omega[j];
      const double dx = x[j] - x[i], dy = y[j] - y[i];
      const PairKinematics kin =
          pair_kinematics(dx, dy, dx * dx + dy * dy, vx[i] - vx[j], vy[i] - vy[j], wi, wj, ri, rj);
      load[q] = bond_lane<Damping, Energy>(lanes, q, kin, ri, rj, wi, wj);
    }
    // Most chunks have no bond near its strength: nothing to evaluate exactly.
    if (flag_exact_checks<PerBondFloor>(b, chunk, chunk_end, checks))
      break_flagged_bonds<Energy, PerBondFloor>(a, chunk, chunk_end, drop_load);
  }
#pragma omp barrier
}

template <bool Damping, bool Energy = false> void bond_forces(const BondForceArgs& a) {
  if (a.bond_water_pressure)
    bond_forces_pass<Damping, Energy, true>(a);
  else
    bond_forces_pass<Damping, Energy, false>(a);
}

// Instantiated in bond_kernels.cpp only (compiled to vectorise the first pass), so that every
// caller, the unit tests included, runs that code.
extern template void bond_forces<false, false>(const BondForceArgs&);
extern template void bond_forces<false, true>(const BondForceArgs&);
extern template void bond_forces<true, false>(const BondForceArgs&);
extern template void bond_forces<true, true>(const BondForceArgs&);

} // namespace mhdem::contact
