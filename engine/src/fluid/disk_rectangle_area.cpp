#include "fluid/disk_rectangle_area.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "fluid/arcsine.hpp"

namespace mhdem::fluid {

namespace {

// H(x) = integral from 0 to x of sqrt(r^2 - t^2) dt, for |x| <= r.
double half_chord_primitive(double x, double r) {
  // The ends of the disk are the common case (a disk crossing one cell edge): no asin there.
  if (x >= r) return 0.25 * std::numbers::pi * r * r;
  if (x <= -r) return -0.25 * std::numbers::pi * r * r;
  const double s = x / r;
  return 0.5 * r * r * (s * std::sqrt(std::max(0.0, 1.0 - s * s)) + arcsine(s));
}

// integral over [a, b] (-r <= a <= b <= r) of clamp(y, -h(x), h(x)) dx, disk-centred coordinates;
// h_a, h_b are H(a), H(b), shared by the two edges of the rectangle.
double clamped_height_integral(const DiskRowEdge& edge, double a, double b, double h_a,
                               double h_b) {
  const double y = edge.offset;
  const double sign = y < 0.0 ? -1.0 : 1.0;
  if (!edge.crosses) return sign * (h_b - h_a);
  // The line y crosses the circle at x = +-w: inside |x| <= w the clamp is y itself, outside it
  // is the circle (upper or lower half, with the sign of y).
  const double w = edge.w;
  const double middle = std::max(0.0, std::min(b, w) - std::max(a, -w)) * y;
  double outer = 0.0;
  if (a < -w) outer += (b < -w ? h_b : edge.h_minus_w) - h_a;
  if (b > w) outer += h_b - (a > w ? h_a : edge.h_plus_w);
  return middle + sign * outer;
}

} // namespace

void set_disk_column_edge(double offset, double r, DiskColumnEdge& e) {
  e.as_left = std::max(offset, -r);
  e.as_right = std::min(offset, r);
  e.h_as_left = half_chord_primitive(e.as_left, r);
  // Inside the disk both clampings are the offset itself: one asin.
  e.h_as_right = e.as_right == e.as_left ? e.h_as_left : half_chord_primitive(e.as_right, r);
}

void set_disk_row_edge(double offset, double r, DiskRowEdge& e) {
  e.offset = offset;
  e.crosses = std::abs(offset) < r;
  if (!e.crosses) return;
  e.w = std::sqrt(r * r - offset * offset);
  e.h_plus_w = half_chord_primitive(e.w, r);
  // H is odd, and so is its evaluation to the bit (arcsine is: test Arcsine.OddToTheBit): one
  // asin, not two.
  e.h_minus_w = -e.h_plus_w;
}

double disk_area_between(const DiskColumnEdge& left, const DiskColumnEdge& right,
                         const DiskRowEdge& bottom, const DiskRowEdge& top) {
  const double a = left.as_left, b = right.as_right;
  if (b <= a || top.offset <= bottom.offset) return 0.0;
  const double area = clamped_height_integral(top, a, b, left.h_as_left, right.h_as_right) -
                      clamped_height_integral(bottom, a, b, left.h_as_left, right.h_as_right);
  return std::max(0.0, area); // rounding on a sliver must not give a negative area
}

double disk_rectangle_area(double cx, double cy, double r, const Rectangle& rect) {
  if (r <= 0.0) return 0.0;
  DiskColumnEdge left, right;
  DiskRowEdge bottom, top;
  set_disk_column_edge(rect.x_min - cx, r, left);
  set_disk_column_edge(rect.x_max - cx, r, right);
  set_disk_row_edge(rect.y_min - cy, r, bottom);
  set_disk_row_edge(rect.y_max - cy, r, top);
  return disk_area_between(left, right, bottom, top);
}

} // namespace mhdem::fluid
