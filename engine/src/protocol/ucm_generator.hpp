#pragma once
// Multi-layer with undercompaction (UCM, Jiang, Konrad & Leroueil 2003; physics.md §5.2).

#include <cstdint>
#include <functional>
#include <vector>

#include "mhdem/scene.hpp"
#include "sim/simulation.hpp"

namespace mhdem::protocol {

struct UcmReport {
  double void_ratio = 0.0; // planar void ratio of the whole specimen
  // Of N_L equal-height horizontal strips of the interior (one mean diameter from the bottom and
  // top walls left out: the wall effect), bottom first.
  std::vector<double> layer_void_ratio;
  std::int64_t steps = 0;
};

// Called during the generation every kUcmProgressEvery steps of each layer's compaction: the
// stage's steps so far and the share of the work done (in [0, 1]: each layer's compaction by its
// wall travel, weighted by the disks in the stack, whose count sets the cost of a step). For the
// run's progress line: the paper specimen's generation takes minutes.
using UcmProgress = std::function<void(std::int64_t steps, double fraction)>;
inline constexpr std::int64_t kUcmProgressEvery = 1000;

// Replaces sim's disks (their radii are kept, in a seeded random layer order) by a UCM specimen
// of width W = sqrt(A_s (1 + e_t) / aspect) and height aspect * W, and its walls by that box.
UcmReport generate_ucm(const Scene& scene, const Stage& stage, Simulation& sim,
                       const UcmProgress& progress = {});

// Solid area of the disks inside the horizontal band y_low <= y < y_high (exact circle segments).
double solid_area_in_band(const ParticleSet& particles, double y_low, double y_high);

} // namespace mhdem::protocol
