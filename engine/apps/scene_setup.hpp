#pragma once
// Everything between a scene file and a ready Simulation: load and validate the YAML, obtain the
// disks (generated, CSV or snapshot), check them against the walls, resolve derived defaults.

#include <memory>
#include <string>
#include <vector>

#include "io/scene_yaml.hpp"
#include "mhdem/particles_input.hpp"
#include "sim/simulation.hpp"

namespace mhdem::app {

struct PreparedRun {
  io::LoadedScene loaded;
  InitialParticles particles;
  std::string resolved_yaml; // complete config incl. derived values (skin, time step)
  // The same without the checkpoint interval (results do not depend on it): what a checkpoint
  // must have been written under to be resumed by this run.
  std::string resume_config;
  std::unique_ptr<Simulation> simulation;
};

// Throws ConfigError (exit 2) for any bad input.
PreparedRun prepare_run(const std::string& scene_path, const std::vector<std::string>& overrides);

} // namespace mhdem::app
