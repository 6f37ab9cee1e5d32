#pragma once
// What a run produces, independent of the file format. io::Hdf5Writer implements ResultSink.

#include <array>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "mhdem/scene.hpp"
#include "mhdem/thread_defaults.hpp"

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
  std::vector<std::int8_t> bonded;    // 1 if the pair carries an intact MH bond
};

// Intact MH bonds: the bond part of the contact force (physics.md §1.3) and the bond strain rates.
struct BondSnapshot {
  std::vector<std::int64_t> i, j;       // particle ids
  std::vector<double> fn, fs, moment;   // bond part: normal (compression +), shear, moment
  std::vector<double> width, thickness; // B, t = A_b / B [m]
  std::vector<double> normal_strain_rate, shear_strain_rate; // |u_n'|/t, |u_s'|/t [1/s]
};

// Gridded pore fluid (physics.md §6.3): cells row-major, ix fastest, on the box of the walls.
struct FluidSnapshot {
  int nx = 0, ny = 0;           // 0 x 0 when no grid is simulated
  std::vector<double> pressure; // [Pa]
  std::vector<double> porosity; // raw 2D cell porosity
};

struct WallSnapshot {
  std::array<double, kWallCount> position{}; // x of left/right, y of bottom/top [m]
  std::array<double, kWallCount> velocity{}; // [m/s]
  std::array<double, kWallCount>
      force{}; // normal force the disks exert on the wall [N], + = pushing outward
};

// Force chains (record: force_chains): every contact carrying force, disk-disk first, then
// disk-wall (j = -1 - wall id; xj, yj = the contact point on the wall).
struct ForceChainSnapshot {
  std::vector<std::int64_t> i, j;
  std::vector<double> xi, yi, xj, yj; // [m]
  std::vector<double> fn, fs;         // [N], fn compression +
  std::vector<std::int8_t> bonded;
};

// Contact fabric of one set of disk-disk contacts (physics.md §8).
struct FabricSet {
  std::vector<double> counts;       // rose: contacts per bin of theta = atan2(ny, nx) mod pi
  std::array<double, 4> tensor{};   // F_xx, F_xy, F_yx, F_yy = (1/N) sum n_i n_j
  double anisotropy = 0.0;          // 2 (F_1 - F_2)
  double principal_direction = 0.0; // direction of F_1 [rad, in [0, pi)]
  std::size_t contacts = 0;         // N
};

struct FabricSnapshot {
  int bins = 18;
  FabricSet all, force, bonded;
};

// Averaged pure rotation rate (record: apr): cells row-major, ix fastest, row 0 at the bottom.
struct AprSnapshot {
  int nx = 0, ny = 0;
  std::vector<double> rate;  // [rad/s], NaN in cells without a contact
  std::vector<double> count; // contacts per cell
  std::vector<double> spin;  // [rad/s] area-weighted mean disk spin, NaN without a disk centre
};

struct Snapshot {
  std::string label; // e.g. "start", "end:compress", "step"
  std::string stage;
  double time = 0.0;
  std::int64_t step = 0;
  ParticleSnapshot particles;
  ContactSnapshot contacts; // disk-disk contacts include the bond part of bonded pairs
  BondSnapshot bonds;
  FluidSnapshot fluid;
  WallSnapshot walls;
  // Axial strain (from the last shear stage start) and deviator q [Pa] at that moment (NaN when
  // not known, e.g. a snapshot built outside the stage runner).
  double axial_strain = std::numeric_limits<double>::quiet_NaN();
  double q = std::numeric_limits<double>::quiet_NaN();
  std::optional<ForceChainSnapshot> force_chains; // record: force_chains
  std::optional<FabricSnapshot> fabric;           // record: fabric
  std::optional<AprSnapshot> apr;                 // record: apr
};

struct Provenance {
  std::string code_version; // git describe
  std::uint64_t seed = 0;
  int threads = 1;        // --threads: the bound on the step loops' team
  std::string start_time; // ISO 8601 UTC
  std::string host;
  std::string scene_file;
  std::string command_line;
  std::int64_t min_disks_per_thread = kDefaultMinDisksPerThread; // --min-disks-per-thread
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
