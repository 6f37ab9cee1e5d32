#pragma once
// The gridded compressible pore fluid (physics.md §6.1, §6.3-6.5, §6.7 "gridded mode"): cell
// masses on a uniform grid that deforms with the box (ALE), staggered (MAC) face velocities,
// pressure implicit in time (no acoustic CFL limit). The scheme and its stability argument are in
// docs/model.md, "Pore fluid, gridded mode".

#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "fluid/band_ldlt.hpp"
#include "fluid/disk_rectangle_area.hpp"
#include "fluid/drag_law.hpp"
#include "material/seawater_eos.hpp"
#include "mhdem/fluid_parameters.hpp"

namespace mhdem {
struct CheckpointAccess; // sim/checkpoint_state.hpp: saves and restores the private state
}

namespace mhdem::fluid {

// The disks as the fluid sees them (SoA, one entry per disk) [m, m/s].
struct ParticleView {
  std::span<const double> x, y, r, vx, vy;
};

// The current box and its wall velocities (left, right along x; bottom, top along y) [m, m/s].
// The grid nodes move with the linear interpolation of the wall velocities.
struct GridBox {
  double x_min, x_max, y_min, y_max;
  std::array<double, 4> wall_velocity;
};

class GridSolver {
public:
  // Cells start at `initial_pressure` (m_c = n_c V_c rho(p)), the fluid moving with the grid.
  GridSolver(const GridFluidParameters& parameters, const material::SeawaterEos& eos,
             double thickness_lz, const GridBox& box, const ParticleView& particles,
             double initial_pressure);

  // One coupling step from the previous box to `box`, with the disks at their new positions:
  // prepare_advance, then complete_advance.
  void advance(double dt, const GridBox& box, const ParticleView& particles);
  // The step's parallel part: the cells follow the box, and the porosity (its loop over the
  // disks on the thread team).
  void prepare_advance(double dt, const GridBox& box, const ParticleView& particles);
  // The rest, serial: the cell means of the disks, drag and face coefficients, the pressure solve
  // (or the drained reset), the fluid masses and velocities, the pressure gradients. It reads the
  // disks' positions, radii and velocities and writes the solver's own state only, so that it
  // can run on one thread while the others compute the contact forces.
  void complete_advance(double dt, const ParticleView& particles);

  // Fluid force on each disk [N] (assigned, not added): drag share plus -V_p grad p, from the
  // state of the last advance (cell-mean particle velocity and diameter of that step). Not
  // const: the cells' shares of the drag law are made first (cell_drag_per_slip_).
  void particle_forces(const ParticleView& particles, std::span<double> fx, std::span<double> fy);

  // While drained, every advance ends with every cell reset to `pressure`
  // (m_c = n_c V_c rho(pressure)); switching on resets at once. Switching off keeps the state.
  void set_drained(bool drained, double pressure);
  bool drained() const { return drained_; }

  double fluid_mass() const;    // sum of m_c [kg] (for the slab of thickness L_z)
  double mean_pressure() const; // fluid-volume-weighted mean [Pa]
  double min_pressure() const;
  double max_pressure() const;
  // Row-major, ix fastest: index iy * nx + ix.
  const std::vector<double>& cell_pressure() const { return pressure_; }
  const std::vector<double>& cell_porosity() const { return porosity_; }
  const std::vector<double>& cell_mass() const { return mass_; }
  int nx() const { return nx_; }
  int ny() const { return ny_; }
  // Bilinear in the cell-centred pressures (constant beyond the outer centres) [Pa].
  double pressure_at(double x, double y) const;
  // pressure_at the midpoint of each pair k of points a[k], b[k] of (x, y), e.g. at the centre
  // of each bond: one call for all of them.
  void pressure_at_midpoints(std::span<const double> x, std::span<const double> y,
                             std::span<const std::int32_t> a, std::span<const std::int32_t> b,
                             std::span<double> out) const;
  // Interstitial fluid velocity interpolated from the faces [m/s].
  std::array<double, 2> fluid_velocity_at(double x, double y) const;
  int last_newton_iterations() const { return newton_iterations_; }

