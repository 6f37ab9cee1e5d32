#include "measure/saturation.hpp"

namespace mhdem::measure {

double saturation_from_bonds(std::span<const double> bond_areas, double box_area, double porosity,
                             double threshold_saturation) {
  double area = 0.0;
  for (double a : bond_areas) area += a;
  return area / (box_area * porosity) + threshold_saturation;
}

} // namespace mhdem::measure
