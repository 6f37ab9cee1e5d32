#pragma once
// Reading mhdem result files back (snapshots as initial particles, series, snapshots).

#include <string>
#include <vector>

#include "mhdem/particles_input.hpp"
#include "mhdem/results.hpp"

namespace mhdem::io {

int snapshot_count(const std::string& path);
// index -1 = last. Missing file / snapshot / dataset: ConfigError naming file and HDF5 path.
Snapshot read_snapshot(const std::string& path, int index);
InitialParticles read_snapshot_particles(const std::string& path, int index);
std::vector<double> read_series(const std::string& path, const std::string& name);
std::string read_config_text(const std::string& path);

} // namespace mhdem::io
