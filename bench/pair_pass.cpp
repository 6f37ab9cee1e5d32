// The unbonded pair pass and the gather alone, on a jittered lattice of disks, without the rest of
// the step: what a pair costs when the pass's arrays sit in the cache and when they come from
// memory (docs/performance.md round 14). Run by `scripts/bench --case pair_pass`; one line per
// case:
//   name=... threads=1 particles=P pairs=Q ns_per_pair=T gather_ns_per_pair=G
//   particle_steps_per_s=R wall_s=S
// Cases: lattice6000 (the pair arrays, ~4.5 MB, in the L3 cache), lattice600000 (~460 MB, from
// memory) and replicated600000 (lattice6000's pairs 100 times over: the pair arrays of
// lattice600000's size, the particle arrays of lattice6000's, so that the particles' gathers
// are in the cache and the pair arrays are not). Times are the fastest of `reps` passes (the
// machine is shared: the fastest is the least disturbed). particle_steps_per_s counts each copy
// of the replicated case as disks of their own (disks x copies per pass and gather).
#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>
#include <vector>

#include <omp.h>

#include "contact/pair_forces.hpp"
#include "sim/scene_contact_parameters.hpp"

namespace {

using mhdem::ParticleSet;
using namespace mhdem::contact;

struct Lattice {
  ParticleSet particles;
  ContactStore pairs;
  ContactParameters law;
};

// The materials and effects of bench/scenes/dense.yaml (the scene defaults' sand, rolling
// resistance and dashpots), whose pass this bench times.
mhdem::Scene dense_scene_law() {
  mhdem::Scene s;
  s.effects.rolling_resistance = true;
  s.effects.viscous_damping = true;
  return s;
}

// nx x ny disks of radius 1 mm +- 5 % at a 2 mm pitch, jittered by 0.05 mm: each overlaps about
// half of its right, upper and diagonal neighbours; small random velocities and spins. Its pairs
// `copies` times over.
Lattice make_lattice(int nx, int ny, int copies) {
  Lattice l;
  ParticleSet& p = l.particles;
  p.resize(static_cast<std::size_t>(nx) * ny);
  std::mt19937_64 rng(20261225);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const double pitch = 2e-3;
  for (std::size_t a = 0; a < p.size(); ++a) {
    p.r[a] = 1e-3 * (1.0 + 0.05 * u(rng));
    p.x[a] = pitch * static_cast<double>(a % nx) + 5e-5 * u(rng);
    p.y[a] = pitch * static_cast<double>(a / nx) + 5e-5 * u(rng);
    p.vx[a] = 0.01 * u(rng);
    p.vy[a] = 0.01 * u(rng);
    p.omega[a] = 10.0 * u(rng);
    p.set_mass_properties(a, mhdem::ParticleMaterial{}.density, 1.0);
  }
  std::vector<std::int32_t> is, js;
  for (int copy = 0; copy < copies; ++copy)
    for (int a = 0; a < nx * ny; ++a) {
      const int x = a % nx, y = a / nx;
      const auto add = [&](int b) {
        is.push_back(a);
        js.push_back(b);
      };
      if (x + 1 < nx) add(a + 1);
      if (y + 1 < ny) add(a + nx);
      if (x + 1 < nx && y + 1 < ny) add(a + nx + 1);
    }
  l.pairs.rebuild(is, js, p.size());
  l.law = mhdem::scene_contact_parameters(dense_scene_law());
  prepare_pair_constants(p, l.pairs, l.law);
  return l;
}

void run_case(const std::string& name, int nx, int ny, int copies, int reps) {
  Lattice l = make_lattice(nx, ny, copies);
  const PairForceArgs args{&l.particles, &l.pairs, &l.law, 1e-7};
  double best_pass = 1e300, best_gather = 1e300;
  const auto wall_start = std::chrono::steady_clock::now();
  for (int rep = 0; rep < reps; ++rep) {
    double t0 = 0.0, t1 = 0.0, t2 = 0.0;
#pragma omp parallel num_threads(1)
    {
      t0 = omp_get_wtime();
      pair_forces<true, true, false, false>(args);
      t1 = omp_get_wtime();
      gather_forces(l.particles, l.pairs);
      t2 = omp_get_wtime();
    }
    best_pass = std::min(best_pass, t1 - t0);
    best_gather = std::min(best_gather, t2 - t1);
  }
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  const double pairs = static_cast<double>(l.pairs.size());
  const double disks = static_cast<double>(l.particles.size());
  std::printf("name=%s threads=1 particles=%.0f pairs=%.0f ns_per_pair=%.2f "
              "gather_ns_per_pair=%.2f particle_steps_per_s=%.3e wall_s=%.3f\n",
              name.c_str(), disks, pairs, 1e9 * best_pass / pairs, 1e9 * best_gather / pairs,
              disks * copies / (best_pass + best_gather), wall);
}

} // namespace

int main(int argc, char** argv) {
  const int reps = argc > 1 ? std::atoi(argv[1]) : 30;
  if (reps < 1) {
    std::fprintf(stderr, "usage: mhdem_pair_pass_bench [REPS >= 1]\n");
    return 2;
  }
  run_case("lattice6000", 100, 60, 1, 20 * reps);
  run_case("lattice600000", 1000, 600, 1, reps);
  run_case("replicated600000", 100, 60, 100, reps);
  return 0;
}
