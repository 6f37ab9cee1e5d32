#include "core/timestep.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace mhdem {

double characteristic_time(const ParticleSet& p, const DiskStiffness& s, double fallback_k,
                           double fallback_krot) {
  double t = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double k = s.translational[i] > 0.0 ? s.translational[i] : fallback_k;
    const double kr = s.rotational[i] > 0.0 ? s.rotational[i] : fallback_krot;
    t = std::min(t, std::sqrt(p.mass[i] / k));
    if (kr > 0.0) t = std::min(t, std::sqrt(1.0 / (p.inv_inertia[i] * kr)));
  }
  return t;
}

} // namespace mhdem
