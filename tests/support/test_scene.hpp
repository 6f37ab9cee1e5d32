#pragma once
// Scenes built in code for tests: the paper's particle material, walls far away unless set.

#include <cmath>

#include "mhdem/particles_input.hpp"
#include "mhdem/scene.hpp"

namespace mhdem::test {

inline Scene basic_scene(double half_width = 1.0) {
  Scene s;
  s.name = "test";
  s.box = {-half_width, half_width, -half_width, half_width};
  Stage st;
  st.name = "run";
  st.kind = StageKind::relax;
  st.end.duration = 1.0;
  s.stages.push_back(st);
  return s;
}

// Walls driven inwards (x at 0.5 m/s, y at 1 m/s from each side) with local damping until the
// packing reaches `porosity`: a quick dense specimen.
inline Stage compress_stage(double porosity) {
  Stage c;
  c.name = "compress";
  c.kind = StageKind::move_walls;
  c.wall_velocity = {0.5, -0.5, 1.0, -1.0};
  c.local_damping = 0.7;
  c.end.porosity = porosity;
  c.max_steps = 400000;
  return c;
}

inline InitialParticles two_disks(double r1, double r2, double gap) {
  InitialParticles p;
  p.x = {-r1 - 0.5 * gap, r2 + 0.5 * gap};
  p.y = {0.0, 0.0};
  p.r = {r1, r2};
  return p;
}

} // namespace mhdem::test
