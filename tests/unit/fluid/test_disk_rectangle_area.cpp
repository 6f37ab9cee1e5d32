#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "fluid/arcsine.hpp"
#include "fluid/disk_rectangle_area.hpp"

namespace mhdem::fluid {
namespace {

constexpr double kPi = std::numbers::pi;

// Area of the part of a disk beyond a chord at distance a from the centre (|a| <= r).
double segment_beyond(double a, double r) {
  return r * r * std::acos(a / r) - a * std::sqrt(r * r - a * a);
}

TEST(DiskRectangleArea, InsideGivesTheDisk) {
  // 1e-15 relative: a handful of roundings around pi r^2.
  const double r = 0.1;
  EXPECT_NEAR(disk_rectangle_area(0.5, 0.5, r, {0, 1, 0, 1}), kPi * r * r, 1e-15 * kPi * r * r);
  // Tangent to all four sides from inside: still the whole disk.
  EXPECT_NEAR(disk_rectangle_area(0.5, 0.5, 0.5, {0, 1, 0, 1}), kPi * 0.25, 1e-15);
}

TEST(DiskRectangleArea, OutsideGivesZero) {
  EXPECT_EQ(disk_rectangle_area(3.0, 0.5, 0.2, {0, 1, 0, 1}), 0.0);
  // Bounding squares overlap at the corner, the disk does not (distance 0.1414 > r = 0.1):
  // only rounding-level slivers may remain (1e-17 of an area ~1e-2).
  EXPECT_NEAR(disk_rectangle_area(-0.1, -0.1, 0.1, {0, 1, 0, 1}), 0.0, 1e-17);
  EXPECT_EQ(disk_rectangle_area(0.5, 0.5, 0.0, {0, 1, 0, 1}), 0.0);     // no disk
  EXPECT_EQ(disk_rectangle_area(0.5, 0.5, 0.2, {0.3, 0.3, 0, 1}), 0.0); // empty rectangle
}

TEST(DiskRectangleArea, HalfPlaneCutIsTheSegmentFormula) {
  const double r = 0.2;
  for (double a : {-0.19, -0.1, 0.0, 0.05, 0.15, 0.199}) {
    // Rectangle [a, big] x [-big, big] around a disk at the origin: the segment beyond x = a, and
    // the same cut along y. 1e-14 of r^2: rounding in asin/acos of the two closed forms.
    EXPECT_NEAR(disk_rectangle_area(0, 0, r, {a, 10, -10, 10}), segment_beyond(a, r), 1e-14 * r * r)
        << a;
    EXPECT_NEAR(disk_rectangle_area(0, 0, r, {-10, 10, a, 10}), segment_beyond(a, r), 1e-14 * r * r)
        << a;
    EXPECT_NEAR(disk_rectangle_area(0, 0, r, {-10, 10, -10, -a}), segment_beyond(a, r),
                1e-14 * r * r)
        << a;
  }
  // A band between two chords: segment(a) - segment(b).
  EXPECT_NEAR(disk_rectangle_area(0, 0, r, {-10, 10, -0.05, 0.12}),
              segment_beyond(-0.05, r) - segment_beyond(0.12, r), 1e-14 * r * r);
}

TEST(DiskRectangleArea, CentredOnACornerGivesAQuarter) {
  const double r = 0.3;
  // 1e-15 relative: rounding only.
  EXPECT_NEAR(disk_rectangle_area(0, 0, r, {0, 1, 0, 1}), kPi * r * r / 4, 1e-15);
  EXPECT_NEAR(disk_rectangle_area(1, 1, r, {0, 1, 0, 1}), kPi * r * r / 4, 1e-15);
  EXPECT_NEAR(disk_rectangle_area(1, 0, r, {0, 1, 0, 1}), kPi * r * r / 4, 1e-15);
}

TEST(DiskRectangleArea, CornerStraddleMatchesQuadrature) {
  // Disk across the top-left corner of the unit square. Independent check: midpoint quadrature
  // over x of the clamped chord length, 2e6 intervals; the sqrt end singularities limit it to
  // ~N^-1.5 ~ 1e-9 of r^2, hence the 1e-9 tolerance.
  const double cx = 0.05, cy = 0.93, r = 0.2;
  const int n = 2000000;
  double quadrature = 0.0;
  const double a = std::max(0.0, cx - r), b = std::min(1.0, cx + r), h = (b - a) / n;
  for (int i = 0; i < n; ++i) {
    const double x = a + (i + 0.5) * h;
    const double half = std::sqrt(std::max(0.0, r * r - (x - cx) * (x - cx)));
    quadrature += std::max(0.0, std::min(1.0, cy + half) - std::max(0.0, cy - half)) * h;
  }
  EXPECT_NEAR(disk_rectangle_area(cx, cy, r, {0, 1, 0, 1}), quadrature, 1e-9 * r * r);
}

TEST(DiskRectangleArea, TilingSumsToTheDisk) {
  std::mt19937_64 rng(12345);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int trial = 0; trial < 200; ++trial) {
    // An irregular 7 x 5 tiling of [0, 1] x [0, 0.8] and a disk that may cross many cells, stick
    // out of the tiling or sit on an edge. Disks partly outside: compare with the area inside.
    std::vector<double> xs{0.0}, ys{0.0};
    for (int i = 1; i < 7; ++i) xs.push_back(i / 7.0 + 0.05 * (unit(rng) - 0.5));
    for (int j = 1; j < 5; ++j) ys.push_back(0.8 * j / 5.0 + 0.04 * (unit(rng) - 0.5));
    xs.push_back(1.0);
    ys.push_back(0.8);
    const double r = 0.01 + 0.3 * unit(rng);
    const double cx = r + (1.0 - 2 * r) * unit(rng), cy = r + (0.8 - 2 * r) * unit(rng);
    double sum = 0.0;
    for (std::size_t i = 0; i + 1 < xs.size(); ++i)
      for (std::size_t j = 0; j + 1 < ys.size(); ++j)
        sum += disk_rectangle_area(cx, cy, r, {xs[i], xs[i + 1], ys[j], ys[j + 1]});
    // 1e-12 relative: each of the ~35 cells is exact to rounding (~1e-16 of r^2 per term).
    ASSERT_NEAR(sum, kPi * r * r, 1e-12 * kPi * r * r) << trial;
  }
}

// disk_rectangle_area as it was before the edges were shared (commit 36b99d5; with the engine's
// arcsine since, as the engine's), kept here so that the shared-edge evaluation is held to it bit
// for bit.
double half_chord_primitive_per_cell(double x, double r) {
  if (x >= r) return 0.25 * std::numbers::pi * r * r;
  if (x <= -r) return -0.25 * std::numbers::pi * r * r;
  const double s = x / r;
  return 0.5 * r * r * (s * std::sqrt(std::max(0.0, 1.0 - s * s)) + arcsine(s));
}
[[gnu::noinline]] double clamped_height_integral_per_cell(double y, double a, double b, double r,
                                                          double h_a, double h_b) {
  const double sign = y < 0.0 ? -1.0 : 1.0;
  if (std::abs(y) >= r) return sign * (h_b - h_a);
  const double w = std::sqrt(r * r - y * y);
  const double middle = std::max(0.0, std::min(b, w) - std::max(a, -w)) * y;
  double outer = 0.0;
  if (a < -w) outer += (b < -w ? h_b : half_chord_primitive_per_cell(-w, r)) - h_a;
  if (b > w) outer += h_b - (a > w ? h_a : half_chord_primitive_per_cell(w, r));
  return middle + sign * outer;
}
[[gnu::noinline]] double area_per_cell(double cx, double cy, double r, const Rectangle& rect) {
  if (r <= 0.0) return 0.0;
  const double a = std::max(rect.x_min - cx, -r);
  const double b = std::min(rect.x_max - cx, r);
  const double y_low = rect.y_min - cy, y_high = rect.y_max - cy;
  if (b <= a || y_high <= y_low) return 0.0;
  const double h_a = half_chord_primitive_per_cell(a, r), h_b = half_chord_primitive_per_cell(b, r);
  const double area = clamped_height_integral_per_cell(y_high, a, b, r, h_a, h_b) -
                      clamped_height_integral_per_cell(y_low, a, b, r, h_a, h_b);
  return std::max(0.0, area);
}

TEST(DiskRectangleArea, SharedEdgesGiveThePerCellAreasBitForBit) {
  // The cells of a grid under a disk, their areas from edges computed once (as compute_porosity
  // does) against each cell's area on its own, the evaluation before the sharing: equal bits, so
  // that the porosity and every gridded result stayed the same.
  std::mt19937_64 rng(2024);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  int compared = 0;
  for (int trial = 0; trial < 20000; ++trial) {
    const double dx = 0.013, dy = 0.0135;          // cells of about the paper's 30 x 60 grid
    const double r = (0.1 + 2.0 * unit(rng)) * dx; // over 1 to ~5 cells per axis
    const double cx = 0.2 + dx * 4 * unit(rng), cy = 0.3 + dy * 4 * unit(rng);
    const int ix0 = static_cast<int>((cx - r) / dx), ix1 = static_cast<int>((cx + r) / dx);
    const int iy0 = static_cast<int>((cy - r) / dy), iy1 = static_cast<int>((cy + r) / dy);
    // The edge positions stored once, as compute_porosity's x_edge and y_edge give them (stored:
    // else k dx - cx would be one fused multiply-add here and two roundings in the cell).
    std::vector<double> x_edges, y_edges;
    for (int k = ix0; k <= ix1 + 1; ++k) x_edges.push_back(k * dx);
    for (int k = iy0; k <= iy1 + 1; ++k) y_edges.push_back(k * dy);
    std::vector<DiskColumnEdge> columns(x_edges.size());
    std::vector<DiskRowEdge> rows(y_edges.size());
    for (std::size_t k = 0; k < columns.size(); ++k)
      set_disk_column_edge(x_edges[k] - cx, r, columns[k]);
    for (std::size_t k = 0; k < rows.size(); ++k) set_disk_row_edge(y_edges[k] - cy, r, rows[k]);
    for (int iy = iy0; iy <= iy1; ++iy)
      for (int ix = ix0; ix <= ix1; ++ix) {
        const Rectangle cell{x_edges[ix - ix0], x_edges[ix - ix0 + 1], y_edges[iy - iy0],
                             y_edges[iy - iy0 + 1]};
        const double shared = disk_area_between(columns[ix - ix0], columns[ix - ix0 + 1],
                                                rows[iy - iy0], rows[iy - iy0 + 1]);
        ASSERT_EQ(shared, area_per_cell(cx, cy, r, cell)) << trial << " " << ix << " " << iy;
        ASSERT_EQ(disk_rectangle_area(cx, cy, r, cell), area_per_cell(cx, cy, r, cell)) << trial;
        ++compared;
      }
  }
  EXPECT_GT(compared, 100000); // many cells, corners and edges among them
}

} // namespace
} // namespace mhdem::fluid
