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

// The unbonded law of the multi-pair tests: the sand's stiffnesses (K_n/K_un = 0.95), sliding,
// rolling resistance and dashpots all active.
contact::ContactParameters packing_law() {
  contact::ContactParameters k;
  k.kn = 6e8;
  k.kun = 6e8 / 0.95;
  k.ks = 4e8;
  k.friction = 0.5;
  k.bond_friction = 0.3;
  k.rolling_beta = 0.5;
  k.damping_ratio = 0.2;
  return k;
}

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
    k = packing_law();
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
      // (Their reloads past the largest overlap do no kink work to the bit here: the reload and
      // opening cases of the kink flags are VectorisedPassGivesTheKinkWorkOf...'s.)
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

// Twelve separate pairs, each driven head-on through a prescribed overlap history that crosses
// every kink of the normal law inside a step (never at a step end): it closes, loads, unloads,
// reloads past its largest overlap and opens while its force is still positive. Pair m starts
// further apart, reloads further and ends further apart than pair m - 1 (not in proportion: the
// kinks, 0, delta_max and delta_0 = 0.05 delta_max, stay where they are), so the twelve lanes
// cross each kink at a different fraction of a step.
struct KinkedPairs {
  static constexpr int kPairs = 12;
  static constexpr double kDt = 1e-6;
  ParticleSet p;
  contact::ContactStore c;
  contact::ContactParameters k;
  explicit KinkedPairs(bool constants) {
    p.resize(2 * kPairs);
    std::vector<std::int32_t> is, js;
    for (int m = 0; m < kPairs; ++m) {
      const int a = 2 * m, b = a + 1;
      p.r[a] = 1e-3 * (1.0 + 0.01 * m);
      p.r[b] = 0.8e-3;
      p.x[a] = 0.02 * m;
      p.x[b] = p.x[a] + p.r[a] + p.r[b] - overlap(m, 0);
      p.set_mass_properties(a, 2650.0, 1.0);
      p.set_mass_properties(b, 2650.0, 1.0);
      is.push_back(a);
      js.push_back(b);
    }
    c.rebuild(is, js, p.size());
    for (std::size_t q = 0; q < c.size(); ++q) c.history.bond_broken[q] = 1;
    k = packing_law(); // delta_0 = 0.05 delta_max: the force is positive down to 5 % of it
    if (constants) contact::prepare_pair_constants(p, c, k);
  }
  // Knots of the overlap [m] at steps 0, 10, 20, 30, 35 (linear between), pair 0 (pair 11):
  // apart at -0.35e-6 (-0.54e-6); closing in step 2 (3) up to delta_max 2e-6; unloading to
  // 1.05e-6; reloading up to 3.05e-6 (3.19e-6), past 2e-6 in step 25 at 0.75 (0.43) of it;
  // opening in step 35 from 0.29e-6 (0.23e-6; delta_0 0.15e-6, 0.16e-6) to -0.4e-6 (-0.51e-6).
  static double overlap(int m, int step) {
    const double at[] = {-0.35e-6 * (1.0 + 0.05 * m), 2e-6, 1.05e-6, (3.05 + 0.013 * m) * 1e-6,
                         -(0.4 + 0.01 * m) * 1e-6};
    static constexpr int knot[] = {0, 10, 20, 30, 35};
    int i = 0;
    while (i < 3 && step > knot[i + 1]) ++i;
    const double t = double(step - knot[i]) / (knot[i + 1] - knot[i]);
    return at[i] + t * (at[i + 1] - at[i]);
  }
  static constexpr int kSteps = 35;
  std::vector<std::vector<double>> kink_by_step; // [step][pair]
  // Each step moves disk b to its next overlap at the velocity that does so (the pass takes the
  // step's overlap increment from the velocities), then evaluates the pass.
  template <bool R, bool D, bool B> void run() {
    c.work.resize(c.size());
    for (int s = 1; s <= kSteps; ++s) {
      for (int m = 0; m < kPairs; ++m) {
        const int b = 2 * m + 1;
        p.vx[b] = -(overlap(m, s) - overlap(m, s - 1)) / kDt;
        p.x[b] += p.vx[b] * kDt;
      }
      contact::pair_forces<R, D, B, true>({&p, &c, &k, kDt});
      kink_by_step.push_back(c.work.kink);
    }
  }
};

template <bool R, bool D, bool B> void expect_every_kink_in_the_vector_pass() {
  KinkedPairs vec(true), scalar(false);
  vec.run<R, D, B>();
  scalar.run<R, D, B>();
  for (int s = 0; s < KinkedPairs::kSteps; ++s)
    EXPECT_TRUE(same_bits(vec.kink_by_step[s], scalar.kink_by_step[s])) << "step " << s + 1;
  // Each kind of kink does work in every pair (the comparison above is not of zeros): the kink
  // work of a step is 0 to the bit unless the step straddles one.
  const auto kink_in = [&](int m, int first, int last) {
    bool any = false;
    for (int s = first; s <= last; ++s) any |= vec.kink_by_step[s - 1][m] != 0.0;
    return any;
  };
  for (int m = 0; m < KinkedPairs::kPairs; ++m) {
    EXPECT_TRUE(kink_in(m, 1, 10)) << "closing, pair " << m;
    EXPECT_FALSE(kink_in(m, 11, 20)) << "unloading, pair " << m;
    EXPECT_TRUE(kink_in(m, 21, 30)) << "reloading past delta_max, pair " << m;
    EXPECT_TRUE(kink_in(m, 31, 35)) << "opening, pair " << m;
  }
}

TEST(PairForces, VectorisedPassGivesTheKinkWorkOfClosingReloadingAndOpening) {
  expect_every_kink_in_the_vector_pass<false, false, false>();
  expect_every_kink_in_the_vector_pass<false, true, true>();
  expect_every_kink_in_the_vector_pass<true, false, true>();
  expect_every_kink_in_the_vector_pass<true, true, false>();
}

TEST(PairForces, VectorisedPassIsBitwiseTheScalarLaw) {
  expect_every_instantiation_equals_scalar<false>();
}

TEST(PairForces, VectorisedPassWithEnergyBookkeepingIsBitwiseTheScalarLaw) {
  expect_every_instantiation_equals_scalar<true>();
}

TEST(PairForces, UnevenThreadSharesTileTheRange) {
  using contact::thread_share;
  // The shares of the pairs when the last thread also runs the fluid's solve: contiguous, in
  // thread order, covering [begin, end) once; the last one holds its fraction to a pair (the
  // rounding of fraction x count), the others split the rest evenly (to a pair).
  for (const std::int64_t threads : {2, 3, 5})
    for (const double last : {0.0, 0.05, 0.2, 1.0 / threads})
      for (const std::int64_t count : {0, 1, 7, 1000, 17681}) {
        const std::int64_t begin = 40, end = begin + count;
        std::int64_t next = begin;
        for (std::int64_t t = 0; t < threads; ++t) {
          const auto [b, e] = thread_share(begin, end, t, threads, last);
          ASSERT_EQ(b, next) << threads << " " << last << " " << count;
          ASSERT_LE(b, e);
          next = e;
          const double expected = t == threads - 1
                                      ? last * count
                                      : (1.0 - last) * count / static_cast<double>(threads - 1);
          EXPECT_NEAR(static_cast<double>(e - b), expected, 1.0) << t;
        }
        EXPECT_EQ(next, end);
      }
  // A negative fraction: the equal shares.
  for (std::int64_t t = 0; t < 3; ++t)
    EXPECT_EQ(thread_share(10, 110, t, 3, -1.0), thread_share(10, 110, t, 3));
}

} // namespace
} // namespace mhdem
