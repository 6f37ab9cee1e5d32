#pragma once
#include <string>

#include "mhdem/particles_input.hpp"
#include "mhdem/scene.hpp"

namespace mhdem {

// Random sequential placement without overlap of source.count disks inside the box, diameters
// uniform by number on [d_min, d_max], largest first. Reproducible from the seed on any machine.
// Throws std::runtime_error when the disks cannot be placed.
InitialParticles generate_particles(const ParticleSource& source, const Box& box,
                                    std::uint64_t seed);

} // namespace mhdem
