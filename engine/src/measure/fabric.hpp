#pragma once
// Contact fabric (physics.md §8, docs/model.md "Measurements"): the rose histogram of
// contact-normal angles theta = atan2(n_y, n_x) mod pi in `bins` equal bins over [0, pi), the
// Satake fabric tensor F_ij = (1/N) sum n_i n_j, its anisotropy a = 2 (F_1 - F_2) and the direction
// of F_1.

#include <array>
#include <span>

#include "mhdem/results.hpp"

namespace mhdem::measure {

// The rose bin of a normal (nx, ny): floor(theta bins / pi), theta = atan2(ny, nx) mod pi.
int rose_bin(double nx, double ny, int bins);

// Eigen-summary of a symmetric 2 x 2 tensor {xx, xy, yx, yy}: a = 2 (F_1 - F_2), and the
// direction of the eigenvector of F_1 in [0, pi) (0 for an isotropic tensor).
struct PrincipalAxes {
  double major = 0.0, minor = 0.0; // F_1 >= F_2
  double direction = 0.0;          // [rad]
};
PrincipalAxes principal_axes(const std::array<double, 4>& f);

// Fabric of the unit normals (nx[k], ny[k]) for which `use[k]` is true (all when `use` is empty).
FabricSet fabric_of(std::span<const double> nx, std::span<const double> ny,
                    std::span<const bool> use, int bins);

// The three fabric sets of a snapshot's disk-disk contacts (j >= 0): all, force-carrying
// (fn != 0), intact bonded pairs.
FabricSnapshot fabric_snapshot(const ContactSnapshot& contacts, int bins);

} // namespace mhdem::measure
