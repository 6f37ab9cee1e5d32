#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <random>

#include "contact/pair_forces.hpp"
#include "sim/simulation.hpp"
#include "support/test_scene.hpp"

namespace mhdem {
namespace {

struct TwoDiskKernel {
  ParticleSet p;
  contact::ContactStore c;
  contact::ContactParameters k;
  TwoDiskKernel(double overlap) {
    p.resize(2);
    p.r = {4e-3, 3e-3};
    p.x = {0.0, 7e-3 - overlap};
    for (std::size_t i = 0; i < 2; ++i) p.set_mass_properties(i, 2650.0, 1.0);
    c.rebuild({0}, {1}, 2);
    k.kn = 6e8;
    k.kun = 6e8 / 0.95;
    k.ks = 4e8;
    k.friction = 0.5;
    k.rolling_beta = 0.5;
  }
  template <bool Rolling> void steps(int n, double dt) {
    for (int s = 0; s < n; ++s) contact::pair_forces<Rolling, false, false>({&p, &c, &k, dt});
  }
};

TEST(PairForces, SlidingShearForceEqualsMuTimesNormalForce) {
  TwoDiskKernel t(1e-5);
  t.p.vy[0] = 0.01; // disk 0 slides along the tangent (the contact normal is +x)
  t.steps<false>(2000, 1e-6);
  const double fn = t.c.normal_force[0];
  // 1e-9: the overlap is r_i + r_j - |x_j - x_i|, which loses ~7 digits to cancellation.
  EXPECT_NEAR(fn, 6e8 * 1e-5, 1e-9 * fn);
  EXPECT_EQ(std::abs(t.c.shear_force_total[0]), 0.5 * fn); // the slider sets mu*F_n exactly
  // Force on disk 0 opposes its motion (+y): the y component is -mu F_n.
  EXPECT_DOUBLE_EQ(t.c.load[0].fy, -0.5 * fn);
}

TEST(PairForces, RollingMomentSaturatesAtLimit) {
  TwoDiskKernel t(1e-5);
  t.p.omega[0] = 50.0;
  t.p.omega[1] = -50.0; // gear-like: no slip, pure relative rotation 100 rad/s
  t.p.vy[0] = 0.0;
  // Slip rate = omega0 r0 + omega1 r1 = 0.2 - 0.15 = 0.05 m/s: remove it with a translation.
  t.p.vy[1] = 0.05;
  t.steps<true>(3000, 1e-6);
  const double rbar = contact::common_radius(4e-3, 3e-3);
  const double limit = contact::rolling_limit(t.c.normal_force[0], 0.5, rbar);
  EXPECT_DOUBLE_EQ(std::abs(t.c.moment_total[0]), limit);
  EXPECT_LT(t.c.moment_total[0], 0.0); // opposes omega_i - omega_j > 0
}

Scene sliding_scene() {
  Scene s = test::basic_scene();
  s.time_step.automatic = false;
  s.time_step.fixed = 1e-7;
  return s;
}

std::vector<double> shear_history(bool rebuild_midway) {
  // Approaching at 0.1 m/s: the contact lasts ~330 steps, sliding tangentially meanwhile.
  InitialParticles init = test::two_disks(4e-3, 4e-3, -1e-7);
  init.vx = {0.05, -0.05};
  init.vy = {0.02, -0.02};
  init.omega = {0.0, 0.0};
  Simulation sim(sliding_scene(), init);
  std::vector<double> fs;
  for (int s = 0; s < 200; ++s) {
    if (rebuild_midway && s == 100) sim.rebuild_neighbours();
    sim.step();
    fs.push_back(sim.pairs.shear_force_total.at(0));
  }
  return fs;
}

TEST(PairForces, ShearForceIsContinuousAcrossNeighbourRebuild) {
  const auto plain = shear_history(false);
  const auto rebuilt = shear_history(true);
  ASSERT_NE(plain[150], 0.0); // the contact carries shear at the rebuild
  for (std::size_t s = 0; s < plain.size(); ++s) EXPECT_EQ(plain[s], rebuilt[s]) << s;
}

// The per-pair work terms of the energy bookkeeping, with their names for messages.
const std::pair<std::vector<double> contact::ContactWork::*, const char*> kWorkTerms[] = {
    {&contact::ContactWork::fn_damp, "fn_damp"},       {&contact::ContactWork::fs_damp, "fs_damp"},
    {&contact::ContactWork::m_damp, "m_damp"},         {&contact::ContactWork::slip, "slip"},
    {&contact::ContactWork::hysteresis, "hysteresis"}, {&contact::ContactWork::kink, "kink"}};

// A jittered lattice of 120 disks of random radii: about half of the 400-odd neighbour pairs
// overlap, the others are apart; random velocities and spins; every third pair's bond broken.
struct JitteredPacking {
  ParticleSet p;
  contact::ContactStore c;
  contact::ContactParameters k;
  explicit JitteredPacking(bool constants) {
    std::mt19937_64 rng(20261215);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    const int nx = 12, ny = 10;
    const double spacing = 2e-3;
    p.resize(nx * ny);
    for (int a = 0; a < nx * ny; ++a) {
      p.r[a] = 1e-3 * (1.0 + 0.08 * u(rng));
      p.x[a] = spacing * (a % nx) + 1e-4 * u(rng);
      p.y[a] = spacing * (a / nx) + 1e-4 * u(rng);
      p.vx[a] = 0.05 * u(rng);
      p.vy[a] = 0.05 * u(rng);
      p.omega[a] = 500.0 * u(rng); // surface speed up to 0.5 m/s: many contacts slide
      p.set_mass_properties(a, 2650.0, 1.0);
    }
    std::vector<std::int32_t> is, js;
    for (int a = 0; a < nx * ny; ++a)
      for (int b = a + 1; b < nx * ny; ++b)
        if (std::hypot(p.x[b] - p.x[a], p.y[b] - p.y[a]) < 3e-3) {
          is.push_back(a);
          js.push_back(b);
        }
    c.rebuild(is, js, p.size());
    for (std::size_t q = 0; q < c.size(); q += 3) c.history.bond_broken[q] = 1;
    k.kn = 6e8;
    k.kun = 6e8 / 0.95;
    k.ks = 4e8;
    k.friction = 0.5;
    k.bond_friction = 0.3;
    k.rolling_beta = 0.5;
    k.damping_ratio = 0.2;
    if (constants) contact::prepare_pair_constants(p, c, k);
  }
  // With the energy bookkeeping: each pair's work terms summed over the steps (the released
  // energy and the kinks occur on a few steps only, seldom the last one).
  contact::ContactWork work_sum;
  // Moves the disks a step (the kernel reads positions and velocities only) between kernel calls.
  template <bool R, bool D, bool B, bool E> void steps(int n, double dt) {
    if constexpr (E) {
      c.work.resize(c.size());
      work_sum.resize(c.size());
    }
    for (int s = 0; s < n; ++s) {
      // The disks turn back at a quarter and at half the steps: contacts unload and load again.
      // (Their reloads past the largest overlap do no kink work to the bit here: the reload case
      // of the kink flags is checked by the 6000-disk comparison, docs/performance.md round 7.)
      if (s == n / 4 || s == n / 2)
        for (std::size_t a = 0; a < p.size(); ++a) {
          p.vx[a] = -p.vx[a];
          p.vy[a] = -p.vy[a];
        }
      contact::pair_forces<R, D, B, E>({&p, &c, &k, dt});
      if constexpr (E)
        for (auto m : kWorkTerms)
          for (std::size_t q = 0; q < c.size(); ++q) (work_sum.*m.first)[q] += (c.work.*m.first)[q];
      for (std::size_t a = 0; a < p.size(); ++a) {
        p.x[a] += p.vx[a] * dt;
        p.y[a] += p.vy[a] * dt;
      }
    }
  }
};

bool same_bits(const std::vector<double>& a, const std::vector<double>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t q = 0; q < a.size(); ++q)
    if (std::bit_cast<std::uint64_t>(a[q]) != std::bit_cast<std::uint64_t>(b[q])) return false;
  return true;
}

// The vectorised pass (constants filled) against the scalar one (constants absent: evaluated
// per pair), bitwise on every force and history array (and, with energy bookkeeping, on every
// work term of the last step); `stale` disks get a new radius after the constants were made, so
// that their pairs go through the scalar fallback of the vectorised path.
template <bool R, bool D, bool B, bool E> void expect_vector_pass_equals_scalar(bool stale) {
  JitteredPacking vec(true), scalar(false);
  if (stale)
    for (std::size_t a = 0; a < vec.p.size(); a += 7) {
      vec.p.r[a] *= 1.01;
      scalar.p.r[a] *= 1.01;
    }
  // 200 steps of 1e-6 s: disks move up to 1e-5 m (a tenth of the overlaps), so contacts load,
  // unload and slide, and some open.
  vec.steps<R, D, B, E>(200, 1e-6);
  scalar.steps<R, D, B, E>(200, 1e-6);
  const auto& a = vec.c;
  const auto& b = scalar.c;
  std::int64_t touching = 0, sliding = 0; // sliding: |F_s| = mu F_n exactly
  for (std::size_t q = 0; q < a.size(); ++q) {
    touching += a.normal_force[q] > 0.0;
    sliding +=
        a.normal_force[q] > 0.0 && std::abs(a.history.shear_force[q]) ==
                                       (a.history.bond_broken[q] ? 0.3 : 0.5) * (a.normal_force[q]);
  }
  EXPECT_GT(touching, 50); // the law is exercised, not skipped
  EXPECT_LT(touching, static_cast<std::int64_t>(a.size()) - 50); // and pairs are apart too
  ASSERT_EQ(a.load.size(), b.load.size());
  EXPECT_EQ(std::memcmp(a.load.data(), b.load.data(), a.load.size() * sizeof(contact::PairLoad)),
            0);
  for (auto m : {&contact::ContactStore::normal_force, &contact::ContactStore::shear_force_total,
                 &contact::ContactStore::moment_total})
    EXPECT_TRUE(same_bits(a.*m, b.*m));
  EXPECT_TRUE(same_bits(a.history.shear_force, b.history.shear_force));
  EXPECT_TRUE(same_bits(a.history.rolling_moment, b.history.rolling_moment));
  EXPECT_TRUE(same_bits(a.history.delta_max, b.history.delta_max));
  // The Coulomb limit acts (seen only without dashpots: they add to the total normal force).
  if constexpr (!D) {
    EXPECT_GT(sliding, 20);
  }
  if constexpr (E) {
    const contact::ContactWork &wa = a.work, &wb = b.work;
    for (const auto& [m, name] : kWorkTerms) {
      EXPECT_TRUE(same_bits(wa.*m, wb.*m)) << name << ", last step";
      EXPECT_TRUE(same_bits(vec.work_sum.*m, scalar.work_sum.*m)) << name << ", every step";
    }
    // Each term is exercised in the last step, not only zero.
    const auto nonzero = [](const std::vector<double>& w) {
      return std::count_if(w.begin(), w.end(), [](double x) { return x != 0.0; });
    };
    EXPECT_GT(nonzero(wa.slip), 10);
    EXPECT_GT(nonzero(wa.hysteresis), 10);
    // Contacts close across a kink of the normal law on some steps (5 or 6 pairs of this
    // packing, by instantiation): the every-step comparison of the kink work is not of zeros
    // only. The bound sits at that count; a change of the packing must keep some closings.
    EXPECT_GE(nonzero(vec.work_sum.kink), 5);
    if constexpr (D) {
      EXPECT_GT(nonzero(wa.fn_damp), 50);
      EXPECT_GT(nonzero(wa.fs_damp), 10);
    }
  }
}

// All 8 effect combinations, with or without the energy bookkeeping.
template <bool E> void expect_every_instantiation_equals_scalar() {
  for (bool stale : {false, true}) {
    SCOPED_TRACE(stale ? "radii changed after the constants" : "constants fit");
    expect_vector_pass_equals_scalar<false, false, false, E>(stale);
    expect_vector_pass_equals_scalar<false, false, true, E>(stale);
    expect_vector_pass_equals_scalar<false, true, false, E>(stale);
    expect_vector_pass_equals_scalar<false, true, true, E>(stale);
    expect_vector_pass_equals_scalar<true, false, false, E>(stale);
    expect_vector_pass_equals_scalar<true, false, true, E>(stale);
    expect_vector_pass_equals_scalar<true, true, false, E>(stale);
    expect_vector_pass_equals_scalar<true, true, true, E>(stale);
  }
}

TEST(PairForces, VectorisedPassIsBitwiseTheScalarLaw) {
  expect_every_instantiation_equals_scalar<false>();
}

TEST(PairForces, VectorisedPassWithEnergyBookkeepingIsBitwiseTheScalarLaw) {
  expect_every_instantiation_equals_scalar<true>();
}

} // namespace
} // namespace mhdem
