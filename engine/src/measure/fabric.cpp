#include "measure/fabric.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <numbers>
#include <vector>

namespace mhdem::measure {

int rose_bin(double nx, double ny, int bins) {
  double theta = std::atan2(ny, nx);
  if (theta < 0.0) theta += std::numbers::pi;
  if (theta >= std::numbers::pi) theta -= std::numbers::pi; // atan2 = pi exactly (ny = +0, nx < 0)
  const int b = static_cast<int>(std::floor(theta * bins / std::numbers::pi));
  return std::clamp(b, 0, bins - 1);
}

PrincipalAxes principal_axes(const std::array<double, 4>& f) {
  const double xx = f[0], xy = 0.5 * (f[1] + f[2]), yy = f[3];
  const double mean = 0.5 * (xx + yy);
  const double radius = std::hypot(0.5 * (xx - yy), xy);
  PrincipalAxes p;
  p.major = mean + radius;
  p.minor = mean - radius;
  double dir = radius > 0.0 ? 0.5 * std::atan2(2.0 * xy, xx - yy) : 0.0;
  if (dir < 0.0) dir += std::numbers::pi;
  if (dir >= std::numbers::pi) dir -= std::numbers::pi;
  p.direction = dir;
  return p;
}

FabricSet fabric_of(std::span<const double> nx, std::span<const double> ny,
                    std::span<const bool> use, int bins) {
  FabricSet s;
  s.counts.assign(static_cast<std::size_t>(bins), 0.0);
  double xx = 0.0, xy = 0.0, yy = 0.0;
  for (std::size_t k = 0; k < nx.size(); ++k) {
    if (!use.empty() && !use[k]) continue;
    s.counts[static_cast<std::size_t>(rose_bin(nx[k], ny[k], bins))] += 1.0;
    xx += nx[k] * nx[k];
    xy += nx[k] * ny[k];
    yy += ny[k] * ny[k];
    ++s.contacts;
  }
  if (s.contacts == 0) return s;
  const double inv = 1.0 / static_cast<double>(s.contacts);
  s.tensor = {xx * inv, xy * inv, xy * inv, yy * inv};
  const PrincipalAxes p = principal_axes(s.tensor);
  s.anisotropy = 2.0 * (p.major - p.minor);
  s.principal_direction = p.direction;
  return s;
}

FabricSnapshot fabric_snapshot(const ContactSnapshot& c, int bins) {
  std::vector<double> nx, ny;
  std::vector<char> force, bonded;
  for (std::size_t k = 0; k < c.i.size(); ++k) {
    if (c.j[k] < 0) continue; // disk-wall
    nx.push_back(c.nx[k]);
    ny.push_back(c.ny[k]);
    force.push_back(c.fn[k] != 0.0);
    bonded.push_back(!c.bonded.empty() && c.bonded[k] == 1);
  }
  // std::vector<bool> has no contiguous storage: copy into bool arrays for the spans.
  const std::size_t n = nx.size();
  std::unique_ptr<bool[]> f(new bool[n ? n : 1]), b(new bool[n ? n : 1]);
  for (std::size_t k = 0; k < n; ++k) {
    f[k] = force[k] != 0;
    b[k] = bonded[k] != 0;
  }
  FabricSnapshot s;
  s.bins = bins;
  s.all = fabric_of(nx, ny, {}, bins);
  s.force = fabric_of(nx, ny, std::span<const bool>(f.get(), n), bins);
  s.bonded = fabric_of(nx, ny, std::span<const bool>(b.get(), n), bins);
  return s;
}

} // namespace mhdem::measure
