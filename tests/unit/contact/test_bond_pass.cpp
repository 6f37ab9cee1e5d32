// The bond force pass over many bonds (split per thread and in chunks, each through two vector
// loops: mh_bond_law.hpp) gives every bond exactly what the same pass gives that bond alone, on
// one thread and on two: no bond of a chunk or thread boundary is skipped, counted twice or read
// from another bond's lane. And the engine's bonded pair pass (bonded_pair_forces.hpp: both parts
// of a bonded contact in one loop) gives every pair and every bond exactly what the unbonded pair
// pass and this bond pass give them.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <vector>

#include <omp.h>

#include "contact/bonded_pair_forces.hpp"
#include "contact/mh_bond_law.hpp"
#include "contact/pair_forces.hpp"
#include "material/bond_geometry.hpp"
#include "material/mh_modulus.hpp"
#include "support/uniform_sequence.hpp"

namespace mhdem::contact {
namespace {

constexpr double kSigmaW = 10.0e6;
constexpr double kDt = 1.0e-7;
// More than four chunks (kBondChunk) in all and two per thread on two threads, with a remainder
// that is not a multiple of any vector width.
constexpr int kBonds = 4 * static_cast<int>(kBondChunk) + 77;

struct BondSpec {
  std::int32_t a, b;
  BondConstants constants;
  double normal_displacement, shear_force, moment; // a loaded spring state
};

// Disks in pairs far apart from each other, each pair bonded, with random gaps (overlapping and
// apart: the bond carries the dashpots only while apart), velocities, spins and spring states
// spread from far inside the strength envelope to beyond it (so that some bonds break).
struct Scene {
  ParticleSet p;
  std::vector<BondSpec> specs;
  ContactParameters params;
  BondStrengthLaw law;

  Scene() {
    law.mh.linear_strength.q_ref = 1.5e7;
    law.mh.rate.sign_fix = true;
    law.mh.rate.min_rate = 1.0;
    params.kn = 6e8;
    params.ks = 4e8;
    params.rolling_beta = 0.5;
    params.damping_ratio = 0.1;
    p.resize(2 * kBonds);
    test::UniformSequence uniform(987654321);
    for (int k = 0; k < kBonds; ++k) {
      const double r = 3.0e-3 + 1.5e-3 * uniform();
      const double gap = (uniform() - 0.5) * 2e-5;
      const double angle = 6.283185307179586 * uniform();
      const auto a = static_cast<std::int32_t>(2 * k), b = static_cast<std::int32_t>(2 * k + 1);
      p.r[a] = r;
      p.r[b] = r * (0.8 + 0.4 * uniform());
      p.x[a] = 0.1 * k;
      p.y[a] = 0.0;
      p.x[b] = p.x[a] + (r + p.r[b] + gap) * std::cos(angle);
      p.y[b] = p.y[a] + (r + p.r[b] + gap) * std::sin(angle);
      for (std::int32_t m : {a, b}) {
        p.id[m] = m;
        p.set_mass_properties(m, 2650.0, 1.0);
        p.vx[m] = (uniform() - 0.5) * 0.1;
        p.vy[m] = (uniform() - 0.5) * 0.1;
        p.omega[m] = (uniform() - 0.5) * 10.0;
      }
      const material::BondGeometry g = material::bond_geometry(r, 0.3 + uniform(), 1e-5);
      const material::BondStiffness st =
          material::bond_stiffness(g, material::young_modulus(kSigmaW, law.mh), 1.0);
      const BondConstants c = bond_constants(g, st, RollingLengthFactor::bond_width);
      // Spring states up to 3x the strength at the reference rate: some far inside, some
      // beyond (those break this step).
      const double load = 3.0 * uniform() * uniform();
      const double fn_scale = load * 1.5e7 * g.width;
      specs.push_back({a, b, c, (uniform() - 0.5) * 2.0 * fn_scale / c.kn,
                       (uniform() - 0.5) * fn_scale, (uniform() - 0.5) * fn_scale * g.width});
    }
  }

