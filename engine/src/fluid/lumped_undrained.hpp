#pragma once
// One pore pressure for the whole sample (physics.md §6.7, the default for cyclic tests): the
// fluid mass in the current pore volume (box minus disks) sets the density, Li's state equation
// the pressure. Drained stages hold p0 and let the mass follow the pore volume.

#include "material/seawater_eos.hpp"

namespace mhdem {
struct CheckpointAccess; // sim/checkpoint_state.hpp: saves and restores the private state
}

namespace mhdem::fluid {

class LumpedUndrained {
public:
  LumpedUndrained(const material::SeawaterEos& eos, double pressure, double pore_volume);

  // Undrained: the mass is kept and the pressure follows the volume; drained: p = `pressure`.
  void set_drained(bool drained, double pressure);
  bool drained() const { return drained_; }
  void update(double pore_volume); // [m^3]

  double pressure() const { return pressure_; }
  double fluid_mass() const { return mass_; } // [kg]
  double bulk_modulus() const { return eos_.bulk_modulus(pressure_); }

private:
  friend struct ::mhdem::CheckpointAccess;
  material::SeawaterEos eos_;
  bool drained_ = true;
  double drained_pressure_ = 0.0;
  double pressure_ = 0.0;
  double mass_ = 0.0;
};

} // namespace mhdem::fluid
