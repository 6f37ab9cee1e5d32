#pragma once
#include <string>

#include "mhdem/particles_input.hpp"

namespace mhdem::io {

// CSV with a header line naming the columns x,y,r (metres; optional vx,vy,omega). Bad content is a
// ConfigError "FILE:LINE: column: expected ..., got ...".
InitialParticles read_particle_csv(const std::string& path);

} // namespace mhdem::io