  BondStore store(std::size_t first, std::size_t count) const {
    BondStore bonds;
    for (std::size_t k = first; k < first + count; ++k) {
      bonds.add(specs[k].a, specs[k].b, specs[k].constants);
      const std::size_t q = bonds.size() - 1;
      bonds.normal_displacement[q] = specs[k].normal_displacement;
      bonds.shear_force[q] = specs[k].shear_force;
      bonds.moment[q] = specs[k].moment;
    }
    prepare_bond_dashpots(p, bonds, params);
    for (auto* v : {&bonds.fn_damp, &bonds.fs_damp, &bonds.m_damp}) v->resize(bonds.size());
    return bonds;
  }

  void pass(BondStore& bonds, int threads, bool grid, const std::vector<double>& pressure) const {
    const BondForceArgs args{&p, &bonds, &law, kSigmaW, grid ? pressure.data() : nullptr, kDt};
#pragma omp parallel num_threads(threads)
    bond_forces<true, true>(args);
  }
};

template <class T> bool same_bits(const T& a, const T& b) {
  return std::memcmp(&a, &b, sizeof(T)) == 0;
}

// Every state column the passes write (all but the load), bond `q` of `a` against bond `r` of `b`.
void expect_same_bond_state(const BondStore& a, std::size_t q, const BondStore& b, std::size_t r) {
  for (auto m :
       {&BondStore::normal_displacement, &BondStore::shear_force, &BondStore::moment,
        &BondStore::normal_force, &BondStore::normal_strain_rate, &BondStore::shear_strain_rate,
        &BondStore::fn_damp, &BondStore::fs_damp, &BondStore::m_damp})
    ASSERT_TRUE(same_bits((a.*m)[q], (b.*m)[r])) << "bond " << q;
  ASSERT_EQ(a.broke[q], b.broke[r]) << "bond " << q;
}

// Every column the pass writes, bond `q` of `all` against bond 0 of `alone`.
void expect_same_bond(const BondStore& all, std::size_t q, const BondStore& alone) {
  expect_same_bond_state(all, q, alone, 0);
  ASSERT_TRUE(same_bits(all.load[q], alone.load[0])) << "bond " << q;
}

void check(bool grid) {
  const Scene scene;
  std::vector<double> pressure(kBonds);
  for (int k = 0; k < kBonds; ++k) pressure[k] = kSigmaW * (0.5 + (k % 7) / 7.0);
  int broken = 0;
  for (int threads : {1, 2}) {
    BondStore all = scene.store(0, kBonds);
    scene.pass(all, threads, grid, pressure);
    broken = 0;
    for (std::size_t q = 0; q < all.size(); ++q) {
      BondStore alone = scene.store(q, 1);
      scene.pass(alone, 1, grid, {pressure[q]});
      expect_same_bond(all, q, alone);
      broken += all.broke[q] != BondBreak::intact;
    }
  }
  // The scene reaches both sides of the strength envelope: some bonds break, most do not.
  EXPECT_GT(broken, kBonds / 20);
  EXPECT_LT(broken, kBonds / 2);
}

TEST(BondPass, EveryBondIsWhatThePassGivesItAloneLumped) {
  check(false);
}

TEST(BondPass, EveryBondIsWhatThePassGivesItAloneGrid) {
  check(true);
}

// The scene's disk pairs all in the pair list, two in three bonded; each pair's particle part
// with a spring history (sliding and sticking, loading and unloading).
struct PairedScene {
  Scene scene;
  std::vector<std::int32_t> pair_i, pair_j; // every disk pair, in (i, j) order
  std::vector<std::size_t> bonded;          // the scene's bonds in the pair list
  std::vector<double> shear, rolling, delta_max, pressure;
  std::vector<std::int32_t> bond_broken;

