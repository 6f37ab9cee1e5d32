#pragma once
// Pure functions: what is drawn, computed from a frame when the file did not record it.

#include <string>
#include <vector>

#include "result.hpp"

namespace mhdem::render {

// Contact point of particle (x, y) on wall w (0 left, 1 right, 2 bottom, 3 top).
void wall_point(const std::array<double, 4>& wall, int w, double x, double y, double& px,
                double& py);

// Force chains from contacts + particles + walls: one chain per contact with fn != 0 (the
// /force_chains rule), centres for disk-disk, the contact point on the wall for disk-wall.
std::vector<Chain> chains_from_contacts(const Frame& f);
// /force_chains when recorded, else chains_from_contacts.
std::vector<Chain> chains_of(const Frame& f);

// Fabric of unit normals: counts of theta = atan2(ny, nx) mod pi in `bins` bins over [0, pi),
// F_ij = (1/N) sum n_i n_j, a = 2 (F1 - F2), direction of F1 in [0, pi).
Fabric fabric_from_normals(const std::vector<double>& nx, const std::vector<double>& ny, int bins);
// set: all (disk-disk contacts), force (fn != 0), bonded (bonded == 1).
Fabric fabric_from_contacts(const Frame& f, const std::string& set, int bins);
// /fabric/<set> when recorded, else fabric_from_contacts with 18 bins.
Fabric fabric_of(const Frame& f, const std::string& set);

// APR per cell: sum (R_i w_i + R_j w_j) / sum (R_i + R_j) over disk-disk contacts whose contact
// point lies in the cell (NaN for none).
Grid apr_from_contacts(const Frame& f, int nx, int ny);
// /apr/rate when recorded, else the fluid grid's cells, else 15 x 30.
Grid apr_of(const Frame& f);

// |u| of each particle of f relative to ref, matched by id (NaN for ids not in ref).
std::vector<double> displacement(const Frame& f, const Frame& ref);
// Broken bonds per particle up to f.time.
std::vector<double> breakage(const Frame& f, const std::vector<BondBreak>& breaks);

// Per-particle Love-Weber stress sigma = (1/V) sum x_c (x) f_c, V = pi r^2 L_z, as xx, yy, xy
// (compression negative, the continuum sign), 3 values per particle.
std::vector<double> particle_stress(const Frame& f, double thickness);

} // namespace mhdem::render
