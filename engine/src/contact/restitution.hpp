#pragma once
// Damping ratio r_n of the normal dashpot from the restitution coefficient e (physics.md §3).

#include "mhdem/scene.hpp"

namespace mhdem::contact {

// Paper Eq. 25 (sign corrected): exact for a linear spring-dashpot whose force may turn tensile.
double damping_ratio_eq25(double restitution);

// Restitution of one normal impact under the full law: hysteretic spring (kn/kun), dashpot with
// ratio r_n, total force clipped at zero. Independent of mass, stiffness and impact speed.
double restitution_of_law(double damping_ratio, double kn_over_kun);

// The r_n for which restitution_of_law gives e (bisection). Hysteresis alone already gives
// sqrt(kn/kun): a larger e is impossible and throws std::invalid_argument.
double damping_ratio_exact(double restitution, double kn_over_kun);

double damping_ratio(const Damping& damping, double kn_over_kun);

} // namespace mhdem::contact
