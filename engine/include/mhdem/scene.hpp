#pragma once
// A scene: plain, validated structs in SI units. Built by io::load_scene (the only place that
// knows YAML); consumed by the engine. Every field's default is documented in docs/configs.md.

#include <array>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "mhdem/fluid_parameters.hpp"
#include "mhdem/mh_parameters.hpp"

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
  bool bonds = false;              // MH bonds, created by an activate_bonds stage (§1)
  bool pore_fluid = false;         // fluid pressure and drag (§6); mode in Scene::fluid
  bool gravity = false;            // body force Scene::gravity on the disks (and the fluid)
};

// The pore fluid (physics.md §6). Mode none: no fluid is simulated; the walls then measure the
// effective stress, and the bonds see sigma_w = pressure (the back pressure of the test).
enum class FluidMode { none, lumped, grid };

// Where the pore pressure meets the walls (physics.md §6.6). walls: p L L_z acts on each wall
// directly; particles: the paper's Eqs. 18–19, p pushes the chain of disks along each wall, which
// pass it to the wall through the disk–wall springs (whose compliance then takes pore volume:
// docs/model.md).
enum class BoundaryPressureMode { walls, particles };

struct PoreFluid {
  FluidMode mode = FluidMode::none;
  BoundaryPressureMode boundary = BoundaryPressureMode::walls;
  double pressure = 10.0e6;  // p0: initial and drained pore pressure [Pa] (Table 1)
  int coupling_interval = 0; // DEM steps per fluid update; 0 = the default, 1 (docs/accuracy.md)
  SeawaterParameters eos;
  GridFluidParameters grid;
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
  move_walls,     // walls move at prescribed velocities until an end criterion
  relax,          // walls fixed until the unbalanced-force ratio falls below a tolerance
  generate,       // UCM specimen: the disks are placed and compacted layer by layer (§5.2)
  consolidate,    // four stress-servoed walls reach an isotropic stress (§7.1, §7.2)
  monotonic,      // axial compression at a strain rate, lateral walls hold sigma_3 (§7.1)
  cyclic,         // axial loading reversed at +-q_cyc, lateral walls hold sigma_3 (§7.3)
  hold,           // walls fixed (or servoed at their current stress) for a duration
  activate_bonds, // MH bonds between touching (gap <= g_max) disks at a target S_MH (§5.3–5.4)
};

struct StageEnd {
  double duration = kUnset;               // simulated time [s]
  double porosity = kUnset;               // stop when porosity <= this
  double unbalanced_force_ratio = kUnset; // stop when ratio <= this
  double min_duration = 0.0;              // criteria other than duration apply only after this [s]
  double axial_strain = kUnset;           // monotonic: stop at this axial strain (stage start = 0)
  bool past_peak = false;                 // monotonic: stop once q has fallen 10 % below its peak
  int cycles = 0;                         // cyclic: stop after this many cycles (0 = no limit)
  bool liquefaction = true;               // cyclic: stop at the liquefaction criterion
};

// UCM generation (physics.md §5.2): layer n is compacted to e_t (1 + U_n),
// U_n = U_1 [1 - (n - 1)/(N_L - 1)]^p.
struct UcmSettings {
  int layers = 5;                // N_L
  double undercompaction = 0.15; // U_1
  double exponent = 2.0;         // p (1 = linear criterion)
  double void_ratio = 0.25;      // target planar void ratio e_t of the whole specimen
  double aspect_ratio = 2.0;     // specimen height / width
  double compaction_speed = 0.1; // [m/s] temporary top wall (slow enough for homogeneous layers)
  double layer_unbalanced_force_ratio = 1e-4; // equilibrium of each compacted layer
};

enum class CyclicAmplitude {
  value,          // q_cyc given in Pa
  fraction_of_qf, // q_cyc = fraction x q_f (q_f given, or read from an earlier monotonic result)
  stress_ratio,   // q_cyc = 2 x CSR x sigma'_c
};

struct Stage {
  std::string name;
  StageKind kind = StageKind::relax;
  std::array<double, kWallCount> wall_velocity{}; // [m/s], + = towards +x/+y
  double local_damping = 0.0;                     // non-viscous damping coefficient in [0, 1)
  double friction = kUnset;                       // overrides mu^p during this stage
  StageEnd end;
  std::int64_t max_steps = 1000000; // the stage fails loudly if its end criterion is not met

