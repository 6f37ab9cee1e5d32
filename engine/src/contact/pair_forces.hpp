#pragma once
// The per-step force loops. Templated on the declared effects so that the inner loop carries no
// branch on flags; scene::build_pipeline picks the instantiation once.

#include <algorithm>
#include <cmath>

#include "contact/bond_store.hpp"
#include "contact/contact_parameters.hpp"
#include "contact/contact_store.hpp"
#include "contact/unbonded_law.hpp"
#include "core/particle_set.hpp"
#include "core/walls.hpp"

namespace mhdem::contact {

struct PairForceArgs {
  const ParticleSet* particles;
  ContactStore* pairs;
  const ContactParameters* params;
  double dt;
};

// The per-pair constants of the force law (ContactStore::Constants) of disks i and j: the same
// expressions as the kernel would evaluate on the fly, so results are bitwise identical.
inline ContactStore::Constants pair_constants(const ParticleSet& p, std::int32_t i, std::int32_t j,
                                              const ContactParameters& k) {
  ContactStore::Constants c;
  c.ri = p.r[i];
  c.rj = p.r[j];
  c.rbar = common_radius(p.r[i], p.r[j]);
  c.km = rolling_stiffness(k.kn, k.rolling_beta, c.rbar);
  const double meff = p.mass[i] * p.mass[j] / (p.mass[i] + p.mass[j]);
  c.cn = k.damping_ratio * 2.0 * std::sqrt(meff * k.kn);
  c.cs = k.damping_ratio * 2.0 * std::sqrt(meff * k.ks);
  const double b = c.rbar * k.rolling_beta;
  c.cm = b * b * c.cn / 12.0;
  return c;
}

// Fills c.constants after a rebuild (the disks' radii and masses and the stiffnesses, damping
// ratio and rolling beta of `k` must not change while they are in use). Outside parallel regions.
inline void prepare_pair_constants(const ParticleSet& p, ContactStore& c,
                                   const ContactParameters& k) {
  const std::int64_t n = static_cast<std::int64_t>(c.size());
  c.constants.resize(c.size());
#pragma omp parallel for schedule(static)
  for (std::int64_t q = 0; q < n; ++q) c.constants[q] = pair_constants(p, c.i[q], c.j[q], k);
}

// Physics.md §1.2 kinematics, §2 unbonded law, §3 dashpots. Writes per-pair forces; the gather
// pass sums them per particle.
// Bonds: pairs whose bond has broken slide with mu^b instead of mu^p (§1.6).
// Energy: also writes the per-step work terms of each pair into `pairs->work` (sized by the
// caller); the instantiation without it carries no trace of the bookkeeping.
// Performance (docs/performance.md): the per-pair constants come from pairs->constants when it
// is filled (no sqrt or division for them per step), and every parameter and array pointer is
// read once into a local, so that the compiler need not reload them after each store.
template <bool Rolling, bool Damping, bool Bonds, bool Energy = false>
void pair_forces(const PairForceArgs& a) {
  const ParticleSet& p = *a.particles;
  ContactStore& c = *a.pairs;
  const ContactParameters& k = *a.params;
  const double dt = a.dt;
  const double kn = k.kn, kun = k.kun, ks = k.ks, beta = k.rolling_beta;
  const double friction_p = k.friction;
  [[maybe_unused]] const double friction_b = k.bond_friction;
  const std::int64_t n = static_cast<std::int64_t>(c.size());
  const bool have_constants = c.constants.size() == c.size();
  const ContactStore::Constants* const pc = c.constants.data();
  const double *const px = p.x.data(), *const py = p.y.data(), *const pr = p.r.data();
  const double *const pvx = p.vx.data(), *const pvy = p.vy.data(), *const pw = p.omega.data();
  const std::int32_t *const ci = c.i.data(), *const cj = c.j.data();
  double *const h_fs = c.history.shear_force.data(), *const h_m = c.history.rolling_moment.data();
  double* const h_dmax = c.history.delta_max.data();
  [[maybe_unused]] const std::uint8_t* const h_broken = c.history.bond_broken.data();
  double *const o_fx = c.force_x.data(), *const o_fy = c.force_y.data();
  double *const o_ti = c.torque_i.data(), *const o_tj = c.torque_j.data();
  double *const o_fn = c.normal_force.data(), *const o_fs = c.shear_force_total.data();
  double* const o_m = c.moment_total.data();
#pragma omp for schedule(static)
  for (std::int64_t q = 0; q < n; ++q) {
    const std::int32_t i = ci[q], j = cj[q];
    const double dx = px[j] - px[i], dy = py[j] - py[i];
    const double ri = pr[i], rj = pr[j];
    const double rsum = ri + rj;
    const double d2 = dx * dx + dy * dy;
    if (d2 >= rsum * rsum) {
      if constexpr (Energy) {
        // An opening contact drops its spring history: the stored energy is released (as if the
        // Coulomb and rolling limits had gone to zero with F_n).
        double released = 0.0;
        const double fs_old = h_fs[q];
        released += 0.5 * fs_old * fs_old / ks;
        if constexpr (Rolling) {
          const double m_old = h_m[q];
          if (m_old != 0.0)
            released += 0.5 * m_old * m_old /
                        (have_constants && pc[q].ri == ri && pc[q].rj == rj
                             ? pc[q].km
                             : rolling_stiffness(kn, beta, common_radius(ri, rj)));
        }
        c.work.slip[q] = released;
        c.work.fn_damp[q] = c.work.fs_damp[q] = c.work.m_damp[q] = c.work.hysteresis[q] = 0.0;
        // Touching at the previous step (delta_max is reset once apart): the opening step's
        // work at the kink, with the overlap increment from the half-step velocities.
        double kink = 0.0;
        if (h_dmax[q] > 0.0) {
          const double d = std::sqrt(d2);
          const double approach = ((pvx[i] - pvx[j]) * dx + (pvy[i] - pvy[j]) * dy) / d;
          kink = normal_kink_work(rsum - d, approach * dt, h_dmax[q], kn, kun);
        }
        c.work.kink[q] = kink;
      }
      h_fs[q] = 0.0;
      h_m[q] = 0.0;
      h_dmax[q] = 0.0;
      o_fx[q] = o_fy[q] = o_ti[q] = o_tj[q] = 0.0;
      o_fn[q] = o_fs[q] = o_m[q] = 0.0;
      continue;
    }
    const ContactStore::Constants cq =
        have_constants && pc[q].ri == ri && pc[q].rj == rj ? pc[q] : pair_constants(p, i, j, k);
    const double d = std::sqrt(d2);
    const double nx = dx / d, ny = dy / d;
    const double tx = -ny, ty = nx;
    const double overlap = rsum - d;
    const double wi = pw[i], wj = pw[j];
    const double dvx = pvx[i] - pvx[j], dvy = pvy[i] - pvy[j];
    const double approach_rate = dvx * nx + dvy * ny;
    const double slip_rate = dvx * tx + dvy * ty + wi * ri + wj * rj;

    [[maybe_unused]] const double dmax_old = h_dmax[q];
    double dmax = h_dmax[q];
    double fn = hysteretic_normal_force(overlap, dmax, kn, kun);
    h_dmax[q] = dmax;
    [[maybe_unused]] const double fn_spring = fn;
    double friction = friction_p;
    if constexpr (Bonds) friction = h_broken[q] ? friction_b : friction_p;
    [[maybe_unused]] const double fs_old = h_fs[q];
    [[maybe_unused]] const double fs_trial = fs_old - ks * slip_rate * dt;
    double fs = h_fs[q];
    const bool sliding = tangential_force(fs, slip_rate * dt, ks, friction, fn);
    h_fs[q] = fs;
    [[maybe_unused]] const double fs_spring = fs;
    double moment = 0.0;
    [[maybe_unused]] double rolling_released = 0.0;
    if constexpr (Rolling) {
      const double km = cq.km;
      [[maybe_unused]] const double m_old = h_m[q];
      [[maybe_unused]] const double m_trial = m_old - km * (wi - wj) * dt;
      double m = h_m[q];
      rolling_moment(m, (wi - wj) * dt, km, rolling_limit(fn, beta, cq.rbar));
      h_m[q] = m;
      moment = m;
      if constexpr (Energy) rolling_released = slip_work(m_old, m_trial, moment, km);
    }
    [[maybe_unused]] const double moment_spring = moment;
    if constexpr (Damping) {
      fn = std::max(0.0, fn + cq.cn * approach_rate); // no attraction (physics.md §3)
      if (!sliding) fs -= cq.cs * slip_rate;
      if constexpr (Rolling) moment -= cq.cm * (wi - wj);
    }
    if constexpr (Energy) {
      c.work.fn_damp[q] = fn - fn_spring;
      c.work.fs_damp[q] = fs - fs_spring;
      c.work.m_damp[q] = moment - moment_spring;
      c.work.slip[q] = slip_work(fs_old, fs_trial, fs_spring, ks) + rolling_released;
      c.work.hysteresis[q] = hysteresis_loss(dmax_old, overlap, kn, kun);
      c.work.kink[q] = normal_kink_work(overlap, approach_rate * dt, dmax_old, kn, kun);
    }
    o_fx[q] = -fn * nx + fs * tx;
    o_fy[q] = -fn * ny + fs * ty;
    o_ti[q] = ri * fs + moment;
    o_tj[q] = rj * fs - moment;
    o_fn[q] = fn;
    o_fs[q] = fs;
    o_m[q] = moment;
  }
}

// Disk–wall contacts (physics.md §2.4): linear normal spring, optional friction, no rolling.
// Serial: few disks touch walls, and the wall force sums stay in a fixed order.
template <bool Damping, bool Energy = false>
void wall_forces(ParticleSet& p, Walls& walls, WallContacts* contacts, const ContactParameters& k,
                 double dt) {
  for (int w = 0; w < kWallCount; ++w) {
    WallContacts& wc = contacts[w];
    double total = 0.0;
    const double sign = kWallInwardSign[w]; // inward normal along the wall's axis
    for (std::size_t q = 0; q < wc.particle.size(); ++q) {
      const std::int32_t i = wc.particle[q];
      const double centre = kWallIsVertical[w] ? p.x[i] : p.y[i];
      const double overlap = p.r[i] - sign * (centre - walls.position[w]);
      if (overlap <= 0.0) {
        if constexpr (Energy) {
          wc.work.slip[q] =
              k.wall_ks > 0.0 ? 0.5 * wc.shear_force[q] * wc.shear_force[q] / k.wall_ks : 0.0;
          wc.work.fn_damp[q] = wc.work.fs_damp[q] = wc.work.m_damp[q] = wc.work.hysteresis[q] = 0.0;
          // A contact that opened in this step: the work at its kink (linear spring: K_un = K_n).
          const double ex = kWallIsVertical[w] ? sign : 0.0, ey = kWallIsVertical[w] ? 0.0 : sign;
          const double vrel_n = (p.vx[i] * ex + p.vy[i] * ey) - walls.velocity[w] * sign;
          wc.work.kink[q] = normal_kink_work(overlap, -vrel_n * dt, 0.0, k.wall_kn, k.wall_kn);
        }
        wc.shear_force[q] = wc.normal_force[q] = wc.shear_force_total[q] = 0.0;
        continue;
      }
      // Inward normal e (wall -> disk); tangent t = e rotated +90 degrees.
      const double ex = kWallIsVertical[w] ? sign : 0.0, ey = kWallIsVertical[w] ? 0.0 : sign;
      const double tx = -ey, ty = ex;
      const double vn_wall = walls.velocity[w] * sign;               // wall speed along e
      const double vrel_n = (p.vx[i] * ex + p.vy[i] * ey) - vn_wall; // + = leaving the wall
      // Contact point is at -r*e from the centre: slip of the disk surface along t.
      const double slip_rate = p.vx[i] * tx + p.vy[i] * ty - p.omega[i] * p.r[i];
      double fn = k.wall_kn * overlap;
      [[maybe_unused]] const double fs_old = wc.shear_force[q];
      [[maybe_unused]] const double fs_trial = fs_old - k.wall_ks * slip_rate * dt;
      const bool sliding =
          tangential_force(wc.shear_force[q], slip_rate * dt, k.wall_ks, k.wall_friction, fn);
      double fs = wc.shear_force[q];
      [[maybe_unused]] const double fn_spring = fn, fs_spring = fs;
      if constexpr (Damping) {
        const double cn = k.damping_ratio * 2.0 * std::sqrt(p.mass[i] * k.wall_kn);
        fn = std::max(0.0, fn - cn * vrel_n);
        if (!sliding && k.wall_friction > 0.0)
          fs -= k.damping_ratio * 2.0 * std::sqrt(p.mass[i] * k.wall_ks) * slip_rate;
      }
      if constexpr (Energy) {
        wc.work.fn_damp[q] = fn - fn_spring;
        wc.work.fs_damp[q] = fs - fs_spring;
        wc.work.m_damp[q] = wc.work.hysteresis[q] = 0.0;
        wc.work.slip[q] = slip_work(fs_old, fs_trial, fs_spring, k.wall_ks);
        wc.work.kink[q] = normal_kink_work(overlap, -vrel_n * dt, 0.0, k.wall_kn, k.wall_kn);
      }
      p.fx[i] += fn * ex + fs * tx;
      p.fy[i] += fn * ey + fs * ty;
      p.torque[i] += -p.r[i] * fs;
      wc.normal_force[q] = fn;
      wc.shear_force_total[q] = fs;
      total += fn;
    }
    walls.force[w] = total;
  }
}

// Sums the per-pair (and per-bond) forces into each particle in a fixed order (deterministic for
// any thread count). Branch-free on the side of each entry (it is random: a branch on it
// mispredicts about every other time): x - f and x + (-f) are the same in IEEE arithmetic.
template <bool Bonds>
void gather_forces(ParticleSet& p, const ContactStore& c, const BondStore* bonds) {
  const std::int64_t n = static_cast<std::int64_t>(p.size());
  const auto sum = [](const std::int32_t* offset, const std::int32_t* entries, std::int64_t i,
                      const double* fxs, const double* fys, const double* tis, const double* tjs,
                      double& fx, double& fy, double& t) {
    for (std::int32_t e = offset[i]; e < offset[i + 1]; ++e) {
      const std::int32_t code = entries[e];
      const std::int32_t q = code >> 1;
      const bool side_j = code & 1;
      const double gx = fxs[q], gy = fys[q], ti = tis[q], tj = tjs[q];
      fx += side_j ? -gx : gx;
      fy += side_j ? -gy : gy;
      t += side_j ? tj : ti;
    }
  };
#pragma omp for schedule(static)
  for (std::int64_t i = 0; i < n; ++i) {
    double fx = 0.0, fy = 0.0, t = 0.0;
    sum(c.pairs_of_particle_offset.data(), c.pairs_of_particle.data(), i, c.force_x.data(),
        c.force_y.data(), c.torque_i.data(), c.torque_j.data(), fx, fy, t);
    if constexpr (Bonds) {
      const BondStore& b = *bonds;
      sum(b.bonds_of_particle_offset.data(), b.bonds_of_particle.data(), i, b.force_x.data(),
          b.force_y.data(), b.torque_i.data(), b.torque_j.data(), fx, fy, t);
    }
    p.fx[i] = fx;
    p.fy[i] = fy;
    p.torque[i] = t;
  }
}

} // namespace mhdem::contact
