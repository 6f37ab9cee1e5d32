// The bond force pass over many bonds (split per thread and in chunks, each through two vector
// loops: mh_bond_law.hpp) gives every bond exactly what the same pass gives that bond alone, on
// one thread and on two: no bond of a chunk or thread boundary is skipped, counted twice or read
// from another bond's lane.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <vector>

#include <omp.h>

#include "contact/mh_bond_law.hpp"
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
    bonds.index(p.size());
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

// Every column the pass writes, bond `q` of `all` against bond 0 of `alone`.
void expect_same_bond(const BondStore& all, std::size_t q, const BondStore& alone) {
  for (auto m :
       {&BondStore::normal_displacement, &BondStore::shear_force, &BondStore::moment,
        &BondStore::normal_force, &BondStore::normal_strain_rate, &BondStore::shear_strain_rate,
        &BondStore::fn_damp, &BondStore::fs_damp, &BondStore::m_damp})
    ASSERT_TRUE(same_bits((all.*m)[q], (alone.*m)[0])) << "bond " << q;
  ASSERT_TRUE(same_bits(all.load[q], alone.load[0])) << "bond " << q;
  ASSERT_EQ(all.broke[q], alone.broke[0]) << "bond " << q;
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

} // namespace
} // namespace mhdem::contact
