#pragma once
// The contact laws' parameters of a scene: its particle, wall and MH materials, and the dashpots'
// damping ratio when the scene declares viscous damping.

#include "contact/contact_parameters.hpp"
#include "mhdem/scene.hpp"

namespace mhdem {

contact::ContactParameters scene_contact_parameters(const Scene& s);

} // namespace mhdem
