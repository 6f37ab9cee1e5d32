#include "analysis.hpp"

#include <algorithm>
#include <numbers>
#include <unordered_map>

namespace mhdem::render {

namespace {

std::unordered_map<std::int64_t, size_t> index_of(const Frame& f) {
  std::unordered_map<std::int64_t, size_t> m;
  m.reserve(f.id.size());
  for (size_t k = 0; k < f.id.size(); ++k) m[f.id[k]] = k;
  return m;
}

} // namespace

void wall_point(const std::array<double, 4>& wall, int w, double x, double y, double& px,
                double& py) {
  px = x;
  py = y;
  switch (w) {
  case 0:
    px = wall[0];
    break;
  case 1:
    px = wall[1];
    break;
  case 2:
    py = wall[2];
    break;
  default:
    py = wall[3];
    break;
  }
}

std::vector<Chain> chains_from_contacts(const Frame& f) {
  auto idx = index_of(f);
  std::vector<Chain> chains;
  std::vector<Chain> walls;
  for (size_t c = 0; c < f.ci.size(); ++c) {
    if (f.fn[c] == 0.0) continue;
    auto a = idx.find(f.ci[c]);
    if (a == idx.end()) continue;
    Chain ch;
    ch.xi = f.x[a->second];
    ch.yi = f.y[a->second];
    ch.fn = f.fn[c];
    ch.bonded = !f.bonded.empty() && f.bonded[c] != 0;
    if (f.cj[c] < 0) {
      int w = static_cast<int>(-1 - f.cj[c]);
      if (w > 3) continue;
      wall_point(f.wall, w, ch.xi, ch.yi, ch.xj, ch.yj);
      ch.wall = true;
      walls.push_back(ch);
    } else {
      auto b = idx.find(f.cj[c]);
      if (b == idx.end()) continue;
      ch.xj = f.x[b->second];
      ch.yj = f.y[b->second];
      chains.push_back(ch);
    }
  }
  chains.insert(chains.end(), walls.begin(), walls.end());
  return chains;
}

std::vector<Chain> chains_of(const Frame& f) {
  return f.force_chains ? *f.force_chains : chains_from_contacts(f);
}

Fabric fabric_from_normals(const std::vector<double>& nx, const std::vector<double>& ny, int bins) {
  Fabric fab;
  bins = std::max(bins, 1);
  fab.counts.assign(static_cast<size_t>(bins), 0.0);
  const double pi = std::numbers::pi;
  double fxx = 0, fxy = 0, fyy = 0;
  size_t n = std::min(nx.size(), ny.size());
  for (size_t k = 0; k < n; ++k) {
    double len = std::hypot(nx[k], ny[k]);
    if (!(len > 0)) continue;
    double ux = nx[k] / len, uy = ny[k] / len;
    double th = std::fmod(std::atan2(uy, ux), pi);
    if (th < 0) th += pi;
    int b = std::min(bins - 1, static_cast<int>(th / pi * bins));
    fab.counts[static_cast<size_t>(b)] += 1.0;
    fxx += ux * ux;
    fxy += ux * uy;
    fyy += uy * uy;
  }
  double total = fab.total();
  if (total > 0) {
    fxx /= total;
    fxy /= total;
    fyy /= total;
  }
  fab.tensor = {fxx, fxy, fxy, fyy};
  double rad = std::sqrt(0.25 * (fxx - fyy) * (fxx - fyy) + fxy * fxy);
  fab.anisotropy = 2.0 * (2.0 * rad); // a = 2 (F1 - F2), F1 - F2 = 2 rad
  double dir = 0.5 * std::atan2(2.0 * fxy, fxx - fyy);
  if (dir < 0) dir += pi;
  if (dir >= pi) dir -= pi;
  fab.direction = dir;
  return fab;
}

Fabric fabric_from_contacts(const Frame& f, const std::string& set, int bins) {
  std::vector<double> nx, ny;
  for (size_t c = 0; c < f.ci.size(); ++c) {
    if (f.cj[c] < 0) continue;
    if (set == "force" && f.fn[c] == 0.0) continue;
    if (set == "bonded" && (f.bonded.empty() || f.bonded[c] == 0)) continue;
    nx.push_back(f.cnx[c]);
    ny.push_back(f.cny[c]);
  }
  return fabric_from_normals(nx, ny, bins);
}

Fabric fabric_of(const Frame& f, const std::string& set) {
  auto it = f.fabric.find(set);
  if (it != f.fabric.end()) return it->second;
  return fabric_from_contacts(f, set, 18);
}

Grid apr_from_contacts(const Frame& f, int nx, int ny) {
  Grid g;
  g.nx = nx;
  g.ny = ny;
  std::vector<double> num(static_cast<size_t>(nx * ny), 0.0), den(num.size(), 0.0);
  auto idx = index_of(f);
  for (size_t c = 0; c < f.ci.size(); ++c) {
    if (f.cj[c] < 0) continue;
    auto a = idx.find(f.ci[c]);
    auto b = idx.find(f.cj[c]);
    if (a == idx.end() || b == idx.end()) continue;
    size_t i = a->second, j = b->second;
    // contact point: on the line of centres, at r_i from i (mid-overlap is close enough)
    double dx = f.x[j] - f.x[i], dy = f.y[j] - f.y[i];
    double d = std::hypot(dx, dy);
    double s = d > 0 ? (f.r[i] + 0.5 * (d - f.r[i] - f.r[j])) / d : 0.5;
    double px = f.x[i] + s * dx, py = f.y[i] + s * dy;
    int ix = static_cast<int>((px - f.wall[0]) / f.width() * nx);
    int iy = static_cast<int>((py - f.wall[2]) / f.height() * ny);
    if (ix < 0 || iy < 0 || ix >= nx || iy >= ny) continue;
    size_t cell = static_cast<size_t>(iy * nx + ix);
    num[cell] += f.r[i] * f.omega[i] + f.r[j] * f.omega[j];
    den[cell] += f.r[i] + f.r[j];
  }
  g.v.resize(num.size());
  for (size_t k = 0; k < num.size(); ++k) g.v[k] = den[k] > 0 ? num[k] / den[k] : kNaN;
  return g;
}

Grid apr_of(const Frame& f) {
  if (f.apr_rate) return *f.apr_rate;
  if (!f.pressure.empty()) return apr_from_contacts(f, f.pressure.nx, f.pressure.ny);
  return apr_from_contacts(f, 15, 30);
}

std::vector<double> displacement(const Frame& f, const Frame& ref) {
  auto idx = index_of(ref);
  std::vector<double> u(f.id.size(), kNaN);
  for (size_t k = 0; k < f.id.size(); ++k) {
    auto it = idx.find(f.id[k]);
    if (it == idx.end()) continue;
    u[k] = std::hypot(f.x[k] - ref.x[it->second], f.y[k] - ref.y[it->second]);
  }
  return u;
}

std::vector<double> breakage(const Frame& f, const std::vector<BondBreak>& breaks) {
  auto idx = index_of(f);
  std::vector<double> n(f.id.size(), 0.0);
  for (const auto& b : breaks) {
    if (b.time > f.time) continue;
    for (auto id : {b.i, b.j}) {
      auto it = idx.find(id);
      if (it != idx.end()) n[it->second] += 1.0;
    }
  }
  return n;
}

std::vector<double> particle_stress(const Frame& f, double thickness) {
  auto idx = index_of(f);
  std::vector<double> s(3 * f.id.size(), 0.0);
  auto add = [&](size_t p, double bx, double by, double fx, double fy) {
    s[3 * p + 0] += bx * fx;
    s[3 * p + 1] += by * fy;
    s[3 * p + 2] += 0.5 * (bx * fy + by * fx);
  };
  for (size_t c = 0; c < f.ci.size(); ++c) {
    auto a = idx.find(f.ci[c]);
    if (a == idx.end()) continue;
    size_t i = a->second;
    double nx = f.cnx[c], ny = f.cny[c];
    // force on i from the contact: compression pushes i away from j (along -n)
    double fx = -f.fn[c] * nx - f.fs[c] * ny, fy = -f.fn[c] * ny + f.fs[c] * nx;
    add(i, f.r[i] * nx, f.r[i] * ny, fx, fy);
    if (f.cj[c] >= 0) {
      auto b = idx.find(f.cj[c]);
      if (b == idx.end()) continue;
      size_t j = b->second;
      add(j, -f.r[j] * nx, -f.r[j] * ny, -fx, -fy);
    }
  }
  for (size_t p = 0; p < f.id.size(); ++p) {
    double v = std::numbers::pi * f.r[p] * f.r[p] * thickness;
    for (int k = 0; k < 3; ++k) s[3 * p + static_cast<size_t>(k)] /= v;
  }
  return s;
}

} // namespace mhdem::render