  PairedScene() {
    scene.params.kun = scene.params.kn / 0.95;
    scene.params.friction = 0.5;
    scene.params.bond_friction = 0.3;
    test::UniformSequence uniform(24681357);
    for (int k = 0; k < kBonds; ++k) {
      pair_i.push_back(scene.specs[k].a);
      pair_j.push_back(scene.specs[k].b);
      if (k % 3 != 2) bonded.push_back(static_cast<std::size_t>(k));
      shear.push_back((uniform() - 0.5) * 6e3);
      rolling.push_back((uniform() - 0.5) * 10.0);
      delta_max.push_back(uniform() * 1e-5);
      bond_broken.push_back(k % 3 == 2 && k % 2 == 0); // some unbonded pairs slide with mu^b
      pressure.push_back(kSigmaW * (0.5 + (k % 7) / 7.0));
    }
  }

  BondStore bonds() const {
    BondStore b;
    for (std::size_t k : bonded) {
      const BondStore one = scene.store(k, 1);
      b.add(one.i[0], one.j[0], scene.specs[k].constants);
      b.normal_displacement.back() = one.normal_displacement[0];
      b.shear_force.back() = one.shear_force[0];
      b.moment.back() = one.moment[0];
    }
    prepare_bond_dashpots(scene.p, b, scene.params);
    for (auto* v : {&b.fn_damp, &b.fs_damp, &b.m_damp}) v->resize(b.size());
    return b;
  }
  std::vector<double> bond_pressure() const {
    std::vector<double> out;
    for (std::size_t k : bonded) out.push_back(pressure[k]);
    return out;
  }

