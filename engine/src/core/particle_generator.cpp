#include "core/particle_generator.hpp"

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>
#include <vector>

namespace mhdem {

namespace {

class PlacementGrid {
public:
  PlacementGrid(const Box& box, double cell)
      : box_(box)
      , h_(cell) {
    nx_ = std::max(1, static_cast<int>((box.x_max - box.x_min) / h_) + 1);
    ny_ = std::max(1, static_cast<int>((box.y_max - box.y_min) / h_) + 1);
    cells_.resize(static_cast<std::size_t>(nx_) * ny_);
  }
  bool overlaps(double x, double y, double r, const InitialParticles& p) const {
    const int cx = cx_of(x), cy = cy_of(y);
    for (int yy = std::max(cy - 1, 0); yy <= std::min(cy + 1, ny_ - 1); ++yy)
      for (int xx = std::max(cx - 1, 0); xx <= std::min(cx + 1, nx_ - 1); ++xx)
        for (std::size_t k : cells_[static_cast<std::size_t>(yy) * nx_ + xx]) {
          const double dx = p.x[k] - x, dy = p.y[k] - y, rr = p.r[k] + r;
          if (dx * dx + dy * dy < rr * rr) return true;
        }
    return false;
  }
  void add(double x, double y, std::size_t k) {
    cells_[static_cast<std::size_t>(cy_of(y)) * nx_ + cx_of(x)].push_back(k);
  }

private:
  int cx_of(double x) const {
    return std::clamp(static_cast<int>((x - box_.x_min) / h_), 0, nx_ - 1);
  }
  int cy_of(double y) const {
    return std::clamp(static_cast<int>((y - box_.y_min) / h_), 0, ny_ - 1);
  }
  Box box_;
  double h_;
  int nx_ = 1, ny_ = 1;
  std::vector<std::vector<std::size_t>> cells_;
};

} // namespace

InitialParticles generate_particles(const ParticleSource& s, const Box& box, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::vector<double> radii(static_cast<std::size_t>(s.count));
  for (double& r : radii) r = 0.5 * (s.d_min + (s.d_max - s.d_min) * unit_uniform(rng));
  std::sort(radii.begin(), radii.end(), std::greater<>());
  return place_disks(radii, box, rng);
}

InitialParticles place_disks(const std::vector<double>& radii, const Box& box,
                             std::mt19937_64& rng) {
  double d_max = 0.0;
  for (double r : radii) d_max = std::max(d_max, 2.0 * r);
  InitialParticles p;
  p.x.reserve(radii.size());
  p.y.reserve(radii.size());
  p.r.reserve(radii.size());
  PlacementGrid grid(box, d_max);
  constexpr int kAttempts = 20000;
  for (std::size_t k = 0; k < radii.size(); ++k) {
    const double r = radii[k];
    const double w = box.x_max - box.x_min - 2.0 * r, h = box.y_max - box.y_min - 2.0 * r;
    bool placed = false;
    for (int attempt = 0; attempt < kAttempts && !placed && w > 0.0 && h > 0.0; ++attempt) {
      const double x = box.x_min + r + w * unit_uniform(rng);
      const double y = box.y_min + r + h * unit_uniform(rng);
      if (grid.overlaps(x, y, r, p)) continue;
      grid.add(x, y, p.r.size());
      p.x.push_back(x);
      p.y.push_back(y);
      p.r.push_back(r);
      placed = true;
    }
    if (!placed)
      throw std::runtime_error("could not place disk " + std::to_string(k + 1) + " of " +
                               std::to_string(radii.size()) + " without overlap after " +
                               std::to_string(kAttempts) +
                               " attempts: enlarge the walls or lower particles.count");
  }
  return p;
}

} // namespace mhdem
