#pragma once
#include <random>
#include <string>
#include <vector>

#include "mhdem/particles_input.hpp"
#include "mhdem/scene.hpp"

namespace mhdem {

// Random sequential placement without overlap of source.count disks inside the box, diameters
// uniform by number on [d_min, d_max], largest first. Reproducible from the seed on any machine.
// Throws std::runtime_error when the disks cannot be placed.
InitialParticles generate_particles(const ParticleSource& source, const Box& box,
                                    std::uint64_t seed);

// The same placement for given radii (placed in the order given) inside box.
InitialParticles place_disks(const std::vector<double>& radii, const Box& box,
                             std::mt19937_64& rng);

// Uniform on [0, 1) from the top 53 bits: the same sequence with every standard library.
inline double unit_uniform(std::mt19937_64& rng) {
  return static_cast<double>(rng() >> 11) * 0x1.0p-53;
}

} // namespace mhdem