  // The pair list (bonded pairs first when `with` is given), each pair's history set.
  ContactStore pairs(const ParticleSet& p, const BondStore* with) const {
    ContactStore c;
    c.rebuild(pair_i, pair_j, p.size(), with ? with->i : std::vector<std::int32_t>{},
              with ? with->j : std::vector<std::int32_t>{});
    for (std::size_t k = 0; k < pair_i.size(); ++k) {
      const auto q = static_cast<std::size_t>(c.find(pair_i[k], pair_j[k]));
      c.history.shear_force[q] = shear[k];
      c.history.rolling_moment[q] = rolling[k];
      c.history.delta_max[q] = delta_max[k];
      c.history.bond_broken[q] = bond_broken[k];
    }
    prepare_pair_constants(p, c, scene.params);
    c.work.resize(c.size());
    return c;
  }
};

enum class Constants { fresh, stale, none };

// Pair q's particle part in `a` against pair r's in `b`, every column the pair passes write.
void expect_same_pair(const ContactStore& a, std::size_t q, const ContactStore& b, std::size_t r) {
  for (auto m : {&PairHistory::shear_force, &PairHistory::rolling_moment, &PairHistory::delta_max})
    ASSERT_TRUE(same_bits((a.history.*m)[q], (b.history.*m)[r])) << "pair " << q;
  for (auto m :
       {&ContactStore::normal_force, &ContactStore::shear_force_total, &ContactStore::moment_total})
    ASSERT_TRUE(same_bits((a.*m)[q], (b.*m)[r])) << "pair " << q;
  for (auto m : {&ContactWork::fn_damp, &ContactWork::fs_damp, &ContactWork::m_damp,
                 &ContactWork::slip, &ContactWork::hysteresis, &ContactWork::kink})
    ASSERT_TRUE(same_bits((a.work.*m)[q], (b.work.*m)[r])) << "pair " << q;
}

template <bool Energy> void check_bonded_pairs(bool grid, Constants constants) {
  const PairedScene s;
  ParticleSet p = s.scene.p;
  const ContactParameters& k = s.scene.params;
  const std::vector<double> pressure = s.bond_pressure();
  // The references: the unbonded pass over every pair, the bond pass alone over every bond.
  ContactStore pairs_alone = s.pairs(p, nullptr);
  BondStore bonds_alone = s.bonds();
  if (constants == Constants::stale) // radii changed since the constants were made
    for (std::size_t m = 0; m < p.size(); m += 5) p.r[m] *= 1.0 + 1e-12;
  if (constants == Constants::none) pairs_alone.constants.clear();
  const BondForceArgs alone_args{
      &p, &bonds_alone, &s.scene.law, kSigmaW, grid ? pressure.data() : nullptr, kDt};
#pragma omp parallel num_threads(1)
  {
    pair_forces<true, true, true, Energy>({&p, &pairs_alone, &k, kDt});
    bond_forces<true, Energy>(alone_args);
  }
  int broken = 0, stale = 0;
  // Equal shares on 1 and 2 threads; then as Simulation::compute_forces runs the passes beside
  // the fluid's pressure solve: the last thread with a small share (and with none), no barrier
  // between or after the passes but the caller's.
  struct Team {
    int threads;
    double last_share;
  };
  for (const Team team : {Team{1, -1.0}, Team{2, -1.0}, Team{2, 0.13}, Team{3, 0.0}}) {
    const int threads = team.threads;
    const ParticleSet& p0 = s.scene.p;
    BondStore bonds = s.bonds();
    ContactStore pairs = s.pairs(p0, &bonds);
    ASSERT_EQ(pairs.bonded_count, bonds.size());
    if (constants == Constants::none) pairs.constants.clear();
    PairForceArgs args{&p, &pairs, &k, kDt};
    const bool beside = team.last_share >= 0.0;
    args.last_thread_share = team.last_share;
    args.barrier_after_unbonded = args.barrier_after_bonded = !beside;
    const BondForceArgs bond_args{
        &p, &bonds, &s.scene.law, kSigmaW, grid ? pressure.data() : nullptr, kDt};
#pragma omp parallel num_threads(threads)
    {
      pair_forces<true, true, true, Energy>(args);
      bonded_pair_forces<true, true, Energy>(args, bond_args);
      if (beside) {
#pragma omp barrier
      }
    }
    broken = stale = 0;
    for (std::size_t m = 0; m < s.pair_i.size(); ++m) {
      const auto q = static_cast<std::size_t>(pairs.find(s.pair_i[m], s.pair_j[m]));
      const auto r = static_cast<std::size_t>(pairs_alone.find(s.pair_i[m], s.pair_j[m]));
      expect_same_pair(pairs, q, pairs_alone, r);
      // counted in the bonded run only: the claim below is about the bonded pass's scalar path
      stale += constants == Constants::stale && q < pairs.bonded_count &&
               pairs.needs_scalar_pass[q] == ContactStore::kStaleConstants;
      PairLoad expected = pairs_alone.load[r];
      if (q < pairs.bonded_count) {
        expect_same_bond_state(bonds, q, bonds_alone, q);
        const bool intact = bonds_alone.broke[q] == BondBreak::intact;
        broken += !intact;
        const PairLoad& b = bonds_alone.load[q];
        if (intact) // the bond part added to the particle part, field by field
          expected = {expected.fx + b.fx,
                      expected.fy + b.fy,
                      {expected.torque[0] + b.torque[0], expected.torque[1] + b.torque[1]}};
      }
      ASSERT_TRUE(same_bits(pairs.load[q], expected)) << "pair " << q << ", " << threads;
    }
  }
  // Bonds break in the scene (the broken ones leave the particle part alone in the load), and
  // the stale-constant case reaches the scalar law in the bonded pass.
  EXPECT_GT(broken, static_cast<int>(s.bonded.size()) / 20);
  if (constants == Constants::stale) {
    EXPECT_GT(stale, 10);
  }
}

TEST(BondedPairPass, EachPartIsWhatItsOwnPassGivesLumped) {
  check_bonded_pairs<false>(false, Constants::fresh);
}
TEST(BondedPairPass, EachPartIsWhatItsOwnPassGivesGridWithEnergy) {
  check_bonded_pairs<true>(true, Constants::fresh);
}
TEST(BondedPairPass, EachPartIsWhatItsOwnPassGivesWithStaleConstants) {
  check_bonded_pairs<true>(false, Constants::stale);
}
TEST(BondedPairPass, EachPartIsWhatItsOwnPassGivesWithoutConstants) {
  check_bonded_pairs<false>(false, Constants::none);
}

} // namespace
} // namespace mhdem::contact