  // Linear interpolation weights along one axis: nodes i0, i1 and the fraction t towards i1.
  struct LinearWeights {
    int i0, i1;
    double t;
  };

private:
  friend struct ::mhdem::CheckpointAccess;
  // A face of the MAC grid; `lo`/`hi` are the cells below/above it along its axis, -1 beyond a
  // side. Faces on a no-flow side carry no relative flux and are `active = false`.
  struct Face {
    int lo, hi;
    int axis;        // 0: x-face (normal along x), 1: y-face
    double fraction; // position along its axis as a fraction of the box (grid velocity)
    bool active;
  };
  // Per-step face coefficients: U = a - c (p_hi - p_lo); relative mass flux
  // F = G - T (p_hi - p_lo) [kg/s], positive towards +x/+y.
  struct FaceCoefficients {
    double a = 0.0, c = 0.0, g = 0.0, t = 0.0;
  };

  int cell_index(int ix, int iy) const { return iy * nx_ + ix; }
  double cell_volume() const { return dx_ * dy_ * thickness_; }
  double grid_velocity(int axis, double fraction) const;

  void set_geometry(const GridBox& box);
  void build_faces();
  void number_cells_for_the_band();
  // compute_porosity's work: the circle's values at the edges of the cells under one disk.
  struct EdgeScratch {
    std::vector<DiskColumnEdge> columns;
    std::vector<DiskRowEdge> rows;
  };
  // A thread's share of the grid's rows: [begin, end).
  struct RowBand {
    int begin, end;
  };
  RowBand row_band(int thread, int threads) const;
  void compute_porosity(const ParticleView& particles);
  void add_solid_areas(const ParticleView& particles, RowBand band, EdgeScratch& scratch);
  void compute_cell_particle_means(const ParticleView& particles);
  void compute_cell_drag_coefficients();
  void compute_face_coefficients(double dt, bool pressure_driven);
  double face_flux(int f, const std::vector<double>& p) const;
  double face_pressure_difference(int f, const std::vector<double>& p) const;
  double face_spacing(const Face& face) const;
  double interpolate_cells(const std::vector<double>& field, double x, double y) const;
  std::array<double, 2> fluid_velocity_between(const LinearWeights& edge_x,
                                               const LinearWeights& edge_y,
                                               const LinearWeights& centre_x,
                                               const LinearWeights& centre_y) const;
  int cell_of(double x, double y) const;
  void solve_pressure(double dt);
  void assemble_and_factorize(double dt);
  void update_masses_and_velocities(double dt, const std::vector<double>& p);
  void reset_to_pressure(double pressure);
  void set_hydrostatic(double centre_pressure);
  void compute_pressure_gradients();

  GridFluidParameters params_;
  material::SeawaterEos eos_;
  double thickness_;
  int nx_, ny_;
  GridBox box_;
  double dx_ = 0.0, dy_ = 0.0;
  bool drained_ = false;
  double drained_reset_pressure_ = 0.0;
  double overall_mean_diameter_ = 0.0;
  int newton_iterations_ = 0;

  // Cells.
  std::vector<double> mass_, pressure_, density_, porosity_;
  std::vector<double> particle_volume_, particle_vx_, particle_vy_; // volume-weighted sums/means
  std::vector<double> diameter_sum_, particle_count_, mean_diameter_;
  std::vector<double> beta_; // interphase coefficient of the step
  // particle_forces' scratch: each cell's drag per unit particle volume and slip (its disks share
  // it in Ergun's range), made from the state at the call.
  std::vector<ParticleDragPerSlip> cell_drag_per_slip_;
  std::vector<double> grad_px_, grad_py_; // cell-centred grad p of the last step
  std::vector<double> newton_pressure_, residual_, compressibility_; // Newton work
  std::vector<EdgeScratch> edge_scratch_; // compute_porosity's, one per thread
  // Faces: x-faces ((nx+1) ny, index iy (nx+1) + ix) then y-faces (nx (ny+1)).
  std::vector<Face> faces_;
  std::vector<double> velocity_; // U on each face, along its axis
  std::vector<FaceCoefficients> coef_;

  // Jacobian of the cell mass balance in p (5-point, symmetric positive definite) and, after
  // factorize, its factors; refilled and factorized at the first Newton iteration of every
  // advance. Cells are numbered along the grid's shorter side (band_index_), which makes it a
  // band of half-width min(nx, ny).
  BandLdlt jacobian_;
  std::vector<int> band_index_;    // cell -> row of the band matrix
  std::vector<double> correction_; // Newton's right-hand side and correction, in band rows
};

} // namespace mhdem::fluid
