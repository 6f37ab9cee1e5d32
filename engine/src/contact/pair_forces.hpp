#pragma once
// The per-step force loops. Templated on the declared effects so that the inner loop carries no
// branch on flags; scene::build_pipeline picks the instantiation once.

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <type_traits>
#include <utility>

#include <omp.h>

#include "contact/bond_store.hpp"
#include "contact/contact_parameters.hpp"
#include "contact/contact_store.hpp"
#include "contact/pair_dashpots.hpp"
#include "contact/pair_kinematics.hpp"
#include "contact/unbonded_law.hpp"
#include "core/particle_set.hpp"
#include "core/thread_team.hpp"
#include "core/walls.hpp"

namespace mhdem::contact {

struct PairForceArgs {
  const ParticleSet* particles;
  ContactStore* pairs;
  const ContactParameters* params;
  double dt;
  // When the team's last thread first runs the fluid's pressure solve (Simulation::
  // compute_forces), its share of the pairs (0 to 1/threads); negative: equal shares. Which
  // thread computes a pair changes nothing in its result.
  double last_thread_share = -1.0;
  // Whether the unbonded and the bonded pass each end at a barrier. With the solve beside, the
  // caller has one barrier after both instead (the passes write disjoint slots; the gather after
  // it reads them all): a thread done with its unbonded pairs goes on with its bonded ones, and
  // each thread notes when it finished, from which the caller sets the next share.
  bool barrier_after_unbonded = true;
  bool barrier_after_bonded = true;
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
  const PairDashpots dashpots = pair_dashpots(p.mass[i], p.mass[j], c.rbar, k);
  c.cn = dashpots.normal;
  c.cs = dashpots.shear;
  c.cm = dashpots.rolling;
  return c;
}

// Fills c.constants after a rebuild (the disks' radii and masses and the stiffnesses, damping
// ratio and rolling beta of `k` must not change while they are in use). Outside parallel regions.
inline void prepare_pair_constants(const ParticleSet& p, ContactStore& c,
                                   const ContactParameters& k) {
  const std::int64_t n = static_cast<std::int64_t>(c.size());
  c.constants.resize(c.size());
  c.needs_scalar_pass.assign(c.size(), 0);
#pragma omp parallel for schedule(static) num_threads(thread_team(p.size()))
  for (std::int64_t q = 0; q < n; ++q) c.constants.set(q, pair_constants(p, c.i[q], c.j[q], k));
}

// Everything the pair kernels read or write, read once into locals: the stores through double*
// would otherwise make the compiler reload every parameter and array pointer after each one.
struct PairKernelView {
  const ParticleSet& p;
  ContactStore& c;
  const ContactParameters& k;
  double dt, kn, kun, ks, beta, friction_p, friction_b;
  bool have_constants;
  const ContactStore::ConstantColumns& pc;
  const double *px, *py, *pr, *pvx, *pvy, *pw;
  const std::int32_t *ci, *cj;
  double *h_fs, *h_m, *h_dmax;
  const std::int32_t* h_broken;
  PairLoad* o_load;
  double *o_fn, *o_fs, *o_m;
  // The columns of pc and c.work as pointers (c.work sized by the caller when Energy): the
  // vectorised loops read no vector's data pointer per lane (GCC 12 did not hoist those loads
  // out of the bonded pass's loop, and kept it scalar).
  const double *c_ri, *c_rj, *c_rbar, *c_km, *c_cn, *c_cs, *c_cm;
  double *w_fn_damp, *w_fs_damp, *w_m_damp, *w_slip, *w_hysteresis, *w_kink;
  std::int32_t* scalar;
};

inline PairKernelView pair_kernel_view(const PairForceArgs& a) {
  const ParticleSet& p = *a.particles;
  ContactStore& c = *a.pairs;
  const ContactParameters& k = *a.params;
  return {p,
          c,
          k,
          a.dt,
          k.kn,
          k.kun,
          k.ks,
          k.rolling_beta,
          k.friction,
          k.bond_friction,
          c.constants.size() == c.size() && c.needs_scalar_pass.size() == c.size(),
          c.constants,
          p.x.data(),
          p.y.data(),
          p.r.data(),
          p.vx.data(),
          p.vy.data(),
          p.omega.data(),
          c.i.data(),
          c.j.data(),
          c.history.shear_force.data(),
          c.history.rolling_moment.data(),
          c.history.delta_max.data(),
          c.history.bond_broken.data(),
          c.load.data(),
          c.normal_force.data(),
          c.shear_force_total.data(),
          c.moment_total.data(),
          c.constants.ri.data(),
          c.constants.rj.data(),
          c.constants.rbar.data(),
          c.constants.km.data(),
          c.constants.cn.data(),
          c.constants.cs.data(),
          c.constants.cm.data(),
          c.work.fn_damp.data(),
          c.work.fs_damp.data(),
          c.work.m_damp.data(),
          c.work.slip.data(),
          c.work.hysteresis.data(),
          c.work.kink.data(),
          c.needs_scalar_pass.data()};
}

// Physics.md §1.2 kinematics, §2 unbonded law, §3 dashpots, for pair q. Writes its forces; the
// gather pass sums them per particle.
// Bonds: pairs whose bond has broken slide with mu^b instead of mu^p (§1.6).
// Energy: also writes the per-step work terms of the pair into `pairs->work` (sized by the
// caller); the instantiation without it carries no trace of the bookkeeping.
// The per-pair constants come from pairs->constants when it is filled and made for these radii
// (no sqrt or division for them per step), else they are evaluated here.
template <bool Rolling, bool Damping, bool Bonds, bool Energy>
inline void pair_force(const PairKernelView& v, std::int64_t q) {
  const double dt = v.dt, kn = v.kn, kun = v.kun, ks = v.ks, beta = v.beta;
  const double *const px = v.px, *const py = v.py, *const pr = v.pr;
  const double *const pvx = v.pvx, *const pvy = v.pvy, *const pw = v.pw;
  double *const h_fs = v.h_fs, *const h_m = v.h_m, *const h_dmax = v.h_dmax;
  const ContactStore::ConstantColumns& pc = v.pc;
  const bool have_constants = v.have_constants;
  ContactStore& c = v.c;
  const std::int32_t i = v.ci[q], j = v.cj[q];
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
                      (have_constants && pc.ri[q] == ri && pc.rj[q] == rj
                           ? pc.km[q]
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
    v.o_load[q] = PairLoad{};
    v.o_fn[q] = v.o_fs[q] = v.o_m[q] = 0.0;
    return;
  }
  const ContactStore::Constants cq = have_constants && pc.ri[q] == ri && pc.rj[q] == rj
                                         ? pc.get(q)
                                         : pair_constants(v.p, i, j, v.k);
  const double wi = pw[i], wj = pw[j];
  const PairKinematics kin =
      pair_kinematics(dx, dy, d2, pvx[i] - pvx[j], pvy[i] - pvy[j], wi, wj, ri, rj);
  const double nx = kin.nx, ny = kin.ny, tx = kin.tx, ty = kin.ty;
  const double approach_rate = kin.approach_rate, slip_rate = kin.slip_rate;
  const double overlap = rsum - kin.d;

  [[maybe_unused]] const double dmax_old = h_dmax[q];
  double dmax = h_dmax[q];
  double fn = hysteretic_normal_force(overlap, dmax, kn, kun);
  h_dmax[q] = dmax;
  [[maybe_unused]] const double fn_spring = fn;
  double friction = v.friction_p;
  if constexpr (Bonds) friction = v.h_broken[q] ? v.friction_b : v.friction_p;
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
  v.o_load[q] =
      PairLoad{-fn * nx + fs * tx, -fn * ny + fs * ty, {ri * fs + moment, rj * fs - moment}};
  v.o_fn[q] = fn;
  v.o_fs[q] = fs;
  v.o_m[q] = moment;
}

// The bond part a lane of the vectorised pair law adds to the pair's load: none here (the
// bonded pass passes bond_lane, bonded_pair_forces.hpp).
struct NoBondPart {};

// Pair q of the vectorised pass (pair_forces_vector_pass, bonded_pair_forces): writes its history,
// forces and load (0 while the disks are apart, and for a pair left to the scalar pass) plus the
// bond part's load bond_part(q, kinematics, r_i, r_j, omega_i, omega_j) (and work terms when
// Energy), and returns what the scalar pass after it must do for the pair
// (ContactStore::kStaleConstants, kKinkWork or 0). Inlined into each loop, so every expression is
// evaluated as in the loop that calls it; it returns no record, since the loop's `omp simd` makes
// a record the loop holds an array over its lanes, which GCC 12 does not vectorise as such
// (stores into it are "not suitable for scatter store").
template <bool Rolling, bool Damping, bool Bonds, bool Energy, class BondPart>
[[gnu::always_inline]] inline std::int32_t pair_lane(const PairKernelView& v, std::int64_t q,
                                                     const BondPart& bond_part) {
  const double dt = v.dt, kn = v.kn, kun = v.kun, ks = v.ks, beta = v.beta;
  const double friction_p = v.friction_p;
  [[maybe_unused]] const double friction_b = v.friction_b;
  const double *const c_ri = v.c_ri, *const c_rj = v.c_rj;
  [[maybe_unused]] const double *const c_rbar = v.c_rbar, *const c_km = v.c_km;
  [[maybe_unused]] const double *const c_cn = v.c_cn, *const c_cs = v.c_cs, *const c_cm = v.c_cm;
  const double *const px = v.px, *const py = v.py, *const pr = v.pr;
  const double *const pvx = v.pvx, *const pvy = v.pvy, *const pw = v.pw;
  const std::int32_t *const ci = v.ci, *const cj = v.cj;
  double *const h_fs = v.h_fs, *const h_m = v.h_m, *const h_dmax = v.h_dmax;
  [[maybe_unused]] const std::int32_t* const h_broken = v.h_broken;
  double *const o_fn = v.o_fn, *const o_fs = v.o_fs, *const o_m = v.o_m;
  [[maybe_unused]] double *const w_fn_damp = v.w_fn_damp, *const w_fs_damp = v.w_fs_damp,
                                 *const w_m_damp = v.w_m_damp, *const w_slip = v.w_slip,
                                 *const w_hysteresis = v.w_hysteresis, *const w_kink = v.w_kink;
  const std::int32_t i = ci[q], j = cj[q];
  const double dx = px[j] - px[i], dy = py[j] - py[i];
  const double ri = pr[i], rj = pr[j];
  const double rsum = ri + rj;
  const double d2 = dx * dx + dy * dy;
  const bool apart = d2 >= rsum * rsum;
  const bool fresh = (c_ri[q] == ri) & (c_rj[q] == rj);
  const double wi = pw[i], wj = pw[j];
  const PairKinematics kin =
      pair_kinematics(dx, dy, d2, pvx[i] - pvx[j], pvy[i] - pvy[j], wi, wj, ri, rj);
  const double nx = kin.nx, ny = kin.ny, tx = kin.tx, ty = kin.ty;
  const double approach_rate = kin.approach_rate, slip_rate = kin.slip_rate;
  const double overlap = rsum - kin.d;

  const double dmax_old = h_dmax[q];
  double dmax = dmax_old;
  double fn = hysteretic_normal_force(overlap, dmax, kn, kun);
  [[maybe_unused]] const double fn_spring = fn;
  double friction = friction_p;
  if constexpr (Bonds) friction = h_broken[q] ? friction_b : friction_p;
  const double fs_old = h_fs[q];
  double fs = fs_old;
  const bool sliding = tangential_force(fs, slip_rate * dt, ks, friction, fn);
  const double fs_spring = fs;
  const double m_old = h_m[q];
  double moment = 0.0;
  if constexpr (Rolling) {
    double m = m_old;
    rolling_moment(m, (wi - wj) * dt, c_km[q], rolling_limit(fn, beta, c_rbar[q]));
    moment = m;
  }
  const double moment_spring = moment;
  if constexpr (Damping) {
    fn = std::max(0.0, fn + c_cn[q] * approach_rate);
    const double fs_damped = fs - c_cs[q] * slip_rate;
    fs = sliding ? fs : fs_damped;
    if constexpr (Rolling) moment -= c_cm[q] * (wi - wj);
  }
  const bool keep = !apart & !fresh; // for pair_force: history as it was
  std::int32_t flag = keep ? ContactStore::kStaleConstants : 0;
  h_dmax[q] = apart ? 0.0 : keep ? dmax_old : dmax;
  h_fs[q] = apart ? 0.0 : keep ? fs_old : fs_spring;
  if constexpr (Rolling)
    h_m[q] = apart ? 0.0 : keep ? m_old : moment_spring;
  else
    h_m[q] = apart ? 0.0 : m_old;
  const double fx = -fn * nx + fs * tx, fy = -fn * ny + fs * ty;
  const double ti = ri * fs + moment, tj = rj * fs - moment;
  // Zeroed by a bit mask, not a select: GCC 12 turns a select per field into masked stores,
  // which it cannot interleave into the record (+0.0 either way).
  const std::uint64_t counted_bits = -static_cast<std::uint64_t>(!apart & !keep);
  const auto if_counted = [counted_bits](double value) {
    return std::bit_cast<double>(std::bit_cast<std::uint64_t>(value) & counted_bits);
  };
  PairLoad* const load = v.o_load + q;
  if constexpr (std::is_same_v<BondPart, NoBondPart>) {
    load->fx = if_counted(fx);
    load->fy = if_counted(fy);
    load->torque[0] = if_counted(ti);
    load->torque[1] = if_counted(tj);
  } else {
    const PairLoad bond = bond_part(q, kin, ri, rj, wi, wj);
    load->fx = if_counted(fx) + bond.fx;
    load->fy = if_counted(fy) + bond.fy;
    load->torque[0] = if_counted(ti) + bond.torque[0];
    load->torque[1] = if_counted(tj) + bond.torque[1];
  }
  o_fn[q] = apart ? 0.0 : fn;
  o_fs[q] = apart ? 0.0 : fs;
  o_m[q] = apart ? 0.0 : moment;
  if constexpr (Energy) {
    // pair_force's two branches, each term evaluated once on arguments selected per pair (the
    // same operations, so the same roundings): an opening pair's released spring energy
    // 0.5 F_s F_s / k_s (+ the rolling one) is slip_work's 0.5 (old + clamped)(trial - clamped)
    // / k with other factors; its kink work that of the contact's approach from the centres.
    const double fs_trial = fs_old - ks * slip_rate * dt;
    const double shear_work =
        0.5 * (apart ? fs_old : fs_old + fs_spring) * (apart ? fs_old : fs_trial - fs_spring) / ks;
    double rolling_work = 0.0;
    if constexpr (Rolling) {
      const double m_trial = m_old - c_km[q] * (wi - wj) * dt;
      rolling_work = 0.5 * (apart ? m_old : m_old + moment_spring) *
                     (apart ? m_old : m_trial - moment_spring) / c_km[q];
    }
    double released = 0.0;
    released += shear_work;
    if constexpr (Rolling) released = m_old != 0.0 ? released + rolling_work : released;
    const double slip_touching = shear_work + rolling_work;
    const double hysteresis_touching = hysteresis_loss(dmax_old, overlap, kn, kun);
    w_fn_damp[q] = apart ? 0.0 : fn - fn_spring;
    w_fs_damp[q] = apart ? 0.0 : fs - fs_spring;
    w_m_damp[q] = apart ? 0.0 : moment - moment_spring;
    w_slip[q] = apart ? released : slip_touching;
    w_hysteresis[q] = apart ? 0.0 : hysteresis_touching;
    // The kink work is 0 unless the step straddles a kink of the normal law (~0.2 % of the
    // touching pairs a step, docs/performance.md round 7). Here only whether it does
    // (normal_kink_work's own test; an opening pair: whether it touched); the work itself after
    // the pass (pair_kink_work), which reads delta_max before the step from w_kink.
    // The new force is fn_spring: normal_force_at(overlap, dmax_old, ...) is the same call on
    // the same arguments (a touching pair has overlap >= 0, and at 0 both give 0). Written as
    // that call, with the increment named apart, the loop was not vectorised at all in the 8
    // Energy instantiations (GCC 12: "no vectype for stmt"; docs/performance.md, round 9);
    // the test pair_pass_vectorised reads the compiler's report.
    const double old_overlap = overlap - approach_rate * dt;
    const double f_old = normal_force_at(old_overlap, dmax_old, kn, kun);
    const bool kinks =
        apart ? dmax_old > 0.0
              : straddles_normal_kink(old_overlap, overlap, f_old, fn_spring, dmax_old);
    w_kink[q] = kinks ? dmax_old : 0.0;
    flag = keep ? ContactStore::kStaleConstants : kinks ? ContactStore::kKinkWork : 0;
  }
  return flag;
}

// The same law over pairs [begin, end) as one vectorisable loop (no branch: both sides of each
// condition are computed and one selected), for pairs whose constants were made for their
// radii; it flags the others in pairs->needs_scalar_pass, leaving their history untouched, for
// pair_force (and, when Energy, the pairs whose kink work is not 0, for pair_kink_work), and
// returns whether there were any. Each expression is pair_force's, written so
// that it contracts into the same FMAs, so that results are bitwise the same
// (docs/performance.md, rounds 3 and 4). Requires pairs->constants filled (and pairs->work sized
// when Energy).
template <bool Rolling, bool Damping, bool Bonds, bool Energy>
bool pair_forces_vector_pass(const PairKernelView& v, std::int64_t begin, std::int64_t end) {
  std::int32_t* const scalar = v.scalar;
  // A copy whose address nothing else holds: else the loop's stores through double* may alias
  // the view's scalars (dt, the stiffnesses), reloaded in every lane, and GCC keeps the loop
  // scalar ("no vectype for stmt: dt = v->dt").
  const PairKernelView lane_view = v;
  const NoBondPart no_bond_part;
  std::int32_t any_scalar = 0;
#pragma omp simd safelen(8) reduction(| : any_scalar)
  for (std::int64_t q = begin; q < end; ++q) {
    const std::int32_t flag =
        pair_lane<Rolling, Damping, Bonds, Energy>(lane_view, q, no_bond_part);
    scalar[q] = flag;
    any_scalar |= flag;
  }
  return any_scalar != 0;
}

// Pair q's disks and their centres' offset, as the scalar passes after the vector pass read them
// (pair_force's expressions: the same roundings).
struct PairCentres {
  std::int32_t i, j;
  double dx, dy, ri, rj, rsum, d2;
  bool apart() const { return d2 >= rsum * rsum; }
};

inline PairCentres pair_centres(const PairKernelView& v, std::int64_t q) {
  PairCentres c;
  c.i = v.ci[q];
  c.j = v.cj[q];
  c.dx = v.px[c.j] - v.px[c.i];
  c.dy = v.py[c.j] - v.py[c.i];
  c.ri = v.pr[c.i];
  c.rj = v.pr[c.j];
  c.rsum = c.ri + c.rj;
  c.d2 = c.dx * c.dx + c.dy * c.dy;
  return c;
}

inline PairKinematics pair_kinematics(const PairKernelView& v, const PairCentres& c) {
  return pair_kinematics(c.dx, c.dy, c.d2, v.pvx[c.i] - v.pvx[c.j], v.pvy[c.i] - v.pvy[c.j],
                         v.pw[c.i], v.pw[c.j], c.ri, c.rj);
}

// The kink work of pair q flagged by the vector pass (ContactStore::kKinkWork), pair_force's
// expressions for it (the same roundings); w_kink holds delta_max before the step.
inline void pair_kink_work(const PairKernelView& v, std::int64_t q) {
  const PairCentres c = pair_centres(v, q);
  double* const w_kink = v.c.work.kink.data();
  const double dmax_old = w_kink[q];
  if (c.apart()) {
    const double d = std::sqrt(c.d2);
    const double approach =
        ((v.pvx[c.i] - v.pvx[c.j]) * c.dx + (v.pvy[c.i] - v.pvy[c.j]) * c.dy) / d;
    w_kink[q] = normal_kink_work(c.rsum - d, approach * v.dt, dmax_old, v.kn, v.kun);
    return;
  }
  const PairKinematics kin = pair_kinematics(v, c);
  w_kink[q] = normal_kink_work(c.rsum - kin.d, kin.approach_rate * v.dt, dmax_old, v.kn, v.kun);
}

// The scalar law over pairs [begin, end). Orphaned omp for.
template <bool Rolling, bool Damping, bool Bonds, bool Energy>
void pair_forces_scalar_pass(const PairKernelView& v, std::int64_t begin, std::int64_t end) {
#pragma omp for schedule(static)
  for (std::int64_t q = begin; q < end; ++q) pair_force<Rolling, Damping, Bonds, Energy>(v, q);
}

// Thread `thread`'s share of [begin, end) (static and in order: deterministic).
inline std::pair<std::int64_t, std::int64_t>
thread_share(std::int64_t begin, std::int64_t end, std::int64_t thread, std::int64_t threads) {
  const std::int64_t n = end - begin;
  return {begin + n * thread / threads, begin + n * (thread + 1) / threads};
}

// The same with the last thread taking the fraction `last_share` of the range and the others
// equal parts of the rest (PairForceArgs::last_thread_share); negative: equal shares.
inline std::pair<std::int64_t, std::int64_t> thread_share(std::int64_t begin, std::int64_t end,
                                                          std::int64_t thread, std::int64_t threads,
                                                          double last_share) {
  if (!(last_share >= 0.0) || threads < 2) return thread_share(begin, end, thread, threads);
  const std::int64_t n = end - begin;
  const std::int64_t others =
      n - std::clamp<std::int64_t>(std::llround(last_share * static_cast<double>(n)), 0, n);
  if (thread == threads - 1) return {begin + others, end};
  return {begin + others * thread / (threads - 1), begin + others * (thread + 1) / (threads - 1)};
}

// The unbonded pairs (slots from pairs->bonded_count on; the bonded ones are bonded_pair_forces').
// Called inside a parallel region (orphaned: an omp for, or a barrier at the end).
// With the per-pair constants filled, each thread runs the vectorised pass over its share of the
// pairs, then the scalar law over those of them whose constants do not fit (rare: radii changed
// since the rebuild), so one barrier suffices; else one scalar pass.
template <bool Rolling, bool Damping, bool Bonds, bool Energy = false>
void pair_forces(const PairForceArgs& a) {
  const PairKernelView v = pair_kernel_view(a);
  const std::int64_t n = static_cast<std::int64_t>(v.c.size());
  const std::int64_t first = static_cast<std::int64_t>(v.c.bonded_count);
  if (!v.have_constants) {
    pair_forces_scalar_pass<Rolling, Damping, Bonds, Energy>(v, first, n);
    return;
  }
  const auto [begin, end] =
      thread_share(first, n, omp_get_thread_num(), omp_get_num_threads(), a.last_thread_share);
  if (pair_forces_vector_pass<Rolling, Damping, Bonds, Energy>(v, begin, end)) {
    const std::int32_t* const scalar = v.c.needs_scalar_pass.data();
    for (std::int64_t q = begin; q < end; ++q) {
      if (scalar[q] == ContactStore::kStaleConstants)
        pair_force<Rolling, Damping, Bonds, Energy>(v, q);
      if constexpr (Energy)
        if (scalar[q] == ContactStore::kKinkWork) pair_kink_work(v, q);
    }
  }
  if (a.barrier_after_unbonded) {
#pragma omp barrier
  }
}

// Instantiated in pair_kernels.cpp only (compiled to vectorise the pass, like bond_kernels.cpp),
// so that every caller, the unit tests included, runs that code.
extern template void pair_forces<false, false, false, false>(const PairForceArgs&);
extern template void pair_forces<false, false, true, false>(const PairForceArgs&);
extern template void pair_forces<false, true, false, false>(const PairForceArgs&);
extern template void pair_forces<false, true, true, false>(const PairForceArgs&);
extern template void pair_forces<true, false, false, false>(const PairForceArgs&);
extern template void pair_forces<true, false, true, false>(const PairForceArgs&);
extern template void pair_forces<true, true, false, false>(const PairForceArgs&);
extern template void pair_forces<true, true, true, false>(const PairForceArgs&);
extern template void pair_forces<false, false, false, true>(const PairForceArgs&);
extern template void pair_forces<false, false, true, true>(const PairForceArgs&);
extern template void pair_forces<false, true, false, true>(const PairForceArgs&);
extern template void pair_forces<false, true, true, true>(const PairForceArgs&);
extern template void pair_forces<true, false, false, true>(const PairForceArgs&);
extern template void pair_forces<true, false, true, true>(const PairForceArgs&);
extern template void pair_forces<true, true, false, true>(const PairForceArgs&);
extern template void pair_forces<true, true, true, true>(const PairForceArgs&);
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

// Sums the per-pair loads (a bonded pair's holds its bond part too) into each particle in a
// fixed order (deterministic for any thread count). Branch-free on the side of each entry (it is
// random: a branch on it mispredicts about every other time, and GCC 12 turns `side ? -f : f`
// into one): the force is added times a sign, exact (x + (-1) f, fused or not, is x - f in IEEE
// arithmetic), and the torque of the side read by index.
inline void gather_forces(ParticleSet& p, const ContactStore& c) {
  const std::int64_t n = static_cast<std::int64_t>(p.size());
  const std::int32_t* const offset = c.pairs_of_particle_offset.data();
  const std::int32_t* const entries = c.pairs_of_particle.data();
  const PairLoad* const loads = c.load.data();
#pragma omp for schedule(static)
  for (std::int64_t i = 0; i < n; ++i) {
    double fx = 0.0, fy = 0.0, t = 0.0;
    for (std::int32_t e = offset[i]; e < offset[i + 1]; ++e) {
      const std::int32_t code = entries[e];
      const PairLoad& load = loads[code >> 1];
      const int side = code & 1;
      const double sign = 1.0 - 2.0 * static_cast<double>(side); // +1 on i's side, -1 on j's
      fx += sign * load.fx;
      fy += sign * load.fy;
      t += load.torque[side];
    }
    p.fx[i] = fx;
    p.fy[i] = fy;
    p.torque[i] = t;
  }
}

} // namespace mhdem::contact
