#pragma once
// What a run produces, independent of the file format. io::Hdf5Writer implements ResultSink.

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "mhdem/scene.hpp"

namespace mhdem {

struct SeriesChannel {
  std::string name; // dataset name under /series
  std::string unit; // SI unit, "1" for dimensionless
  std::string description;
};

struct TableColumn {
  std::string name;
  std::string unit;
  std::string description;
  std::vector<double> values;
};

struct ParticleSnapshot {
  std::vector<std::int64_t> id;
  std::vector<double> x, y, r, vx, vy, omega, fx, fy, torque; // SI
};

struct ContactSnapshot {
  std::vector<std::int64_t> i, j;     // particle ids; j = -1 - wall id for disk-wall contacts
  std::vector<double> fn, fs, moment; // normal (compression +), shear, rolling moment
  std::vector<double> overlap;        // [m]
  std::vector<double> nx, ny;         // unit normal from i to j
};

struct WallSnapshot {
  std::array<double, kWallCount> position{}; // x of left/right, y of bottom/top [m]
  std::array<double, kWallCount> velocity{}; // [m/s]
  std::array<double, kWallCount>
      force{}; // normal force the disks exert on the wall [N], + = pushing outward
};

struct Snapshot {
  std::string label; // e.g. "start", "end:compress", "step"
  std::string stage;
  double time = 0.0;
  std::int64_t step = 0;
  ParticleSnapshot particles;
  ContactSnapshot contacts;
  WallSnapshot walls;
};

struct Provenance {
  std::string code_version; // git describe
  std::uint64_t seed = 0;
  int threads = 1;
  std::string start_time; // ISO 8601 UTC
  std::string host;
  std::string scene_file;
  std::string command_line;
};

class ResultSink {
public:
  virtual ~ResultSink() = default;
  virtual void begin(const std::string& resolved_config, const Provenance& provenance,
                     const std::vector<SeriesChannel>& channels) = 0;
  virtual void append_series(const std::vector<double>& row) = 0; // one value per channel
  virtual void write_snapshot(const Snapshot& snapshot) = 0;
  // Named values of the whole run (the /summary group), e.g. steps per stage.
  virtual void set_summary(const std::string& key, double value) = 0;
  // A table of equal-length columns under /<name>, e.g. /cycles (one row per loading cycle).
  virtual void write_table(const std::string& name, const std::vector<TableColumn>& columns) = 0;
  virtual void finish() = 0; // flush, close and make the result visible (rename from .partial)
};

} // namespace mhdem
