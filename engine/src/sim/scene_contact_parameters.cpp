#include "sim/scene_contact_parameters.hpp"

#include "contact/restitution.hpp"

namespace mhdem {

contact::ContactParameters scene_contact_parameters(const Scene& s) {
  contact::ContactParameters k;
  k.kn = s.particle.kn;
  k.kun = s.particle.kn / s.particle.kn_over_kun;
  k.ks = s.particle.ks;
  k.friction = s.particle.friction;
  k.rolling_beta = s.particle.rolling_beta;
  k.damping_ratio =
      s.effects.viscous_damping ? contact::damping_ratio(s.damping, s.particle.kn_over_kun) : 0.0;
  k.wall_kn = s.wall.kn;
  k.wall_ks = s.wall.ks;
  k.wall_friction = s.wall.friction;
  k.bond_friction = s.mh.friction;
  return k;
}

} // namespace mhdem
