#pragma once
// The bond part of a bonded contact (physics.md §1.3–1.8): linear springs in parallel with the
// particle part, a rate-, pressure- and temperature-dependent strength, and the failure order of
// §1.6. The particle part (and its dashpots while the disks overlap) is the unbonded pair kernel;
// this pass adds the bond springs, and the dashpots while the bonded disks are apart.

#include <algorithm>
#include <array>
#include <cmath>

#include "contact/bond_store.hpp"
#include "contact/contact_parameters.hpp"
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
  double q = std::max(mh.rate.min_strength_fraction * q_star, 0.0);
  if (xi >= 0.0) q = std::max(q, q_star + xi * log10_min_rate);
  return q;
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

// True only if the exact check (§1.6, classify_bond_failure with the strength at the bond's
// rate) would find the bond intact: R_t, R_c and X(F) all grow with q_max (X is increasing in
// R_t and in R_c for a fixed F), so their values at q_floor <= q_max bound them below, and the
// shear/rolling ellipse with those smaller resistances is checked instead. q_floor = 0 or NaN,
// or a thickness factor of 0 (no resistance), leaves the decision to the exact path.
inline bool surely_intact(double fn, double fs, double m, double q_floor, double area, double n_phi,
                          double shear_factor, double rolling_factor, const double* floor_table) {
  if (!(q_floor > 0.0)) return false;
  const double rc = area * q_floor, rt = area * (q_floor / n_phi);
  const double sum = rc + rt;
  const double u = (fn + rt) / sum;
  if (!(u > 0.0 && u < 1.0)) return false;
  const double x = sum * floor_table[static_cast<int>(u * kEnvelopeFloorIntervals)];
  const double rs = shear_factor * x, rr = rolling_factor * x;
  // (F_s/R_s)^2 + (M/R_r)^2 < 1 without divisions; 1e-60 < R_s, R_r < 1e60 keeps (R_s R_r)^2
  // normal, so an underflow on the left only makes a load that is negligible anyway smaller, and
  // an overflow (inf) or NaN fails the test.
  if (!(rs > 1e-60 && rr > 1e-60 && rs < 1e60 && rr < 1e60)) return false;
  const double rsr = rs * rr;
  return fs * fs * (rr * rr) + m * m * (rs * rs) < rsr * rsr;
}

struct BondForceArgs {
  const ParticleSet* particles;
  BondStore* bonds;
  const ContactParameters* params;
  const BondStrengthLaw* law;
  double water_pressure;             // sigma_w [Pa] (lumped or dry mode)
  const double* bond_water_pressure; // per bond (grid mode), or nullptr
  double dt;
};

