#include "measure/apr.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>

namespace mhdem::measure {

namespace {

struct Cells {
  double x0, y0, dx, dy;
  int nx, ny;
  std::size_t of(double x, double y) const {
    const int ix = std::clamp(static_cast<int>(std::floor((x - x0) / dx)), 0, nx - 1);
    const int iy = std::clamp(static_cast<int>(std::floor((y - y0) / dy)), 0, ny - 1);
    return static_cast<std::size_t>(iy) * static_cast<std::size_t>(nx) +
           static_cast<std::size_t>(ix);
  }
};

} // namespace

AprSnapshot apr_map(const Snapshot& s, int nx, int ny) {
  const auto& w = s.walls.position;
  const Cells cells{w[kLeft], w[kBottom], (w[kRight] - w[kLeft]) / nx, (w[kTop] - w[kBottom]) / ny,
                    nx,       ny};
  const std::size_t n = static_cast<std::size_t>(nx) * static_cast<std::size_t>(ny);
  AprSnapshot a;
  a.nx = nx;
  a.ny = ny;
  std::vector<double> num(n, 0.0), den(n, 0.0), spin_num(n, 0.0), area(n, 0.0);
  a.count.assign(n, 0.0);
  const ParticleSnapshot& p = s.particles;
  const ContactSnapshot& c = s.contacts;
  for (std::size_t k = 0; k < c.i.size(); ++k) {
    if (c.j[k] < 0) continue;
    const auto i = static_cast<std::size_t>(c.i[k]), j = static_cast<std::size_t>(c.j[k]);
    const double arm = p.r[i] - 0.5 * c.overlap[k];
    const std::size_t cell = cells.of(p.x[i] + arm * c.nx[k], p.y[i] + arm * c.ny[k]);
    num[cell] += p.r[i] * p.omega[i] + p.r[j] * p.omega[j];
    den[cell] += p.r[i] + p.r[j];
    a.count[cell] += 1.0;
  }
  for (std::size_t k = 0; k < p.x.size(); ++k) {
    const std::size_t cell = cells.of(p.x[k], p.y[k]);
    const double ak = p.r[k] * p.r[k];
    spin_num[cell] += ak * p.omega[k];
    area[cell] += ak;
  }
  constexpr double nan = std::numeric_limits<double>::quiet_NaN();
  a.rate.resize(n);
  a.spin.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    a.rate[k] = den[k] > 0.0 ? num[k] / den[k] : nan;
    a.spin[k] = area[k] > 0.0 ? spin_num[k] / area[k] : nan;
  }
  return a;
}

} // namespace mhdem::measure