  // Pore fluid drainage in this stage: drained holds p = p0 (§6.7); unset = drained for every kind
  // except cyclic (undrained, the study's test).
  enum class Drainage { automatic, drained, undrained } drainage = Drainage::automatic;
  UcmSettings ucm;        // generate
  BondActivation bonding; // activate_bonds

  // consolidate: isotropic effective stress target; monotonic/cyclic: lateral sigma'_3 (unset =
  // the mean lateral wall stress at the stage start); hold: servo at this stress if set.
  double stress = kUnset;          // [Pa], compression +
  double stress_tolerance = 0.005; // consolidate: relative tolerance on every wall stress

  // monotonic / cyclic: axial strain rate of the physical test and the loading-rate multiplier.
  double strain_rate = kUnset;    // [1/s], compression +
  double time_scale = 1.0;        // simulated rate = strain_rate x time_scale
  double inertial_warning = 1e-3; // inertial number above which a warning is printed
  double inertial_error = 1e-2;   // inertial number above which the run stops

  // cyclic amplitude
  CyclicAmplitude amplitude = CyclicAmplitude::fraction_of_qf;
  double q_cyc = kUnset;              // [Pa] (amplitude: value)
  double q_cyc_fraction = 5.0 / 6.0;  // (amplitude: fraction_of_qf)
  double q_f = kUnset;                // [Pa]; unset = read /summary/q_f of q_f_from
  std::string q_f_from;               // resolved path of an earlier result with a monotonic stage
  double stress_ratio = kUnset;       // CSR (amplitude: stress_ratio)
  double liquefaction_strain = 0.05;  // double-amplitude axial strain criterion
  double liquefaction_p_ratio = 0.05; // p' <= this x p'_0 criterion
};

struct Servo {
  double alpha = 0.8; // loop gain per step of G = alpha A_w / sum(K_n^w dt + c) (docs/model.md)
  double max_velocity = 0.05; // [m/s] cap on servo wall speed
  // Integral action on the lateral walls of shear stages, per step as a fraction of the
  // proportional velocity: removes the lag v/G of a wall that must keep moving.
  double integral_gain = 0.01;
};

// The micromechanical recorders a scene asks for (outputs.record, docs/output-schema.md): each
// runs only when listed here.
struct Recorders {
  bool force_chains = false; // per-snapshot force-chain lists
  bool fabric = false;       // contact-normal rose and fabric tensor (series and snapshots)
  bool apr = false;          // averaged pure rotation rate per cell (snapshots)
  bool bond_rates = false;   // mean bond strain rates (series) and the shearing summary
  bool saturation = false;   // S_MH from intact bonds and bond breaks by type (series)
  bool energy = false;       // cumulative energy terms (series); selects the energy kernels
  bool any() const { return force_chains || fabric || apr || bond_rates || saturation || energy; }
};

// A snapshot requested at an axial strain or a simulated time; `text` is the value as written in
// the scene (the snapshot label is "strain:<text>" / "time:<text>"); empty = formatted from value.
struct RequestedSnapshot {
  double value = 0.0;
  std::string text;
};

struct Outputs {
  std::int64_t series_every = 100;   // steps between series rows
  std::int64_t snapshot_every = 0;   // steps between snapshots; 0 = none periodic
  std::int64_t checkpoint_every = 0; // steps between checkpoints (mhdem run); 0 = none
  bool snapshot_at_stage_end = true;
  bool snapshot_at_start = true;
  bool moments = true; // named snapshots O, A, B, C, D in cyclic stages
  std::vector<RequestedSnapshot> snapshot_at_strains; // axial strain from the shear stage start
  std::vector<RequestedSnapshot> snapshot_at_times;   // simulated time [s]
  Recorders record;
  int fabric_bins = 18;                 // rose bins over [0, pi)
  std::array<int, 2> apr_cells{15, 30}; // [nx, ny] when there is no fluid grid
};

struct Scene {
  std::string name;
  std::string source_file; // the YAML file it came from
  std::uint64_t seed = 1;
  double thickness = 1.0; // L_z [m]
  ParticleMaterial particle;
  WallMaterial wall;
  MhBondParameters mh; // used when effects.bonds
  PoreFluid fluid;
  std::array<double, 2> gravity{0.0, -9.81}; // [m/s^2], used with effects.gravity
  Damping damping;
  ParticleSource particles;
  Box box;
  Effects effects;
  TimeStep time_step;
  Neighbour neighbour;
  Servo servo;
  std::vector<Stage> stages;
  Outputs outputs;
};

} // namespace mhdem
