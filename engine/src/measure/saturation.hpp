#pragma once
// S_MH from the intact bonds, paper Eq. 28 (physics.md §5.4):
// S_MH = (1 + e_p)/(e_p A) sum A_b + S_MH0 = sum A_b / A_v + S_MH0, A_v = A n (pore area).

#include <span>

namespace mhdem::measure {

// `box_area` A of the wall box, `porosity` n = e_p / (1 + e_p); 0 bonds give S_MH0.
double saturation_from_bonds(std::span<const double> bond_areas, double box_area, double porosity,
                             double threshold_saturation);

} // namespace mhdem::measure
