#pragma once
#include <string>

#include "mhdem/particles_input.hpp"
#include "mhdem/scene.hpp"

namespace mhdem {

// "" when every disk has a finite centre, a positive radius, lies inside the walls and no two
// disks share a centre; otherwise the first problem as "expected ..., got ...".
std::string check_particles(const InitialParticles& particles, const Box& box);

} // namespace mhdem
