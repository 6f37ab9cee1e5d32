#pragma once
// VTK building blocks: a canvas of one or more 2D views with parallel cameras in world units, a
// text/colour-bar overlay, and the geometry of disks, chains, walls, cells and roses.

#include <vtkActor.h>
#include <vtkLookupTable.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>

#include <array>
#include <string>
#include <vector>

#include "result.hpp"

namespace mhdem::render {

using Rgb = std::array<double, 3>;
inline constexpr Rgb kBlack{0, 0, 0};
inline constexpr Rgb kTension{0.85, 0.0, 0.0}; // tensile chains: the only red in a figure
inline constexpr Rgb kWall{0.35, 0.35, 0.35};
inline constexpr Rgb kDiskGrey{0.86, 0.86, 0.86};
inline constexpr Rgb kRose{0.27, 0.51, 0.71}; // steel blue wedges
inline constexpr Rgb kEllipse{0.93, 0.55, 0.0};

struct Box {
  double x0 = 0, y0 = 0, x1 = 1, y1 = 1;
  double w() const { return x1 - x0; }
  double h() const { return y1 - y0; }
};

// Pixel rectangle (origin bottom left).
struct PxRect {
  double x0 = 0, y0 = 0, x1 = 0, y1 = 0;
};

class Canvas {
public:
  Canvas(int width, int height);
  int width() const { return width_; }
  int height() const { return height_; }
  double font_scale() const { return scale_; }
  // A view of `world` fitted (aspect kept, centred) into the pixel rectangle `rect`.
  vtkRenderer* add_view(const Box& world, const PxRect& rect);
  // Text in pixels: halign 0 left, 1 centre, 2 right; valign 0 bottom, 1 centre, 2 top.
  void text(const std::string& s, double x, double y, double size, int halign = 0, int valign = 0,
            bool bold = false, Rgb color = kBlack);
  // Text in world coordinates of a view.
  void world_text(vtkRenderer* view, const std::string& s, double x, double y, double size,
                  int halign = 1, int valign = 1, Rgb color = kBlack);
  // Vertical colour bar in the pixel rectangle, title above it.
  void colour_bar(vtkLookupTable* lut, const std::string& title, const PxRect& rect);
  void write_png(const std::string& path);

private:
  int width_, height_;
  double scale_;
  vtkSmartPointer<vtkRenderWindow> window_;
  vtkSmartPointer<vtkRenderer> overlay_;
};

// 256-colour lookup tables: "diverging" (blue-white-red, symmetric range), "sequential" (viridis).
vtkSmartPointer<vtkLookupTable> make_lut(const std::string& kind, double lo, double hi);

// Disks as 32-gons: coloured by values through lut, or all `fill` when values is empty.
vtkSmartPointer<vtkActor> disks_actor(const Frame& f, const std::vector<double>& values,
                                      vtkLookupTable* lut, Rgb fill = kDiskGrey,
                                      bool edges = false);
vtkSmartPointer<vtkActor> disk_edges_actor(const Frame& f, Rgb color, double line_px);
// Chains as quads of width wmax |fn| / fmax (world units), black compression, red tension.
vtkSmartPointer<vtkActor> chains_actor(const std::vector<Chain>& chains, double wmax, double fmax);
// The four walls as thick bars outside the box.
vtkSmartPointer<vtkActor> walls_actor(const Box& box, double thickness);
// Cells of a grid over box, coloured through lut (NaN light grey).
vtkSmartPointer<vtkActor> cells_actor(const Grid& g, const Box& box, vtkLookupTable* lut);
vtkSmartPointer<vtkActor> grid_lines_actor(int nx, int ny, const Box& box, Rgb color,
                                           double line_px);
vtkSmartPointer<vtkActor> crosses_actor(const std::vector<std::array<double, 2>>& at, double size,
                                        Rgb color, double line_px);

// Rose of `counts` over [0, pi) doubled to [0, 2 pi), radius count / max on a unit circle, with
// rings, spokes, the second-order (fabric tensor) curve and labels. Adds actors to view.
void draw_rose(Canvas& canvas, vtkRenderer* view, const Fabric& fab, const std::string& caption);

Box frame_box(const Frame& f);
double mean_radius(const Frame& f);

} // namespace mhdem::render
