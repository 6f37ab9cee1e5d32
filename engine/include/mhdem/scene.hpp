#pragma once
// A scene: plain, validated structs in SI units. Built by io::load_scene (the only place that
// knows YAML); consumed by the engine. Every field's default is documented in docs/configs.md.

#include <array>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

namespace mhdem {

inline constexpr double kUnset = std::numeric_limits<double>::quiet_NaN();

struct ParticleMaterial {
  double density = 2650.0;   // rho_s [kg/m^3], physics.md §11
  double kn = 6.0e8;         // K_n^p loading normal stiffness [N/m]
  double ks = 4.0e8;         // K_s^p tangential stiffness [N/m]
  double kn_over_kun = 0.95; // K_n^p / K_un^p (1 = no hysteresis)
  double friction = 0.5;     // mu^p
  double rolling_beta = 0.5; // beta^p, rolling strip width ratio
};

struct WallMaterial {
  double kn = 6.0e8;     // K_n^w [N/m]
  double ks = 4.0e8;     // K_s^w [N/m] (inactive while friction = 0)
  double friction = 0.0; // mu_wall
};

enum class RestitutionCalibration {
  exact,      // r_n chosen so the full normal law (hysteresis, no-attraction clip) gives e
  paper_eq25, // r_n = -ln e / sqrt(ln^2 e + pi^2) (paper Eq. 25, exact only for a linear, unclipped
              // law)
};

struct Damping {
  double restitution = 0.5; // e, in (0, 1]
  RestitutionCalibration calibration = RestitutionCalibration::exact;
};

enum class ParticleSourceKind { generate, csv, snapshot };

struct ParticleSource {
  ParticleSourceKind kind = ParticleSourceKind::generate;
  // generate: random sequential placement of `count` disks, diameters uniform by number.
  int count = 0;
  double d_min = 6.0e-3;         // [m]
  double d_max = 9.0e-3;         // [m]
  double packing_fraction = 0.5; // target solid fraction of the placement (RSA saturates ~0.55)
  // csv: columns x,y,r in metres; snapshot: an earlier mhdem HDF5 result.
  std::string file;  // resolved path
  int snapshot = -1; // snapshot index; -1 = the last one
};

// Wall order everywhere: left, right, bottom, top.
enum WallId : int { kLeft = 0, kRight = 1, kBottom = 2, kTop = 3 };
inline constexpr int kWallCount = 4;

struct Box {
  double x_min = 0.0, x_max = 0.0, y_min = 0.0, y_max = 0.0; // [m]
};

struct Effects {
  bool contacts = true;            // always required
  bool rolling_resistance = false; // particle rolling spring + limit (physics.md §2.3)
  bool viscous_damping = false;    // contact dashpots (physics.md §3)
};

struct TimeStep {
  bool automatic = true;
  double safety = 0.2;   // fraction of the critical step (automatic mode)
  double fixed = kUnset; // [s], fixed mode
};

struct Neighbour {
  double skin = kUnset; // [m]; unset = 0.2 x the smallest diameter (resolved by Simulation)
};

enum class StageKind {
  move_walls, // walls move at prescribed velocities until an end criterion
  relax,      // walls fixed until the unbalanced-force ratio falls below a tolerance
};

struct StageEnd {
  double duration = kUnset;               // simulated time [s]
  double porosity = kUnset;               // stop when porosity <= this
  double unbalanced_force_ratio = kUnset; // stop when ratio <= this
  double min_duration = 0.0;              // criteria other than duration apply only after this [s]
};

struct Stage {
  std::string name;
  StageKind kind = StageKind::relax;
  std::array<double, kWallCount> wall_velocity{}; // [m/s], + = towards +x/+y
  double local_damping = 0.0;                     // non-viscous damping coefficient in [0, 1)
  double friction = kUnset;                       // overrides mu^p during this stage
  StageEnd end;
  std::int64_t max_steps = 1000000; // the stage fails loudly if its end criterion is not met
};

struct Outputs {
  std::int64_t series_every = 100; // steps between series rows
  std::int64_t snapshot_every = 0; // steps between snapshots; 0 = none periodic
  bool snapshot_at_stage_end = true;
  bool snapshot_at_start = true;
};

struct Scene {
  std::string name;
  std::string source_file; // the YAML file it came from
  std::uint64_t seed = 1;
  double thickness = 1.0; // L_z [m]
  ParticleMaterial particle;
  WallMaterial wall;
  Damping damping;
  ParticleSource particles;
  Box box;
  Effects effects;
  TimeStep time_step;
  Neighbour neighbour;
  std::vector<Stage> stages;
  Outputs outputs;
};

} // namespace mhdem
