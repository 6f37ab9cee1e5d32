#include "sim/checkpoint_state.hpp"

#include "fluid/boundary_pressure.hpp"
#include "fluid/grid_solver.hpp"
#include "fluid/lumped_undrained.hpp"
#include "sim/pore_fluid_coupling.hpp"
#include "sim/simulation.hpp"

namespace mhdem {

namespace {

void state(Archive& a, contact::ContactWork& w) {
  a(w.fn_damp);
  a(w.fs_damp);
  a(w.m_damp);
  a(w.slip);
  a(w.hysteresis);
  a(w.kink);
}

void state(Archive& a, ParticleSet& p) {
  a(p.id);
  for (auto* v : {&p.x, &p.y, &p.vx, &p.vy, &p.omega, &p.fx, &p.fy, &p.torque, &p.r, &p.mass,
                  &p.inv_mass, &p.inv_inertia})
    a(*v);
}

void state(Archive& a, contact::ContactStore& c) {
  a(c.i);
  a(c.j);
  a(c.bonded_count);
  a(c.history.shear_force);
  a(c.history.rolling_moment);
  a(c.history.delta_max);
  a(c.history.bond_broken);
  a(c.load);
  for (auto* v : {&c.normal_force, &c.shear_force_total, &c.moment_total}) a(*v);
  state(a, c.work);
  a(c.pairs_of_particle_offset);
  a(c.pairs_of_particle);
}

void state(Archive& a, contact::WallContacts& w) {
  a(w.particle);
  a(w.shear_force);
  a(w.normal_force);
  a(w.shear_force_total);
  state(a, w.work);
}

void state(Archive& a, contact::BondStore& b) {
  a(b.i);
  a(b.j);
  for (auto* v : {&b.kn, &b.ks, &b.kr, &b.width, &b.mean_thickness, &b.min_thickness, &b.area,
                  &b.shear_factor, &b.rolling_factor, &b.normal_displacement, &b.shear_force,
                  &b.moment, &b.normal_force, &b.normal_strain_rate, &b.shear_strain_rate,
                  &b.fn_damp, &b.fs_damp, &b.m_damp})
    a(*v);
  a(b.load);
  a(b.broke);
  b.derive(); // after a read; a no-op in effect after a write
  a(b.breaks);
  a(b.activated);
}

void state(Archive& a, ForceChainSnapshot& f) {
  a(f.i);
  a(f.j);
  for (auto* v : {&f.xi, &f.yi, &f.xj, &f.yj, &f.fn, &f.fs}) a(*v);
  a(f.bonded);
}

void state(Archive& a, FabricSet& f) {
  a(f.counts);
  a(f.tensor);
  a(f.anisotropy);
  a(f.principal_direction);
  a(f.contacts);
}

void state(Archive& a, FabricSnapshot& f) {
  a(f.bins);
  state(a, f.all);
  state(a, f.force);
  state(a, f.bonded);
}

void state(Archive& a, AprSnapshot& s) {
  a(s.nx);
  a(s.ny);
  a(s.rate);
  a(s.count);
  a(s.spin);
}

template <class T> void io_optional(Archive& a, std::optional<T>& o) {
  bool has = o.has_value();
  a(has);
  if (a.loading()) {
    if (has)
      o.emplace();
    else
      o.reset();
  }
  if (has) state(a, *o);
}

enum class Call : std::uint8_t { series = 1, snapshot = 2, summary = 3, table = 4 };

} // namespace

void snapshot_state(Archive& a, Snapshot& s) {
  a(s.label);
  a(s.stage);
  a(s.time);
  a(s.step);
  ParticleSnapshot& p = s.particles;
  a(p.id);
  for (auto* v : {&p.x, &p.y, &p.r, &p.vx, &p.vy, &p.omega, &p.fx, &p.fy, &p.torque}) a(*v);
  ContactSnapshot& c = s.contacts;
  a(c.i);
  a(c.j);
  for (auto* v : {&c.fn, &c.fs, &c.moment, &c.overlap, &c.nx, &c.ny}) a(*v);
  a(c.bonded);
  BondSnapshot& b = s.bonds;
  a(b.i);
  a(b.j);
  for (auto* v : {&b.fn, &b.fs, &b.moment, &b.width, &b.thickness, &b.normal_strain_rate,
                  &b.shear_strain_rate})
    a(*v);
  a(s.fluid.nx);
  a(s.fluid.ny);
  a(s.fluid.pressure);
  a(s.fluid.porosity);
  a(s.walls);
  a(s.axial_strain);
  a(s.q);
  io_optional(a, s.force_chains);
  io_optional(a, s.fabric);
  io_optional(a, s.apr);
}

void CheckpointAccess::io(Archive& a, Simulation& s) {
  state(a, s.particles);
  a(s.walls);
  state(a, s.pairs);
  for (auto& w : s.wall_contacts) state(a, w);
  state(a, s.bonds);
  a(s.energy);
  a(s.servo);
  a(s.time);
  a(s.step_count);
  a(s.rebuild_count);
  a(s.lz_);
  a(s.density_);
  a(s.dt_);
  a(s.safety_);
  a(s.skin_);
  a(s.local_damping_);
  a(s.automatic_);
  a(s.rolling_);
  a(s.params_);
  a(s.bond_law_);
  a(s.water_pressure_);
  a(s.solid_area_);
  a(s.mean_diameter_);
  bool fluid = s.fluid_.has_value();
  a(fluid);
  if (fluid != s.fluid_.has_value())
    throw std::runtime_error("checkpoint state: the pore fluid effect differs from the scene's");
  if (fluid) io(a, *s.fluid_);
  a(s.gravity_on_);
  a(s.gravity_);
  a(s.fluid_time_);
  a(s.bond_water_pressure_);
  a(s.x_at_build_);
  a(s.y_at_build_);
  a(s.wall_at_build_);
  a(s.wall_contact_force_);
  a(s.wall_spring_force_);
  a(s.wall_spring_force_before_);
  a(s.fluid_fx_);
  a(s.fluid_fy_);
  a(s.damping_fx_);
  a(s.damping_fy_);
  a(s.damping_t_);
}

void CheckpointAccess::io(Archive& a, PoreFluidCoupling& f) {
  a(f.drained_side_pressure_);
  a(f.p0_);
  a(f.lz_);
  a(f.interval_);
  bool lumped = f.lumped_.has_value(), grid = f.grid_ != nullptr;
  a(lumped);
  a(grid);
  if (lumped != f.lumped_.has_value() || grid != (f.grid_ != nullptr))
    throw std::runtime_error("checkpoint state: the fluid mode differs from the scene's");
  if (lumped) io(a, *f.lumped_);
  if (grid) io(a, *f.grid_);
  io(a, f.boundary_);
  a(f.fx_);
  a(f.fy_);
}

void CheckpointAccess::io(Archive& a, fluid::GridSolver& g) {
  a(g.thickness_);
  a(g.nx_);
  a(g.ny_);
  a(g.box_);
  a(g.dx_);
  a(g.dy_);
  a(g.drained_);
  a(g.drained_reset_pressure_);
  a(g.overall_mean_diameter_);
  a(g.newton_iterations_);
  for (auto* v : {&g.mass_, &g.pressure_, &g.density_, &g.porosity_, &g.particle_volume_,
                  &g.particle_vx_, &g.particle_vy_, &g.diameter_sum_, &g.particle_count_,
                  &g.mean_diameter_, &g.beta_, &g.grad_px_, &g.grad_py_, &g.newton_pressure_,
                  &g.residual_, &g.compressibility_, &g.velocity_})
    a(*v);
  a(g.faces_);
  a(g.coef_);
  // The pressure Jacobian is refilled and factorized at the first Newton iteration of every
  // advance, and correction_ is overwritten before use: neither carries state between steps.
}

void CheckpointAccess::io(Archive& a, fluid::LumpedUndrained& l) {
  a(l.drained_);
  a(l.drained_pressure_);
  a(l.pressure_);
  a(l.mass_);
}

void CheckpointAccess::io(Archive& a, fluid::BoundaryPressure& b) {
  a(b.gap_fraction_);
  for (auto& c : b.chains_) {
    a(c.particle);
    a(c.length);
  }
}

// ---- journal -------------------------------------------------------------------------------

void JournalSink::append_series(const std::vector<double>& row) {
  inner_.append_series(row);
  if (!record_) return;
  Archive a = Archive::saver();
  Call c = Call::series;
  a(c);
  a(const_cast<std::vector<double>&>(row));
  append(a);
}

void JournalSink::write_snapshot(const Snapshot& snapshot) {
  inner_.write_snapshot(snapshot);
  if (!record_) return;
  Archive a = Archive::saver();
  Call c = Call::snapshot;
  a(c);
  snapshot_state(a, const_cast<Snapshot&>(snapshot));
  append(a);
}

void JournalSink::set_summary(const std::string& key, double value) {
  inner_.set_summary(key, value);
  if (!record_) return;
  Archive a = Archive::saver();
  Call c = Call::summary;
  a(c);
  a(const_cast<std::string&>(key));
  a(value);
  append(a);
}

void JournalSink::write_table(const std::string& name, const std::vector<TableColumn>& columns) {
  inner_.write_table(name, columns);
  if (!record_) return;
  Archive a = Archive::saver();
  Call c = Call::table;
  a(c);
  a(const_cast<std::string&>(name));
  std::uint64_t n = columns.size();
  a(n);
  for (const TableColumn& col : columns) {
    a(const_cast<std::string&>(col.name));
    a(const_cast<std::string&>(col.unit));
    a(const_cast<std::string&>(col.description));
    a(const_cast<std::vector<double>&>(col.values));
  }
  append(a);
}

void JournalSink::replay(const std::string& journal) {
  Archive a = Archive::loader(journal);
  while (!a.exhausted()) {
    Call c{};
    a(c);
    switch (c) {
    case Call::series: {
      std::vector<double> row;
      a(row);
      inner_.append_series(row);
      break;
    }
    case Call::snapshot: {
      Snapshot s;
      snapshot_state(a, s);
      inner_.write_snapshot(s);
      break;
    }
    case Call::summary: {
      std::string key;
      double value = 0.0;
      a(key);
      a(value);
      inner_.set_summary(key, value);
      break;
    }
    case Call::table: {
      std::string name;
      std::uint64_t n = 0;
      a(name);
      a(n);
      std::vector<TableColumn> columns(static_cast<std::size_t>(n));
      for (TableColumn& col : columns) {
        a(col.name);
        a(col.unit);
        a(col.description);
        a(col.values);
      }
      inner_.write_table(name, columns);
      break;
    }
    default:
      throw std::runtime_error("checkpoint journal: unknown record");
    }
  }
  if (record_) journal_ = journal;
}

} // namespace mhdem
