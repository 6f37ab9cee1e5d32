#pragma once
// Terzaghi's 1D consolidation of a DEM bed in the gridded pore fluid (physics.md §6.8 (b), paper
// Fig. 7): a bonded bed of disks in a rigid oedometer (1 x 10 cells, drained at the top,
// impermeable elsewhere) loaded by a total-stress step through its base. One set-up for
// tests/validation/test_terzaghi.cpp (which asserts, and explains each choice in its header) and
// `mhdem-validate terzaghi` (which writes the curves of the figure).
//   u/u0 = sum_m 2/M sin(M z/H) exp(-M^2 T_v),  M = (2m + 1) pi/2,  T_v = c_v t/H^2,
//   U(T_v) = 1 - int u dz/(u0 H) = 1 - sum_m 2/M^2 exp(-M^2 T_v),
// z from the drained face, c_v = k/(mu (1/M_c + n/K_f)) from the solver's own permeability, the
// constrained modulus M_c measured drained on the same bed and load step, and K_f from Li's
// state equation; u0 is Skempton's share sigma/(1 + n M_c/K_f) of the same measured quantities.

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <vector>

#include "mhdem/scene.hpp"
#include "sim/simulation.hpp"

namespace mhdem::cases {

inline constexpr double kTerzaghiViscosity = 8.0; // mu [Pa s]: H^2/c_v ~ 125 elastic transits
inline constexpr double kTerzaghiEffectiveStress = 1.0e6; // sigma'_0 of the bed [Pa]
inline constexpr double kTerzaghiLoad = 1.0e5;            // total-stress step: 10 % of sigma'_0
inline constexpr int kTerzaghiCells = 10;                 // ny: cells 4.2 d tall

// 680 disks of 6-9 mm, stiff walls (a rigid ring), 1 x 10 cells drained at the top.
Scene terzaghi_column_scene();

// A dense packing at sigma'_0, built dry with the default walls (fast), then moved into the
// stiff-walled fluid column, re-equilibrated, bonded and relaxed. Disks the bonding misses are
// dropped and the column rebuilt (at most twice), so that every disk belongs to the skeleton;
// each rebuild is reported on `log` unless it is null.
Simulation terzaghi_bonded_column(const Scene& scene, unsigned seed, std::FILE* log);

// Terzaghi's series (z/H from the drained face), 200 terms.
double terzaghi_excess(double z_over_h, double tv);
double terzaghi_degree(double tv);

struct ColumnPermeability {
  double bed;    // mu n^2/beta at the bed porosity and mean diameter
  double series; // the column's: harmonic mean of the solver's face values mu n_f^2/beta_f
};
ColumnPermeability column_permeability(const Simulation& column, const GridFluidParameters& g,
                                       double density);

// Everything the series needs, measured on the bonded column.
struct TerzaghiCoefficients {
  double pore_pressure = 0; // p0 [Pa]
  double height = 0;        // H [m]
  double porosity = 0;      // n: mean of the cells'
  double fluid_modulus = 0; // K_f at p0 + load/2 [Pa]
  double fluid_density = 0; // rho_f at p0 [kg/m^3]
  bool drained_settled = false;
  std::int64_t drained_steps = 0;
  double constrained_modulus = 0; // M_c [Pa]
  ColumnPermeability permeability{};
  double cv = 0;         // [m^2/s]
  double time_scale = 0; // H^2/c_v [s]
  double u0_theory = 0;  // Skempton's undrained share of the load [Pa]
};
// Runs the drained load step (local damping 0.7) on a copy of the column.
TerzaghiCoefficients terzaghi_coefficients(const Scene& scene, const Simulation& column);

// Half-cosine ramp: its spectrum falls off fast, so the column is not set ringing.
double load_ramp_fraction(double t, double duration);

// The bottom wall servoed to its stress at the start plus load x ramp; integral action removes
// the lag v/G of a wall that keeps moving (the settlement).
class BaseLoad {
public:
  BaseLoad(Simulation& sim, double ramp, double local_damping);
  void step();
  double elapsed() const { return sim_.time - start_; }
  double applied() const { return sim_.wall_stress(kBottom) - base_; }

private:
  Simulation& sim_;
  double ramp_, start_, base_;
};

struct UndrainedRun {
  double u0_at_ramp_end = NAN; // the base cell's excess pressure as the ramp ends [Pa]
  double load_centroid = 0;    // int (1 - applied/load) dt [s]: t = 0 of the equivalent step
  std::size_t checks_reached = 0;
};
// The undrained column loaded over 0.05 H^2/c_v (undamped) and run until T_v passes each of
// `checks` in turn (the first can fire no earlier than T_v ~ 0.025, half a ramp after its
// centroid), or 2 H^2/c_v. Calls at_ramp_end(u0) once, and at_check(tv, t) at each check.
template <typename AtRampEnd, typename AtCheck>
UndrainedRun consolidate_undrained(Simulation& sim, const TerzaghiCoefficients& c,
                                   const std::vector<double>& checks, AtRampEnd&& at_ramp_end,
                                   AtCheck&& at_check) {
  const auto& grid = *sim.pore_fluid()->grid();
  const double ramp = 0.05 * c.time_scale; // ~13 undrained transits: quasi-static, short vs t_c
  UndrainedRun run;
  BaseLoad load(sim, ramp, 0.0);
  while (load.elapsed() < 2.0 * c.time_scale && run.checks_reached < checks.size()) {
    load.step();
    const double t = load.elapsed();
    run.load_centroid += (1.0 - load.applied() / kTerzaghiLoad) * sim.time_step();
    if (std::isnan(run.u0_at_ramp_end) && t >= ramp) {
      run.u0_at_ramp_end = grid.cell_pressure()[0] - c.pore_pressure;
      at_ramp_end(run.u0_at_ramp_end);
    }
    if (t < ramp) continue;
    const double tv = (t - run.load_centroid) * c.cv / (c.height * c.height);
    if (tv < checks[run.checks_reached]) continue;
    at_check(tv, t);
    ++run.checks_reached;
  }
  return run;
}

} // namespace mhdem::cases
