#pragma once
// Physics.md §1.2: the relative motion of two disks at a contact, shared by the pair and bond
// force passes (scalar and vectorised: one set of expressions, so they round alike).

#include <cmath>

namespace mhdem::contact {

struct PairKinematics {
  double d;              // centre distance [m]
  double nx, ny, tx, ty; // unit normal (i -> j) and tangent (normal rotated +90 degrees)
  double approach_rate;  // normal relative velocity, + closing [m/s]
  double slip_rate;      // tangential relative velocity at the contact point [m/s]
};

// dx, dy: x_j - x_i; dvx, dvy: v_i - v_j; w, r: spins and radii of i and j.
inline PairKinematics pair_kinematics(double dx, double dy, double d2, double dvx, double dvy,
                                      double wi, double wj, double ri, double rj) {
  PairKinematics k;
  k.d = std::sqrt(d2);
  k.nx = dx / k.d;
  k.ny = dy / k.d;
  k.tx = -k.ny;
  k.ty = k.nx;
  k.approach_rate = dvx * k.nx + dvy * k.ny;
  k.slip_rate = dvx * k.tx + dvy * k.ty + wi * ri + wj * rj;
  return k;
}

} // namespace mhdem::contact
