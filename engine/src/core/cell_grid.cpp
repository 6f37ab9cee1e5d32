#include "core/cell_grid.hpp"

#include <algorithm>
#include <cmath>

#include "core/thread_team.hpp"

namespace mhdem {

namespace {

struct CellIndex {
  double x0 = 0.0, y0 = 0.0, h = 1.0;
  int nx = 1, ny = 1;
  std::vector<std::int32_t> start;  // nx*ny + 1
  std::vector<std::int32_t> member; // particle indices, cell by cell, increasing within a cell

  int cell_x(double x) const { return std::clamp(static_cast<int>((x - x0) / h), 0, nx - 1); }
  int cell_y(double y) const { return std::clamp(static_cast<int>((y - y0) / h), 0, ny - 1); }
};

CellIndex build_cells(const ParticleSet& p, double cell_size) {
  CellIndex c;
  const std::size_t n = p.size();
  if (n == 0) {
    c.start.assign(2, 0);
    return c;
  }
  double xmin = p.x[0], xmax = p.x[0], ymin = p.y[0], ymax = p.y[0];
  for (std::size_t k = 1; k < n; ++k) {
    xmin = std::min(xmin, p.x[k]);
    xmax = std::max(xmax, p.x[k]);
    ymin = std::min(ymin, p.y[k]);
    ymax = std::max(ymax, p.y[k]);
  }
  // Cells no smaller than the largest interaction range; never more cells than ~4 per disk.
  c.h = cell_size;
  const double w = xmax - xmin, hgt = ymax - ymin;
  while ((w / c.h + 1.0) * (hgt / c.h + 1.0) > 4.0 * static_cast<double>(n) + 16.0) c.h *= 1.5;
  c.x0 = xmin;
  c.y0 = ymin;
  c.nx = static_cast<int>(w / c.h) + 1;
  c.ny = static_cast<int>(hgt / c.h) + 1;
  const std::size_t cells = static_cast<std::size_t>(c.nx) * static_cast<std::size_t>(c.ny);
  c.start.assign(cells + 1, 0);
  std::vector<std::int32_t> cell_of(n);
  for (std::size_t k = 0; k < n; ++k) {
    cell_of[k] = c.cell_y(p.y[k]) * c.nx + c.cell_x(p.x[k]);
    ++c.start[cell_of[k] + 1];
  }
  for (std::size_t k = 0; k < cells; ++k) c.start[k + 1] += c.start[k];
  c.member.resize(n);
  std::vector<std::int32_t> fill(c.start.begin(), c.start.end() - 1);
  for (std::size_t k = 0; k < n; ++k) c.member[fill[cell_of[k]]++] = static_cast<std::int32_t>(k);
  return c;
}

double max_radius(const ParticleSet& p) {
  double r = 0.0;
  for (double v : p.r) r = std::max(r, v);
  return r;
}

} // namespace

NeighbourPairs find_neighbour_pairs(const ParticleSet& p, double skin) {
  const std::size_t n = p.size();
  const CellIndex c = build_cells(p, 2.0 * max_radius(p) + skin);
  // Per disk, the partners j > i in the 3x3 block of cells; counted, then filled, so the result
  // does not depend on how the loop is split between threads.
  std::vector<std::int32_t> count(n + 1, 0);
  auto visit = [&](std::size_t a, auto&& emit) {
    const int cx = c.cell_x(p.x[a]), cy = c.cell_y(p.y[a]);
    for (int yy = std::max(cy - 1, 0); yy <= std::min(cy + 1, c.ny - 1); ++yy)
      for (int xx = std::max(cx - 1, 0); xx <= std::min(cx + 1, c.nx - 1); ++xx) {
        const int cell = yy * c.nx + xx;
        for (std::int32_t m = c.start[cell]; m < c.start[cell + 1]; ++m) {
          const std::int32_t b = c.member[m];
          if (b <= static_cast<std::int32_t>(a)) continue;
          const double dx = p.x[b] - p.x[a], dy = p.y[b] - p.y[a];
          const double reach = p.r[a] + p.r[b] + skin;
          if (dx * dx + dy * dy < reach * reach) emit(b);
        }
      }
  };
#pragma omp parallel for schedule(static) num_threads(thread_team(p.size()))
  for (std::size_t a = 0; a < n; ++a) {
    std::int32_t k = 0;
    visit(a, [&](std::int32_t) { ++k; });
    count[a + 1] = k;
  }
  for (std::size_t a = 0; a < n; ++a) count[a + 1] += count[a];
  NeighbourPairs out;
  out.i.resize(count[n]);
  out.j.resize(count[n]);
#pragma omp parallel for schedule(static) num_threads(thread_team(p.size()))
  for (std::size_t a = 0; a < n; ++a) {
    std::int32_t k = count[a];
    visit(a, [&](std::int32_t b) {
      out.i[k] = static_cast<std::int32_t>(a);
      out.j[k++] = b;
    });
    std::sort(out.j.begin() + count[a], out.j.begin() + count[a + 1]);
  }
  return out;
}

NeighbourPairs find_neighbour_pairs_brute_force(const ParticleSet& p, double skin) {
  NeighbourPairs out;
  for (std::size_t a = 0; a < p.size(); ++a)
    for (std::size_t b = a + 1; b < p.size(); ++b) {
      const double dx = p.x[b] - p.x[a], dy = p.y[b] - p.y[a];
      const double reach = p.r[a] + p.r[b] + skin;
      if (dx * dx + dy * dy < reach * reach) {
        out.i.push_back(static_cast<std::int32_t>(a));
        out.j.push_back(static_cast<std::int32_t>(b));
      }
    }
  return out;
}

std::array<std::vector<std::int32_t>, kWallCount>
find_wall_candidates(const ParticleSet& p, const Walls& walls, double skin) {
  std::array<std::vector<std::int32_t>, kWallCount> out;
  for (std::size_t k = 0; k < p.size(); ++k) {
    const double reach = p.r[k] + skin;
    const auto idx = static_cast<std::int32_t>(k);
    if (p.x[k] - walls.position[kLeft] < reach) out[kLeft].push_back(idx);
    if (walls.position[kRight] - p.x[k] < reach) out[kRight].push_back(idx);
    if (p.y[k] - walls.position[kBottom] < reach) out[kBottom].push_back(idx);
    if (walls.position[kTop] - p.y[k] < reach) out[kTop].push_back(idx);
  }
  return out;
}

std::vector<std::int32_t> spatial_order(const ParticleSet& p) {
  const CellIndex c = build_cells(p, 2.0 * max_radius(p));
  // Rows of cells in alternating direction, so consecutive cells are neighbours.
  std::vector<std::int32_t> order;
  order.reserve(p.size());
  for (int yy = 0; yy < c.ny; ++yy)
    for (int k = 0; k < c.nx; ++k) {
      const int xx = (yy % 2 == 0) ? k : c.nx - 1 - k;
      const int cell = yy * c.nx + xx;
      for (std::int32_t m = c.start[cell]; m < c.start[cell + 1]; ++m) order.push_back(c.member[m]);
    }
  return order;
}

} // namespace mhdem
