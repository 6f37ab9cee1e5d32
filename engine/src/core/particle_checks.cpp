#include "core/particle_checks.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <sstream>
#include <vector>

namespace mhdem {

namespace {
constexpr double kMaxWallOverlap = 0.05; // fraction of the radius
}

std::string check_particles(const InitialParticles& p, const Box& box) {
  std::ostringstream out;
  out.precision(6);
  if (p.size() == 0) return "expected at least one disk, got none";
  for (std::size_t k = 0; k < p.size(); ++k) {
    if (!std::isfinite(p.x[k]) || !std::isfinite(p.y[k]) || !std::isfinite(p.r[k]) ||
        p.r[k] <= 0.0) {
      out << "expected finite centres and positive radii, got disk " << k << " at (" << p.x[k]
          << ", " << p.y[k] << ") with r = " << p.r[k];
      return out.str();
    }
    // A packing taken from a compressed sample presses into its walls by a small overlap.
    const double inside = p.r[k] * (1.0 - kMaxWallOverlap);
    if (p.x[k] - inside < box.x_min || p.x[k] + inside > box.x_max || p.y[k] - inside < box.y_min ||
        p.y[k] + inside > box.y_max) {
      out << "expected every disk inside the walls (overlap below 5 % of r) [" << box.x_min << ", "
          << box.x_max << "] x [" << box.y_min << ", " << box.y_max << "], got disk " << k
          << " at (" << p.x[k] << ", " << p.y[k] << ") with r = " << p.r[k];
      return out.str();
    }
  }
  std::vector<std::size_t> order(p.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return p.x[a] < p.x[b] || (p.x[a] == p.x[b] && p.y[a] < p.y[b]);
  });
  for (std::size_t k = 1; k < order.size(); ++k) {
    const std::size_t a = order[k - 1], b = order[k];
    if (p.x[a] == p.x[b] && p.y[a] == p.y[b]) {
      out << "expected distinct disk centres, got disks " << a << " and " << b << " both at ("
          << p.x[a] << ", " << p.y[a] << ")";
      return out.str();
    }
  }
  return "";
}

} // namespace mhdem
