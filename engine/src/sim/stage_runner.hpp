#pragma once
// Runs a scene's stages in order on a Simulation, recording series and snapshots to a sink.

#include "mhdem/results.hpp"
#include "mhdem/scene.hpp"
#include "sim/progress.hpp"
#include "sim/simulation.hpp"

namespace mhdem {

// The /series channels every run records (names, units), in row order.
std::vector<SeriesChannel> series_channels();

// Runs every stage; throws RunError when a stage exhausts its step budget or the state becomes
// non-finite. The sink must already have had begin() called.
void run_stages(const Scene& scene, Simulation& sim, ResultSink& sink, Progress& progress);

} // namespace mhdem
