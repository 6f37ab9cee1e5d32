#include <gtest/gtest.h>

#include "core/cell_grid.hpp"
#include "core/particle_checks.hpp"
#include "core/particle_generator.hpp"

namespace mhdem {
namespace {

ParticleSource source(int n) {
  ParticleSource s;
  s.count = n;
  s.d_min = 6e-3;
  s.d_max = 9e-3;
  return s;
}

TEST(ParticleGenerator, PlacesAllDisksInsideWithoutOverlap) {
  const Box box{0.0, 0.2, 0.0, 0.4};
  const InitialParticles p = generate_particles(source(800), box, 3);
  ASSERT_EQ(p.size(), 800u);
  EXPECT_EQ(check_particles(p, box), "");
  ParticleSet set;
  set.resize(p.size());
  set.x = p.x;
  set.y = p.y;
  set.r = p.r;
  const NeighbourPairs touching = find_neighbour_pairs_brute_force(set, 0.0);
  EXPECT_TRUE(touching.i.empty()); // gap < 0 for no pair
  for (double r : p.r) {
    EXPECT_GE(r, 3e-3);
    EXPECT_LE(r, 4.5e-3);
  }
}

TEST(ParticleGenerator, ReproducibleFromSeed) {
  const Box box{0.0, 0.2, 0.0, 0.4};
  const InitialParticles a = generate_particles(source(300), box, 11);
  const InitialParticles b = generate_particles(source(300), box, 11);
  const InitialParticles c = generate_particles(source(300), box, 12);
  EXPECT_EQ(a.x, b.x);
  EXPECT_EQ(a.r, b.r);
  EXPECT_NE(a.x, c.x);
}

TEST(ParticleGenerator, FailsLoudlyWhenDisksDoNotFit) {
  const Box box{0.0, 0.05, 0.0, 0.05};
  EXPECT_THROW(generate_particles(source(200), box, 1), std::runtime_error);
}

TEST(ParticleChecks, ReportsDiskOutsideAndCoincidentDisks) {
  const Box box{0.0, 1.0, 0.0, 1.0};
  InitialParticles p;
  p.x = {0.5, 0.95};
  p.y = {0.5, 0.5};
  p.r = {0.1, 0.1};
  EXPECT_NE(check_particles(p, box).find("inside the walls"), std::string::npos);
  p.x[1] = 0.5;
  EXPECT_NE(check_particles(p, box).find("distinct disk centres"), std::string::npos);
}

} // namespace
} // namespace mhdem
