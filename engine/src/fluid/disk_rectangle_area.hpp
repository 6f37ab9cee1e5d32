#pragma once
// Exact area of the intersection of a disk with an axis-aligned rectangle (physics.md §6.3: cell
// porosity from exact disk-cell areas, not from the cell of the centre).

namespace mhdem::fluid {

struct Rectangle {
  double x_min, x_max, y_min, y_max; // [m]
};

// Closed form (no sampling): in disk-centred coordinates the area is
//   integral over x in [x_min, x_max] of ( clamp(y_max, -h, h) - clamp(y_min, -h, h) ),
//   h(x) = sqrt(r^2 - x^2),
// and each clamped integral splits into at most three pieces with primitives y x and
// H(x) = (x h(x) + r^2 asin(x/r))/2, the circular-segment integral. Valid for every placement:
// disk inside, outside, across one edge or across a corner, and for degenerate rectangles (0).
double disk_rectangle_area(double cx, double cy, double r, const Rectangle& rectangle);

// The same area from the circle's values at the rectangle's four edges, so that the cells of a
// grid that a disk covers share them (each edge's asin once per disk, not once per cell: a disk
// across a corner of four cells needs 2 asin, not up to 9). Bitwise disk_rectangle_area.
// A vertical edge at x = cx + offset: the offset clamped to the disk as a left and as a right
// edge, and H at each.
struct DiskColumnEdge {
  double as_left, as_right; // max(offset, -r), min(offset, r)
  double h_as_left, h_as_right;
};
// A horizontal edge at y = cy + offset: where it crosses the circle (x = -+w) and H there, when
// it does (|offset| < r).
struct DiskRowEdge {
  double offset;
  bool crosses;
  double w, h_minus_w, h_plus_w;
};
// Each written in place (an out-of-line call returning the struct cost a store-forwarding stall
// per field read back, more than the asin it saved).
void set_disk_column_edge(double offset, double r, DiskColumnEdge& edge);
void set_disk_row_edge(double offset, double r, DiskRowEdge& edge);
// The area of the disk (r > 0) between the edges left < right and bottom < top, each made for it.
double disk_area_between(const DiskColumnEdge& left, const DiskColumnEdge& right,
                         const DiskRowEdge& bottom, const DiskRowEdge& top);

} // namespace mhdem::fluid
