#pragma once
// Averaged pure rotation rate (APR, physics.md §8, reconstruction after Jiang, Yu & Harris 2006):
// per disk-disk contact the rotation rate omega_c = (R_i w_i + R_j w_j) / (R_i + R_j), the part of
// the contact slip rate that rotates the branch vector rigidly; over a region
// APR = sum_c (R_i w_i + R_j w_j) / sum_c (R_i + R_j), over the contacts whose contact point lies
// in it. Zero for gear-like rolling (R_i w_i = -R_j w_j), Omega for a rigid rotation Omega.

#include "mhdem/results.hpp"

namespace mhdem::measure {

inline double pure_rotation_rate(double ri, double wi, double rj, double wj) {
  return (ri * wi + rj * wj) / (ri + rj);
}

// APR, contact count and area-weighted disk spin on nx x ny cells over the wall box of `s`
// (row-major, ix fastest, row 0 at the bottom). Contact point of a disk-disk contact:
// x_i + (R_i - overlap / 2) n. A disk or contact point outside the box counts in the nearest cell.
AprSnapshot apr_map(const Snapshot& s, int nx, int ny);

} // namespace mhdem::measure
