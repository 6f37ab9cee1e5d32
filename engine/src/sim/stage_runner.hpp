#pragma once
// Runs a scene's stages in order on a Simulation, recording series and snapshots to a sink.

#include <functional>
#include <string>

#include "mhdem/results.hpp"
#include "mhdem/scene.hpp"
#include "sim/progress.hpp"
#include "sim/simulation.hpp"

namespace mhdem {

// The /series channels a run of `scene` records (names, units), in row order: those of every
// run, then the channels of the recorders in scene.outputs.record.
std::vector<SeriesChannel> series_channels(const Scene& scene);

struct RunStats {
  std::int64_t recorder_invocations = 0; // calls into the outputs.record recorders
};

// Checkpoints (docs/output-schema.md "Checkpoints and --resume"). Every `every` steps (by the
// run's step count, inside a stepping stage, after the step's recording and unless the stage ends
// at that step) `write` receives the complete state of the run (simulation and stage runner) as
// bytes. `resume` (when not null) is such a state: the run continues from it, bit for bit as if
// it had never stopped; the sink must then already hold the output recorded up to it. Taking
// checkpoints changes nothing in the run itself.
struct CheckpointControl {
  std::int64_t every = 0; // steps; 0 = none
  std::function<void(const std::string& state)> write;
  const std::string* resume = nullptr;
};

// Runs every stage; throws RunError when a stage exhausts its step budget or the state becomes
// non-finite. The sink must already have had begin() called with series_channels(scene).
RunStats run_stages(const Scene& scene, Simulation& sim, ResultSink& sink, Progress& progress,
                    const CheckpointControl& checkpoints = {});

} // namespace mhdem
