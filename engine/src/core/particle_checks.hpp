#pragma once
#include <string>

#include "mhdem/particles_input.hpp"
#include "mhdem/scene.hpp"

namespace mhdem {

// "" when every disk has a finite centre, a positive radius, lies inside the walls (pressing
// into a wall by less than 5 % of its radius) and no two
// disks share a centre; otherwise the first problem as "expected ..., got ...".
std::string check_particles(const InitialParticles& particles, const Box& box);

} // namespace mhdem
