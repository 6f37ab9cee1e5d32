#include "fluid/grid_solver.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include <omp.h>

#include "core/thread_team.hpp"
#include "fluid/disk_rectangle_area.hpp"
#include "fluid/drag_law.hpp"

namespace mhdem::fluid {

namespace {

// Overlapping disks could cover a whole cell; a floor keeps rho = m/(n V) finite. Never reached by
// DEM packings (n2 ~ 0.2 with overlaps ~1e-3 d).
constexpr double kMinimumPorosity = 0.01;
constexpr int kMaxNewtonCorrections = 3;
// Newton stops when every correction is below this fraction of K_f (~2e-4 Pa at 10 MPa): far
// below anything the coupling sees, and above the rounding floor of p at DEM-sized steps (~1e-7
// Pa; at 100x the acoustic limit the floor nears 1e-4 Pa and Newton simply uses its 3 corrections).
constexpr double kNewtonTolerance = 1e-13;
// Refactorize the Jacobian for the next correction only after a correction above this fraction
// of K_f (~2.4 kPa): below it the old factors contract the error by ~1e-5 per correction.
constexpr double kRefactorizeAbove = 1e-6;

using LinearWeights = GridSolver::LinearWeights;

// Linear interpolation between nodes 0..count-1 at unit spacing; constant beyond the ends.
LinearWeights linear_weights(double s, int count) {
  if (count <= 1 || !(s > 0.0)) return {0, count > 1 ? 1 : 0, 0.0};
  if (s >= count - 1) return {count - 2, count - 1, 1.0};
  const int i0 = static_cast<int>(s);
  return {i0, i0 + 1, s - i0};
}

// Bilinear in a row-major field of `row` values per row.
double bilinear(const double* field, int row, const LinearWeights& wx, const LinearWeights& wy) {
  const auto at = [&](int ix, int iy) { return field[iy * row + ix]; };
  return (1.0 - wy.t) * ((1.0 - wx.t) * at(wx.i0, wy.i0) + wx.t * at(wx.i1, wy.i0)) +
         wy.t * ((1.0 - wx.t) * at(wx.i0, wy.i1) + wx.t * at(wx.i1, wy.i1));
}

// The cell (0..count-1) containing coordinate s in cell units; outside points go to the edge cell.
int clamp_to_cell(double s, int count) {
  if (!(s >= 0.0)) return 0; // also NaN
  if (s >= count) return count - 1;
  return static_cast<int>(s);
}

void require_equal_lengths(const ParticleView& p) {
  const std::size_t n = p.x.size();
  if (p.y.size() != n || p.r.size() != n || p.vx.size() != n || p.vy.size() != n)
    throw std::invalid_argument("GridSolver: the particle spans differ in length");
}

} // namespace

GridSolver::GridSolver(const GridFluidParameters& parameters, const material::SeawaterEos& eos,
                       double thickness_lz, const GridBox& box, const ParticleView& particles,
                       double initial_pressure)
    : params_(parameters)
    , eos_(eos)
    , thickness_(thickness_lz)
    , nx_(parameters.nx)
    , ny_(parameters.ny)
    , box_(box) {
  if (nx_ < 1 || ny_ < 1) throw std::invalid_argument("GridSolver: nx and ny must be >= 1");
  if (!(thickness_ > 0.0)) throw std::invalid_argument("GridSolver: thickness must be > 0");
  if (!(params_.viscosity > 0.0)) throw std::invalid_argument("GridSolver: viscosity must be > 0");
  require_equal_lengths(particles);
  const std::size_t cells = static_cast<std::size_t>(nx_) * ny_;
  for (auto* v : {&mass_, &pressure_, &density_, &porosity_, &particle_volume_, &particle_vx_,
                  &particle_vy_, &diameter_sum_, &particle_count_, &mean_diameter_, &beta_,
                  &grad_px_, &grad_py_, &newton_pressure_, &residual_, &compressibility_})
    v->assign(cells, 0.0);
  correction_.assign(cells, 0.0);

  set_geometry(box);
  build_faces();
  number_cells_for_the_band();
  compute_porosity(particles);
  compute_cell_particle_means(particles);
  for (std::size_t f = 0; f < faces_.size(); ++f)
    velocity_[f] = grid_velocity(faces_[f].axis, faces_[f].fraction); // fluid moves with the grid
  reset_to_pressure(initial_pressure);
  set_hydrostatic(initial_pressure);
  compute_pressure_gradients();
}

// With gravity the fluid starts at rest in hydrostatic balance, p = p0 + rho0 g.(x - x_centre):
// starting uniform would ring acoustically (backward Euler damps the box modes only slowly).
void GridSolver::set_hydrostatic(double centre_pressure) {
  const double gx = params_.gravity[0], gy = params_.gravity[1];
  if (gx == 0.0 && gy == 0.0) return;
  const double rho0 = eos_.density(centre_pressure);
  const double xc = 0.5 * (box_.x_min + box_.x_max), yc = 0.5 * (box_.y_min + box_.y_max);
  const double volume = cell_volume();
  for (int iy = 0; iy < ny_; ++iy)
    for (int ix = 0; ix < nx_; ++ix) {
      const std::size_t c = static_cast<std::size_t>(cell_index(ix, iy));
      const double x = box_.x_min + (ix + 0.5) * dx_, y = box_.y_min + (iy + 0.5) * dy_;
      pressure_[c] = centre_pressure + rho0 * (gx * (x - xc) + gy * (y - yc));
      density_[c] = eos_.density(pressure_[c]);
      mass_[c] = porosity_[c] * volume * density_[c];
    }
}

// ---------------------------------------------------------------------------------------------
// Geometry and topology

void GridSolver::set_geometry(const GridBox& box) {
  if (!(box.x_max > box.x_min) || !(box.y_max > box.y_min))
    throw std::invalid_argument("GridSolver: the box must have positive width and height");
  box_ = box;
  dx_ = (box.x_max - box.x_min) / nx_;
  dy_ = (box.y_max - box.y_min) / ny_;
}

double GridSolver::grid_velocity(int axis, double fraction) const {
  const auto& v = box_.wall_velocity;
  // std::lerp is exact at both ends and returns v exactly when both walls move at v.
  return axis == 0 ? std::lerp(v[0], v[1], fraction) : std::lerp(v[2], v[3], fraction);
}

void GridSolver::build_faces() {
  const auto& sides = params_.sides;
  faces_.clear();
  for (int iy = 0; iy < ny_; ++iy)
    for (int ix = 0; ix <= nx_; ++ix) {
      const bool interior = ix > 0 && ix < nx_;
      const int side = ix == 0 ? 0 : 1;
      faces_.push_back({ix > 0 ? cell_index(ix - 1, iy) : -1, ix < nx_ ? cell_index(ix, iy) : -1, 0,
                        static_cast<double>(ix) / nx_,
                        interior || sides[side] == SideCondition::drained});
    }
  for (int iy = 0; iy <= ny_; ++iy)
    for (int ix = 0; ix < nx_; ++ix) {
      const bool interior = iy > 0 && iy < ny_;
      const int side = iy == 0 ? 2 : 3;
      faces_.push_back({iy > 0 ? cell_index(ix, iy - 1) : -1, iy < ny_ ? cell_index(ix, iy) : -1, 1,
                        static_cast<double>(iy) / ny_,
                        interior || sides[side] == SideCondition::drained});
    }
  velocity_.assign(faces_.size(), 0.0);
  coef_.assign(faces_.size(), FaceCoefficients{});
}

// Row-major cells (ix fastest) have their vertical neighbours nx rows away; numbered along the
// shorter side the band's half-width is min(nx, ny): half the fill and a quarter of the
// factorization's work of the other numbering on a 30 x 60 grid.
void GridSolver::number_cells_for_the_band() {
  band_index_.resize(static_cast<std::size_t>(nx_) * ny_);
  for (int iy = 0; iy < ny_; ++iy)
    for (int ix = 0; ix < nx_; ++ix)
      band_index_[cell_index(ix, iy)] = nx_ <= ny_ ? iy * nx_ + ix : ix * ny_ + iy;
  jacobian_ = BandLdlt(nx_ * ny_, std::min(nx_, ny_));
}

int GridSolver::cell_of(double x, double y) const {
  return cell_index(clamp_to_cell((x - box_.x_min) / dx_, nx_),
                    clamp_to_cell((y - box_.y_min) / dy_, ny_));
}

double GridSolver::face_spacing(const Face& face) const {
  const double full = face.axis == 0 ? dx_ : dy_;
  return face.lo >= 0 && face.hi >= 0 ? full : 0.5 * full; // half a cell to a drained side
}

// ---------------------------------------------------------------------------------------------
// Particles -> cells

// Thread `thread`'s band of rows in a team of `threads`: ny / threads rows each, give or take one.
GridSolver::RowBand GridSolver::row_band(int thread, int threads) const {
  return {ny_ * thread / threads, ny_ * (thread + 1) / threads};
}

// Each thread adds the solid areas of the cells of its band of rows, taking the disks in their
// order: every cell's sum is the same sequence of additions as on one thread, so the porosity is
// the same to the bit for any thread count.
void GridSolver::compute_porosity(const ParticleView& particles) {
  std::fill(porosity_.begin(), porosity_.end(), 0.0); // the solid area first, then converted
  const int team = thread_team(particles.x.size());
  if (edge_scratch_.size() < static_cast<std::size_t>(team)) edge_scratch_.resize(team);
#pragma omp parallel num_threads(team)
  add_solid_areas(particles, row_band(omp_get_thread_num(), omp_get_num_threads()),
                  edge_scratch_[omp_get_thread_num()]);
  const double cell_area = dx_ * dy_;
  for (double& n : porosity_) n = std::clamp(1.0 - n / cell_area, kMinimumPorosity, 1.0);
}

void GridSolver::add_solid_areas(const ParticleView& particles, RowBand band,
                                 EdgeScratch& scratch) {
  std::vector<double>& solid = porosity_;
  const auto in_band = [band](int iy) { return iy >= band.begin && iy < band.end; };
  // Shared edges are computed by one expression, so neighbouring cells tile the box exactly.
  const auto x_edge = [&](int ix) { return ix == nx_ ? box_.x_max : box_.x_min + ix * dx_; };
  const auto y_edge = [&](int iy) { return iy == ny_ ? box_.y_max : box_.y_min + iy * dy_; };
  for (std::size_t i = 0; i < particles.x.size(); ++i) {
    const double x = particles.x[i], y = particles.y[i], r = particles.r[i];
    if (!(r > 0.0)) continue;
    // Only the cells under the disk's bounding square: O(particles), not O(particles x cells).
    const int iy0 = clamp_to_cell((y - r - box_.y_min) / dy_, ny_);
    const int iy1 = clamp_to_cell((y + r - box_.y_min) / dy_, ny_);
    if (iy1 < band.begin || iy0 >= band.end) continue; // no cell of this band
    const int ix0 = clamp_to_cell((x - r - box_.x_min) / dx_, nx_);
    const int ix1 = clamp_to_cell((x + r - box_.x_min) / dx_, nx_);
    const double disk_area = std::numbers::pi * r * r;
    const bool inside_range = x - r >= x_edge(ix0) && x + r <= x_edge(ix1 + 1) &&
                              y - r >= y_edge(iy0) && y + r <= y_edge(iy1 + 1);
    if (inside_range && ix0 == ix1 && iy0 == iy1) { // about half the disks of a 26 mm grid
      solid[cell_index(ix0, iy0)] += disk_area;
      continue;
    }
    // A disk wholly inside its cells gives the centre cell the remainder (one area call saved;
    // its rounding is ~1e-16 of the disk area). The centre's band sums every other cell's area,
    // in the one-thread order; another band only its own cells'.
    const int centre = inside_range ? cell_of(x, y) : -1;
    const bool owns_centre = centre >= 0 && in_band(centre / nx_);
    const int columns = ix1 - ix0 + 1, rows = iy1 - iy0 + 1;
    const int ky_begin = owns_centre ? 0 : std::max(0, band.begin - iy0);
    const int ky_end = owns_centre ? rows : std::min(rows, band.end - iy0);
    // The circle's values at each edge of the block once, shared by the cells on either side.
    if (scratch.columns.size() < static_cast<std::size_t>(columns) + 1)
      scratch.columns.resize(columns + 1); // grows a few times in a run, then never
    if (scratch.rows.size() < static_cast<std::size_t>(rows) + 1) scratch.rows.resize(rows + 1);
    for (int k = 0; k <= columns; ++k)
      set_disk_column_edge(x_edge(ix0 + k) - x, r, scratch.columns[k]);
    for (int k = ky_begin; k <= ky_end; ++k)
      set_disk_row_edge(y_edge(iy0 + k) - y, r, scratch.rows[k]);
    double elsewhere = 0.0;
    for (int ky = ky_begin; ky < ky_end; ++ky)
      for (int kx = 0; kx < columns; ++kx) {
        const int c = cell_index(ix0 + kx, iy0 + ky);
        if (c == centre) continue;
        const double a = disk_area_between(scratch.columns[kx], scratch.columns[kx + 1],
                                           scratch.rows[ky], scratch.rows[ky + 1]);
        if (in_band(iy0 + ky)) solid[c] += a;
        elsewhere += a;
      }
    if (owns_centre) solid[centre] += std::max(0.0, disk_area - elsewhere);
  }
}

void GridSolver::compute_cell_particle_means(const ParticleView& particles) {
  for (auto* v :
       {&particle_volume_, &particle_vx_, &particle_vy_, &diameter_sum_, &particle_count_})
    std::fill(v->begin(), v->end(), 0.0);
  double all_diameters = 0.0;
  for (std::size_t i = 0; i < particles.x.size(); ++i) {
    const int c = cell_of(particles.x[i], particles.y[i]);
    const double r = particles.r[i];
    const double volume = std::numbers::pi * r * r * thickness_;
    particle_volume_[c] += volume;
    particle_vx_[c] += volume * particles.vx[i];
    particle_vy_[c] += volume * particles.vy[i];
    diameter_sum_[c] += 2.0 * r;
    particle_count_[c] += 1.0;
    all_diameters += 2.0 * r;
  }
  overall_mean_diameter_ = particles.x.empty() ? 0.0 : all_diameters / particles.x.size();
  for (int iy = 0; iy < ny_; ++iy)
    for (int ix = 0; ix < nx_; ++ix) {
      const int c = cell_index(ix, iy);
      if (particle_volume_[c] > 0.0) { // solid velocity: the volume-weighted mean
        particle_vx_[c] /= particle_volume_[c];
        particle_vy_[c] /= particle_volume_[c];
      } else { // no centre here: drag towards the grid motion, the best local guess
        particle_vx_[c] = grid_velocity(0, (ix + 0.5) / nx_);
        particle_vy_[c] = grid_velocity(1, (iy + 0.5) / ny_);
      }
      mean_diameter_[c] =
          particle_count_[c] > 0.0 ? diameter_sum_[c] / particle_count_[c] : overall_mean_diameter_;
    }
}

// ---------------------------------------------------------------------------------------------
// One step

void GridSolver::advance(double dt, const GridBox& box, const ParticleView& particles) {
  prepare_advance(dt, box, particles);
  complete_advance(dt, particles);
}

void GridSolver::prepare_advance(double dt, const GridBox& box, const ParticleView& particles) {
  if (!(dt > 0.0)) throw std::invalid_argument("GridSolver::advance: dt must be > 0");
  require_equal_lengths(particles);
  set_geometry(box);
  compute_porosity(particles);
}

void GridSolver::complete_advance(double dt, const ParticleView& particles) {
  compute_cell_particle_means(particles);
  compute_cell_drag_coefficients();
  compute_face_coefficients(dt, !drained_);
  if (drained_) {
    update_masses_and_velocities(dt, pressure_); // velocities only: the masses are reset next
    reset_to_pressure(drained_reset_pressure_);
  } else {
    solve_pressure(dt);
    update_masses_and_velocities(dt, newton_pressure_);
  }
  compute_pressure_gradients();
}

void GridSolver::compute_cell_drag_coefficients() {
  const int x_faces = (nx_ + 1) * ny_;
  for (int iy = 0; iy < ny_; ++iy)
    for (int ix = 0; ix < nx_; ++ix) {
      const int c = cell_index(ix, iy);
      const int left = iy * (nx_ + 1) + ix, bottom = x_faces + iy * nx_ + ix;
      // Slip of the previous fluid velocity (cell centre) against the current solid velocity.
      const double ux = 0.5 * (velocity_[left] + velocity_[left + 1]);
      const double uy = 0.5 * (velocity_[bottom] + velocity_[bottom + nx_]);
      const double sx = ux - particle_vx_[c], sy = uy - particle_vy_[c];
      const double slip = std::sqrt(sx * sx + sy * sy);
      const double n_drag = drag_porosity(params_.drag_porosity, porosity_[c]);
      beta_[c] = mixture_drag_coefficient(
          interphase_coefficient(n_drag, density_[c], params_.viscosity, mean_diameter_[c], slip),
          n_drag, porosity_[c]);
    }
}

void GridSolver::compute_face_coefficients(double dt, bool pressure_driven) {
  for (std::size_t f = 0; f < faces_.size(); ++f) {
    const Face& face = faces_[f];
    const double w = grid_velocity(face.axis, face.fraction);
    if (!face.active) { // no-flow side: the fluid moves with the wall
      coef_[f] = {w, 0.0, 0.0, 0.0};
      continue;
    }
    // Face values: the mean of the adjacent cells (one cell on a drained side).
    double n = 0.0, rho = 0.0, beta = 0.0, u_solid = 0.0, cells = 0.0;
    for (const int c : {face.lo, face.hi}) {
      if (c < 0) continue;
      n += porosity_[c];
      rho += density_[c];
      beta += beta_[c];
      u_solid += face.axis == 0 ? particle_vx_[c] : particle_vy_[c];
      cells += 1.0;
    }
    n /= cells, rho /= cells, beta /= cells, u_solid /= cells;
    // n rho (U - U_old)/dt = -beta (U - u_p) + n rho g - n dp/dx, solved for U (implicit drag).
    // Quasi-steady: the inertia is dropped where the drag can carry the balance (beta > 0).
    const double inertia = params_.fluid_inertia || !(beta > 0.0) ? n * rho / dt : 0.0;
    const double denominator = inertia + beta;
    const double a =
        (inertia * velocity_[f] + beta * u_solid + n * rho * params_.gravity[face.axis]) /
        denominator;
    const double c = pressure_driven ? n / (denominator * face_spacing(face)) : 0.0;
    const double area = (face.axis == 0 ? dy_ : dx_) * thickness_;
    coef_[f] = {a, c, rho * n * area * (a - w), rho * n * area * c};
  }
}

double GridSolver::face_pressure_difference(int f, const std::vector<double>& p) const {
  const Face& face = faces_[f];
  const double boundary = params_.drained_pressure;
  return (face.hi >= 0 ? p[face.hi] : boundary) - (face.lo >= 0 ? p[face.lo] : boundary);
}

double GridSolver::face_flux(int f, const std::vector<double>& p) const {
  if (!faces_[f].active) return 0.0;
  return coef_[f].g - coef_[f].t * face_pressure_difference(f, p);
}

// Newton on R_c(p) = n_c V_c rho(p_c) - m_c^k + dt sum_faces(outflow F(p)) = 0. The fluxes are
// linear in p, so the Jacobian is exact up to the EOS curvature: diag n V rho/K + dt sum T,
// off-diagonal -dt T (symmetric, diagonally dominant: SPD).
void GridSolver::solve_pressure(double dt) {
  newton_pressure_ = pressure_;
  const double fluid_volume_per_n = cell_volume();
  double largest_correction = 0.0;
  for (int iteration = 1; iteration <= kMaxNewtonCorrections; ++iteration) {
    double largest_modulus = 0.0;
    for (std::size_t c = 0; c < mass_.size(); ++c) {
      const double volume = porosity_[c] * fluid_volume_per_n;
      const material::SeawaterEos::State state = eos_.state(newton_pressure_[c]);
      residual_[c] = volume * state.density - mass_[c];
      compressibility_[c] = volume * state.density / state.bulk_modulus;
      largest_modulus = std::max(largest_modulus, state.bulk_modulus);
    }
    for (std::size_t f = 0; f < faces_.size(); ++f) {
      if (!faces_[f].active) continue;
      const double outflow = dt * face_flux(static_cast<int>(f), newton_pressure_);
      if (faces_[f].lo >= 0) residual_[faces_[f].lo] += outflow;
      if (faces_[f].hi >= 0) residual_[faces_[f].hi] -= outflow;
    }
    // The Jacobian depends on p only through n V rho/K, which moves by dp/(A* + p) ~ 3e-3 per
    // MPa: after a small correction the old factorization converges as fast as a new one.
    if (iteration == 1 || largest_correction > kRefactorizeAbove * largest_modulus)
      assemble_and_factorize(dt);
    for (std::size_t c = 0; c < mass_.size(); ++c) correction_[band_index_[c]] = -residual_[c];
    jacobian_.solve(correction_);
    largest_correction = 0.0;
    for (std::size_t c = 0; c < mass_.size(); ++c) {
      const double d = correction_[band_index_[c]];
      newton_pressure_[c] += d;
      largest_correction = std::max(largest_correction, std::abs(d));
    }
    newton_iterations_ = iteration;
    if (largest_correction <= kNewtonTolerance * largest_modulus) break;
  }
}

void GridSolver::assemble_and_factorize(double dt) {
  jacobian_.set_zero();
  for (std::size_t c = 0; c < mass_.size(); ++c) {
    const int row = band_index_[c];
    jacobian_.lower(row, row) = compressibility_[c];
  }
  for (std::size_t f = 0; f < faces_.size(); ++f) {
    const Face& face = faces_[f];
    if (!face.active) continue;
    const double coupling = dt * coef_[f].t;
    const int lo = face.lo >= 0 ? band_index_[face.lo] : -1;
    const int hi = face.hi >= 0 ? band_index_[face.hi] : -1;
    if (lo >= 0) jacobian_.lower(lo, lo) += coupling;
    if (hi >= 0) jacobian_.lower(hi, hi) += coupling;
    if (lo >= 0 && hi >= 0) jacobian_.lower(std::max(lo, hi), std::min(lo, hi)) = -coupling;
  }
  try {
    jacobian_.factorize();
  } catch (const std::runtime_error&) {
    throw std::runtime_error("GridSolver: the pressure system could not be factorized");
  }
}

// Final fluxes of the converged pressure: each face moves dt F from one cell to the other, so the
// total mass of a box with no-flow sides changes only by rounding.
void GridSolver::update_masses_and_velocities(double dt, const std::vector<double>& p) {
  for (std::size_t f = 0; f < faces_.size(); ++f) {
    const Face& face = faces_[f];
    velocity_[f] =
        coef_[f].a - coef_[f].c * (face.active ? face_pressure_difference(int(f), p) : 0.0);
    if (!face.active) continue;
    const double transferred = dt * face_flux(static_cast<int>(f), p);
    if (face.lo >= 0) mass_[face.lo] -= transferred;
    if (face.hi >= 0) mass_[face.hi] += transferred;
  }
  const double volume = cell_volume();
  for (std::size_t c = 0; c < mass_.size(); ++c) {
    density_[c] = mass_[c] / (porosity_[c] * volume);
    pressure_[c] = eos_.pressure(density_[c]);
  }
}

void GridSolver::reset_to_pressure(double pressure) {
  const double rho = eos_.density(pressure);
  const double volume = cell_volume();
  for (std::size_t c = 0; c < mass_.size(); ++c) {
    density_[c] = rho;
    pressure_[c] = pressure;
    mass_[c] = porosity_[c] * volume * rho;
  }
}

// Cell-centred grad p = mean of the two face gradients per axis; a no-flow side contributes
// dp/dn = 0, a drained side the half-cell gradient to p_b. Held uniform (zero) while drained.
void GridSolver::compute_pressure_gradients() {
  if (drained_) {
    std::fill(grad_px_.begin(), grad_px_.end(), 0.0);
    std::fill(grad_py_.begin(), grad_py_.end(), 0.0);
    return;
  }
  // On a no-flow side the fluid is at rest relative to the wall, so its momentum balance there is
  // hydrostatic: dp/dn = rho g_n (0 without gravity). A zero gradient would halve the buoyancy in
  // the cells along the side.
  const auto face_gradient = [&](int f) {
    const Face& face = faces_[f];
    if (face.active) return face_pressure_difference(f, pressure_) / face_spacing(face);
    const int cell = face.lo >= 0 ? face.lo : face.hi;
    return cell >= 0 ? density_[cell] * params_.gravity[face.axis] : 0.0;
  };
  const int x_faces = (nx_ + 1) * ny_;
  for (int iy = 0; iy < ny_; ++iy)
    for (int ix = 0; ix < nx_; ++ix) {
      const int c = cell_index(ix, iy);
      const int left = iy * (nx_ + 1) + ix, bottom = x_faces + iy * nx_ + ix;
      grad_px_[c] = 0.5 * (face_gradient(left) + face_gradient(left + 1));
      grad_py_[c] = 0.5 * (face_gradient(bottom) + face_gradient(bottom + nx_));
    }
}

void GridSolver::set_drained(bool drained, double pressure) {
  drained_ = drained;
  if (!drained) return;
  drained_reset_pressure_ = pressure;
  reset_to_pressure(pressure);
  compute_pressure_gradients();
}

// ---------------------------------------------------------------------------------------------
// Fluid -> particles and queries

double GridSolver::interpolate_cells(const std::vector<double>& field, double x, double y) const {
  return bilinear(field.data(), nx_, linear_weights((x - box_.x_min) / dx_ - 0.5, nx_),
                  linear_weights((y - box_.y_min) / dy_ - 0.5, ny_));
}

std::array<double, 2> GridSolver::fluid_velocity_at(double x, double y) const {
  const double sx = (x - box_.x_min) / dx_, sy = (y - box_.y_min) / dy_;
  return fluid_velocity_between(linear_weights(sx, nx_ + 1), linear_weights(sy, ny_ + 1),
                                linear_weights(sx - 0.5, nx_), linear_weights(sy - 0.5, ny_));
}

// x-faces sit at cell edges in x and cell centres in y; y-faces the other way round.
std::array<double, 2> GridSolver::fluid_velocity_between(const LinearWeights& edge_x,
                                                         const LinearWeights& edge_y,
                                                         const LinearWeights& centre_x,
                                                         const LinearWeights& centre_y) const {
  return {bilinear(velocity_.data(), nx_ + 1, edge_x, centre_y),
          bilinear(velocity_.data() + (nx_ + 1) * ny_, nx_, centre_x, edge_y)};
}

// Per disk, its position in cell units and the interpolation weights once, for its cell, the
// fluid velocity and both gradient components (the same values as cell_of, fluid_velocity_at
// and interpolate_cells, each of which would compute them again). The drag law's parts that
// depend only on the cell are made once per cell (a few per cent of a gridded step: they held
// five of a disk's seven divisions).
void GridSolver::particle_forces(const ParticleView& particles, std::span<double> fx,
                                 std::span<double> fy) {
  const std::size_t count = particles.x.size();
  if (fx.size() < count || fy.size() < count)
    throw std::invalid_argument("GridSolver::particle_forces: force spans too short");
  cell_drag_per_slip_.resize(porosity_.size());
  for (std::size_t c = 0; c < porosity_.size(); ++c)
    cell_drag_per_slip_[c] =
        particle_drag_per_slip(drag_porosity(params_.drag_porosity, porosity_[c]), porosity_[c],
                               density_[c], params_.viscosity, mean_diameter_[c]);
  const std::int64_t n = static_cast<std::int64_t>(count);
#pragma omp parallel for schedule(static) num_threads(thread_team(count))
  for (std::int64_t i = 0; i < n; ++i) { // each disk on its own: the same for any thread count
    const double x = particles.x[i], y = particles.y[i], r = particles.r[i];
    const double sx = (x - box_.x_min) / dx_, sy = (y - box_.y_min) / dy_;
    const int c = cell_index(clamp_to_cell(sx, nx_), clamp_to_cell(sy, ny_));
    const LinearWeights centre_x = linear_weights(sx - 0.5, nx_);
    const LinearWeights centre_y = linear_weights(sy - 0.5, ny_);
    const double volume = std::numbers::pi * r * r * thickness_;
    const auto u = fluid_velocity_between(linear_weights(sx, nx_ + 1), linear_weights(sy, ny_ + 1),
                                          centre_x, centre_y);
    const double slip_x = u[0] - particle_vx_[c], slip_y = u[1] - particle_vy_[c];
    const double slip = std::sqrt(slip_x * slip_x + slip_y * slip_y);
    const ParticleDragPerSlip& k = cell_drag_per_slip_[c];
    // The shares of a cell's drag add up to what the fluid receives (particle_drag_per_slip).
    const double per_volume_and_slip =
        k.split ? k.linear + k.quadratic * slip
                : particle_drag_per_slip_at(drag_porosity(params_.drag_porosity, porosity_[c]),
                                            porosity_[c], density_[c], params_.viscosity,
                                            mean_diameter_[c], slip);
    fx[i] = per_volume_and_slip * slip_x * volume -
            volume * bilinear(grad_px_.data(), nx_, centre_x, centre_y);
    fy[i] = per_volume_and_slip * slip_y * volume -
            volume * bilinear(grad_py_.data(), nx_, centre_x, centre_y);
  }
}

double GridSolver::fluid_mass() const {
  double total = 0.0;
  for (double m : mass_) total += m;
  return total;
}

double GridSolver::mean_pressure() const {
  double weighted = 0.0, weight = 0.0;
  for (std::size_t c = 0; c < pressure_.size(); ++c) {
    weighted += pressure_[c] * porosity_[c];
    weight += porosity_[c];
  }
  return weighted / weight; // cells share one volume, so porosity is the fluid-volume weight
}

double GridSolver::min_pressure() const {
  return *std::min_element(pressure_.begin(), pressure_.end());
}

double GridSolver::max_pressure() const {
  return *std::max_element(pressure_.begin(), pressure_.end());
}

double GridSolver::pressure_at(double x, double y) const {
  return interpolate_cells(pressure_, x, y);
}

void GridSolver::pressure_at_midpoints(std::span<const double> x, std::span<const double> y,
                                       std::span<const std::int32_t> a,
                                       std::span<const std::int32_t> b,
                                       std::span<double> out) const {
  if (b.size() != a.size() || out.size() != a.size())
    throw std::invalid_argument("GridSolver::pressure_at_midpoints: spans differ in length");
  const std::int64_t n = static_cast<std::int64_t>(a.size());
#pragma omp parallel for schedule(static) num_threads(thread_team(x.size()))
  for (std::int64_t k = 0; k < n; ++k) // each point on its own: the same for any thread count
    out[k] = interpolate_cells(pressure_, 0.5 * (x[a[k]] + x[b[k]]), 0.5 * (y[a[k]] + y[b[k]]));
}

} // namespace mhdem::fluid
