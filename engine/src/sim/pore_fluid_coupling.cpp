#include "sim/pore_fluid_coupling.hpp"

#include <algorithm>

namespace mhdem {

namespace {

fluid::ParticleView view(const ParticleSet& p) {
  return {p.x, p.y, p.r, p.vx, p.vy};
}

fluid::GridBox grid_box(const Walls& w) {
  return {w.position[kLeft], w.position[kRight], w.position[kBottom], w.position[kTop], w.velocity};
}

} // namespace

PoreFluidCoupling::PoreFluidCoupling(const Scene& scene, const ParticleSet& particles,
                                     const Walls& walls, double solid_area)
    : mode_(scene.fluid.mode)
    , boundary_mode_(scene.fluid.boundary)
    , sides_(scene.fluid.grid.sides)
    , drained_side_pressure_(scene.fluid.grid.drained_pressure)
    , p0_(scene.fluid.pressure)
    , lz_(scene.thickness)
    , interval_(scene.fluid.coupling_interval > 0 ? scene.fluid.coupling_interval : 1)
    , eos_(scene.fluid.eos) {
  if (mode_ == FluidMode::lumped) lumped_.emplace(eos_, p0_, (walls.area() - solid_area) * lz_);
  if (mode_ == FluidMode::grid) {
    GridFluidParameters g = scene.fluid.grid;
    g.gravity = scene.effects.gravity ? scene.gravity : std::array<double, 2>{0.0, 0.0};
    grid_ =
        std::make_unique<fluid::GridSolver>(g, eos_, lz_, grid_box(walls), view(particles), p0_);
    fx_.assign(particles.size(), 0.0);
    fy_.assign(particles.size(), 0.0);
  }
}

PoreFluidCoupling::PoreFluidCoupling(const PoreFluidCoupling& o)
    : mode_(o.mode_)
    , boundary_mode_(o.boundary_mode_)
    , sides_(o.sides_)
    , drained_side_pressure_(o.drained_side_pressure_)
    , p0_(o.p0_)
    , lz_(o.lz_)
    , interval_(o.interval_)
    , pending_elapsed_(o.pending_elapsed_)
    , eos_(o.eos_)
    , lumped_(o.lumped_)
    , grid_(o.grid_ ? std::make_unique<fluid::GridSolver>(*o.grid_) : nullptr)
    , boundary_(o.boundary_)
    , fx_(o.fx_)
    , fy_(o.fy_) {}

void PoreFluidCoupling::set_drained(bool drained) {
  if (lumped_) lumped_->set_drained(drained, p0_);

  if (grid_) grid_->set_drained(drained, p0_);
}

bool PoreFluidCoupling::drained() const {
  if (lumped_) return lumped_->drained();
  if (grid_) return grid_->drained();
  return true;
}

void PoreFluidCoupling::update(const ParticleSet& particles, const Walls& walls,
                               const std::array<contact::WallContacts, kWallCount>& candidates,
                               double solid_area, double mean_diameter, double elapsed) {
  begin_update(particles, walls, elapsed);
  solve_update(particles);
  finish_update(particles, walls, candidates, solid_area, mean_diameter);
}

void PoreFluidCoupling::begin_update(const ParticleSet& particles, const Walls& walls,
                                     double elapsed) {
  pending_elapsed_ = elapsed;
  if (grid_ && elapsed > 0.0) grid_->prepare_advance(elapsed, grid_box(walls), view(particles));
}

void PoreFluidCoupling::solve_update(const ParticleSet& particles) {
  if (grid_ && pending_elapsed_ > 0.0) grid_->complete_advance(pending_elapsed_, view(particles));
}

void PoreFluidCoupling::finish_update(
    const ParticleSet& particles, const Walls& walls,
    const std::array<contact::WallContacts, kWallCount>& candidates, double solid_area,
    double mean_diameter) {
  if (mode_ == FluidMode::none) return;
  if (lumped_) lumped_->update((walls.area() - solid_area) * lz_);
  if (grid_) grid_->particle_forces(view(particles), fx_, fy_);
  if (boundary_mode_ == BoundaryPressureMode::particles)
    boundary_.find_chains(particles, walls, candidates, mean_diameter);
}

void PoreFluidCoupling::add_wall_pressure(Walls& walls) const {
  if (mode_ == FluidMode::none || boundary_mode_ != BoundaryPressureMode::walls) return;
  for (int w = 0; w < kWallCount; ++w) {
    const double length = kWallIsVertical[w] ? walls.height() : walls.width();
    double p = mean_pressure();
    if (grid_ && sides_[w] == SideCondition::drained) {
      p = drained_side_pressure_; // a drained side holds p_b at the wall
    } else if (grid_) {           // the mean pressure along the wall, from the adjacent cells
      const int samples = kWallIsVertical[w] ? grid_->ny() : grid_->nx();
      const double start = kWallIsVertical[w] ? walls.position[kBottom] : walls.position[kLeft];
      double sum = 0.0;
      for (int k = 0; k < samples; ++k) {
        const double along = start + (k + 0.5) * length / samples;
        sum += kWallIsVertical[w] ? grid_->pressure_at(walls.position[w], along)
                                  : grid_->pressure_at(along, walls.position[w]);
      }
      p = sum / samples;
    }
    walls.force[w] += p * length * lz_;
  }
}

void PoreFluidCoupling::add_forces(ParticleSet& particles, const Walls& walls) const {
  if (mode_ == FluidMode::none) return;
  const bool chains = boundary_mode_ == BoundaryPressureMode::particles;
  if (lumped_) {
    const double p = lumped_->pressure();
    if (chains) boundary_.apply(particles, walls, lz_, [p](int, std::int32_t) { return p; });
    return;
  }
  const std::size_t n = particles.size();
  for (std::size_t i = 0; i < n; ++i) {
    particles.fx[i] += fx_[i];
    particles.fy[i] += fy_[i];
  }
  if (!chains) return;
  // The pressure of the cell next to the wall at the disk's position along the wall.
  const fluid::GridSolver& g = *grid_;
  boundary_.apply(particles, walls, lz_, [&](int w, std::int32_t i) {
    return kWallIsVertical[w] ? g.pressure_at(walls.position[w], particles.y[i])
                              : g.pressure_at(particles.x[i], walls.position[w]);
  });
}

double PoreFluidCoupling::mean_pressure() const {
  if (lumped_) return lumped_->pressure();
  if (grid_) return grid_->mean_pressure();
  return p0_;
}
double PoreFluidCoupling::min_pressure() const {
  return grid_ ? grid_->min_pressure() : mean_pressure();
}
double PoreFluidCoupling::max_pressure() const {
  return grid_ ? grid_->max_pressure() : mean_pressure();
}
double PoreFluidCoupling::fluid_mass() const {
  if (lumped_) return lumped_->fluid_mass();
  if (grid_) return grid_->fluid_mass();
  return 0.0;
}
double PoreFluidCoupling::bulk_modulus() const {
  return eos_.bulk_modulus(mean_pressure());
}
double PoreFluidCoupling::pressure_at(double x, double y) const {
  return grid_ ? grid_->pressure_at(x, y) : mean_pressure();
}

} // namespace mhdem
