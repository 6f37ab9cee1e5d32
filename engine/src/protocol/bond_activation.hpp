#pragma once
// The activate_bonds stage (physics.md §5.3–5.4): every disk pair with gap <= g_max gets an MH
// bond; one width ratio beta^b for all bonds is solved from Eq. 28 for the target S_MH.

#include <cstdint>
#include <string>

#include "mhdem/scene.hpp"
#include "sim/simulation.hpp"

namespace mhdem::protocol {

struct BondActivationReport {
  std::int64_t bonds = 0;
  double width_ratio = 0.0; // beta^b
  bool clamped = false;     // the target S_MH needed beta^b > max_width_ratio
  double target_saturation = 0.0;
  double achieved_saturation = 0.0;   // Eq. 28 recomputed with the bonds made
  double mean_width = 0.0;            // B [m]
  double mean_thickness = 0.0;        // t [m]
  double mean_normal_stiffness = 0.0; // K_n^b [N/m]
  double young_modulus = 0.0;         // E of the MH at activation [Pa]
};

// Throws RunError when no pair qualifies or the target cannot be met (see the message).
BondActivationReport activate_bonds(const Scene& scene, const Stage& stage, Simulation& sim);

} // namespace mhdem::protocol