// Writes each bond's force into its slots and flags in `broke` the bonds that break this step
// (their force is already zero). Called inside a parallel region (orphaned omp for).
// Energy: also writes the dashpot parts into bonds->fn_damp, fs_damp, m_damp (sized by the
// caller).
template <bool Damping, bool Energy = false> void bond_forces(const BondForceArgs& a) {
  const ParticleSet& p = *a.particles;
  BondStore& b = *a.bonds;
  const ContactParameters& k = *a.params;
  const BondStrengthLaw& law = *a.law;
  const double dt = a.dt, lz = law.thickness;
  const std::int64_t n = static_cast<std::int64_t>(b.size());
  // Strength bound: one floor for all bonds when they share sigma_w (lumped or dry mode).
  const bool bound = law.strength_bound;
  const double log10_min_rate = std::log10(law.mh.rate.min_rate);
  const double n_phi = material::mohr_coulomb_n_phi(law.mh);
  const double shared_floor = bound && !a.bond_water_pressure
                                  ? strength_floor(a.water_pressure, law.mh, log10_min_rate)
                                  : 0.0;
  const double* const floor_table = envelope_floor_table();
#pragma omp for schedule(static)
  for (std::int64_t q = 0; q < n; ++q) {
    const std::int32_t i = b.i[q], j = b.j[q];
    const double dx = p.x[j] - p.x[i], dy = p.y[j] - p.y[i];
    const double d = std::sqrt(dx * dx + dy * dy);
    const double nx = dx / d, ny = dy / d, tx = -ny, ty = nx;
    const double dvx = p.vx[i] - p.vx[j], dvy = p.vy[i] - p.vy[j];
    const double approach_rate = dvx * nx + dvy * ny;
    const double slip_rate = dvx * tx + dvy * ty + p.omega[i] * p.r[i] + p.omega[j] * p.r[j];
    const double rotation_rate = p.omega[i] - p.omega[j];

    b.normal_displacement[q] += approach_rate * dt;
    const double fn = b.kn[q] * b.normal_displacement[q];
    b.shear_force[q] -= b.ks[q] * slip_rate * dt;
    b.moment[q] -= b.kr[q] * rotation_rate * dt;
    const double fs = b.shear_force[q], m = b.moment[q];

    const double t = b.mean_thickness[q];
    const double normal_rate = std::abs(approach_rate) / t, shear_rate = std::abs(slip_rate) / t;
    b.normal_strain_rate[q] = normal_rate;
    b.shear_strain_rate[q] = shear_rate;
    const double sigma_w = a.bond_water_pressure ? a.bond_water_pressure[q] : a.water_pressure;
    BondBreak failure = BondBreak::intact;
    const double q_floor = !bound                  ? 0.0
                           : a.bond_water_pressure ? strength_floor(sigma_w, law.mh, log10_min_rate)
                                                   : shared_floor;
    if (!surely_intact(fn, fs, m, q_floor, b.width[q] * lz, n_phi, b.shear_factor[q],
                       b.rolling_factor[q], floor_table)) {
      double rate = law.macroscopic_rate;
      if (law.reference_rate)
        rate = 1.0;
      else if (law.mh.rate_measure == RateMeasure::bond_normal)
        rate = normal_rate * law.rate_to_percent_per_min;
      else if (law.mh.rate_measure == RateMeasure::bond_equivalent)
        rate = std::hypot(normal_rate, shear_rate) * law.rate_to_percent_per_min;
      const material::BondNormalStrength r = material::bond_normal_strength(
          b.width[q], lz, material::bond_strength_limits(sigma_w, rate, law.mh));
      const double x = material::envelope_factor(fn, r.tension, r.compression);
      failure = material::classify_bond_failure(fn, fs, m, r.tension, r.compression,
                                                b.shear_factor[q] * x, b.rolling_factor[q] * x);
    }
    b.broke[q] = failure;
    double f_normal = 0.0, f_shear = 0.0, moment = 0.0;
    if (failure == BondBreak::intact) {
      f_normal = fn;
      f_shear = fs;
      moment = m;
    }
    b.normal_force[q] = f_normal;
    [[maybe_unused]] const double fn_spring = f_normal, fs_spring = f_shear, m_spring = moment;
    if constexpr (Damping) {
      // While the disks overlap, the particle kernel carries the dashpots of this contact.
      const bool apart = d >= p.r[i] + p.r[j];
      if (apart && failure == BondBreak::intact) {
        const double meff = p.mass[i] * p.mass[j] / (p.mass[i] + p.mass[j]);
        const double cn = k.damping_ratio * 2.0 * std::sqrt(meff * k.kn);
        f_normal += cn * approach_rate;
        f_shear -= k.damping_ratio * 2.0 * std::sqrt(meff * k.ks) * slip_rate;
        const double w = common_radius(p.r[i], p.r[j]) * k.rolling_beta;
        moment -= w * w * cn / 12.0 * rotation_rate;
      }
    }
    if constexpr (Energy) {
      b.fn_damp[q] = f_normal - fn_spring;
      b.fs_damp[q] = f_shear - fs_spring;
      b.m_damp[q] = moment - m_spring;
    }
    b.force_x[q] = -f_normal * nx + f_shear * tx;
    b.force_y[q] = -f_normal * ny + f_shear * ty;
    b.torque_i[q] = p.r[i] * f_shear + moment;
    b.torque_j[q] = p.r[j] * f_shear - moment;
  }
}

} // namespace mhdem::contact
