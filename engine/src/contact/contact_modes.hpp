#pragma once
// The vibration modes of a single contact with its dashpots (physics.md §2–3): two touching
// disks of one size, or a disk on a wall. Each mode is one degree of freedom
// x'' = -omega2 x - gamma x'; for equal disks the normal, slip and rolling modes are exactly
// uncoupled (the slip vector (1, -1, r, r) and the rolling vector (0, 0, 1, -1) are orthogonal in
// the inverse mass metric), so these are the pair's exact modes while it sticks.
// Why they matter: the automatic step's t_c = min sqrt(m / sum k), sqrt(I / sum k_rot) sees
// translation and rotation apart, but the slip mode moves both (1/m_slip = 1/m_i + 1/m_j +
// r_i^2/I_i + r_j^2/I_j = 6/m for equal disks): omega t_c = sqrt(3) there, and its shear dashpot
// has sqrt(3) times the pair's damping ratio.

#include <vector>

#include "contact/contact_parameters.hpp"

namespace mhdem::contact {

enum class ContactKind { disk_pair, disk_wall };

struct ContactMode {
  const char* name; // "normal", "slip", "rolling"
  ContactKind kind; // which single-contact configuration it belongs to
  double omega2;    // spring / modal mass [1/s^2]
  double gamma;     // dashpot / modal mass [1/s] (2 zeta omega)
};

// What the scene lets act: tangential springs exist only where some stage has friction (a
// frictionless contact carries no shear force), rolling springs with the rolling_resistance
// effect. local_damping: the largest alpha of the stages. The non-viscous local damping
// F <- F - alpha |F| sign(v) makes every force (1 + alpha) times stronger while it opposes the
// motion, half of each oscillation, and that half sets velocity Verlet's limit: 2 / (omega
// sqrt(1 + alpha)) for a spring (measured with the engine at alpha 0.7: stable at 0.75, unstable
// at 0.78 of 2 / omega, predicted 0.767; StableStep.LocalDamping... checks 0.95 and 1.05 of it).
// So the modes carry (1 + alpha) K and (1 + alpha) c.
struct ContactModeEffects {
  bool pair_friction = true;
  bool wall_friction = false;
  bool rolling = false;
  double local_damping = 0.0;
};

// The modes of two touching disks of mass m, moment of inertia I and radius r each (springs on
// the stiffer unloading branch K_un, dashpots of pair_dashpots), and of one such disk on a wall.
std::vector<ContactMode> single_contact_modes(const ContactParameters& k, double mass,
                                              double inertia, double radius,
                                              const ContactModeEffects& effects);

} // namespace mhdem::contact
