#include "draw.hpp"

#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkCoordinate.h>
#include <vtkDoubleArray.h>
#include <vtkNew.h>
#include <vtkPNGWriter.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkScalarBarActor.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>
#include <vtkUnsignedCharArray.h>
#include <vtkWindowToImageFilter.h>

#include <algorithm>
#include <numbers>

#include "h5read.hpp"

namespace mhdem::render {

namespace {

constexpr double kPi = std::numbers::pi;

vtkSmartPointer<vtkActor> actor_of(vtkPolyData* pd, Rgb color) {
  auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
  mapper->SetInputData(pd);
  mapper->ScalarVisibilityOff();
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(color.data());
  actor->GetProperty()->LightingOff();
  actor->GetProperty()->SetAmbient(1.0);
  actor->GetProperty()->SetDiffuse(0.0);
  return actor;
}

vtkSmartPointer<vtkActor> lines_actor(vtkPoints* pts, vtkCellArray* lines, Rgb color,
                                      double line_px) {
  vtkNew<vtkPolyData> pd;
  pd->SetPoints(pts);
  pd->SetLines(lines);
  auto actor = actor_of(pd, color);
  actor->GetProperty()->SetLineWidth(static_cast<float>(line_px));
  return actor;
}

void set_text_style(vtkTextProperty* tp, double size, int halign, int valign, bool bold,
                    Rgb color) {
  tp->SetFontFamilyToArial();
  tp->SetFontSize(std::max(6, static_cast<int>(std::lround(size))));
  tp->SetColor(color.data());
  tp->SetBold(bold);
  tp->ItalicOff();
  tp->ShadowOff();
  if (halign == 0) tp->SetJustificationToLeft();
  if (halign == 1) tp->SetJustificationToCentered();
  if (halign == 2) tp->SetJustificationToRight();
  if (valign == 0) tp->SetVerticalJustificationToBottom();
  if (valign == 1) tp->SetVerticalJustificationToCentered();
  if (valign == 2) tp->SetVerticalJustificationToTop();
}

} // namespace

Canvas::Canvas(int width, int height)
    : width_(width)
    , height_(height)
    , scale_(std::max(0.35, std::min(width, height * 2) / 1600.0)) {
  window_ = vtkSmartPointer<vtkRenderWindow>::New();
  window_->SetOffScreenRendering(1);
  window_->SetSize(width, height);
  window_->SetMultiSamples(0);
  overlay_ = vtkSmartPointer<vtkRenderer>::New();
  overlay_->SetLayer(0);
  overlay_->SetBackground(1, 1, 1);
  overlay_->InteractiveOff();
  window_->AddRenderer(overlay_);
}

vtkRenderer* Canvas::add_view(const Box& world, const PxRect& rect) {
  auto ren = vtkSmartPointer<vtkRenderer>::New();
  ren->SetBackground(1, 1, 1);
  ren->SetViewport(rect.x0 / width_, rect.y0 / height_, rect.x1 / width_, rect.y1 / height_);
  double rw = rect.x1 - rect.x0, rh = rect.y1 - rect.y0;
  double aspect = rw / rh;
  double half_h = std::max(world.h() / 2.0, world.w() / (2.0 * aspect));
  double cx = 0.5 * (world.x0 + world.x1), cy = 0.5 * (world.y0 + world.y1);
  vtkCamera* cam = ren->GetActiveCamera();
  cam->ParallelProjectionOn();
  cam->SetFocalPoint(cx, cy, 0.0);
  cam->SetPosition(cx, cy, 1.0);
  cam->SetViewUp(0, 1, 0);
  cam->SetParallelScale(half_h);
  cam->SetClippingRange(0.5, 1.5);
  window_->AddRenderer(ren);
  return ren;
}

void Canvas::text(const std::string& s, double x, double y, double size, int halign, int valign,
                  bool bold, Rgb color) {
  vtkNew<vtkTextActor> t;
  t->SetInput(s.c_str());
  set_text_style(t->GetTextProperty(), size, halign, valign, bold, color);
  t->SetDisplayPosition(static_cast<int>(std::lround(x)), static_cast<int>(std::lround(y)));
  overlay_->AddActor2D(t);
}

void Canvas::world_text(vtkRenderer* view, const std::string& s, double x, double y, double size,
                        int halign, int valign, Rgb color) {
  vtkNew<vtkTextActor> t;
  t->SetInput(s.c_str());
  set_text_style(t->GetTextProperty(), size, halign, valign, false, color);
  t->GetPositionCoordinate()->SetCoordinateSystemToWorld();
  t->GetPositionCoordinate()->SetValue(x, y, 0.02);
  view->AddActor2D(t);
}

void Canvas::colour_bar(vtkLookupTable* lut, const std::string& title, const PxRect& rect) {
  vtkNew<vtkScalarBarActor> bar;
  bar->SetLookupTable(lut);
  bar->SetMaximumNumberOfColors(256);
  bar->SetNumberOfLabels(5);
  bar->UnconstrainedFontSizeOn();
  bar->SetLabelFormat("%-#6.3g");
  bar->SetBarRatio(0.3);
  bar->SetTitle(title.c_str());
  bar->DrawNanAnnotationOff();
  for (vtkTextProperty* tp : {bar->GetTitleTextProperty(), bar->GetLabelTextProperty()}) {
    set_text_style(tp, 26 * scale_, 0, 1, false, kBlack);
  }
  bar->GetTitleTextProperty()->SetFontSize(static_cast<int>(std::lround(28 * scale_)));
  bar->GetTitleTextProperty()->SetJustificationToCentered();
  bar->GetPositionCoordinate()->SetCoordinateSystemToDisplay();
  bar->GetPositionCoordinate()->SetValue(rect.x0, rect.y0);
  bar->GetPosition2Coordinate()->SetCoordinateSystemToDisplay();
  bar->GetPosition2Coordinate()->SetReferenceCoordinate(nullptr);
  bar->GetPosition2Coordinate()->SetValue(rect.x1, rect.y1);
  overlay_->AddActor2D(bar);
}

void Canvas::write_png(const std::string& path) {
  window_->Render();
  vtkNew<vtkWindowToImageFilter> w2i;
  w2i->SetInput(window_);
  w2i->SetInputBufferTypeToRGB();
  w2i->ReadFrontBufferOff();
  w2i->Update();
  vtkNew<vtkPNGWriter> png;
  png->SetFileName(path.c_str());
  png->SetInputConnection(w2i->GetOutputPort());
  png->Write();
  if (png->GetErrorCode() != 0)
    throw RenderError(path + ": expected a writable PNG path, got a write error");
}

vtkSmartPointer<vtkLookupTable> make_lut(const std::string& kind, double lo, double hi) {
  auto lut = vtkSmartPointer<vtkLookupTable>::New();
  lut->SetNumberOfTableValues(256);
  if (!(hi > lo)) {
    double c = std::isfinite(lo) ? lo : 0.0;
    double d = std::max(std::abs(c) * 1e-3, 1e-30);
    lo = c - d;
    hi = c + d;
  }
  lut->SetTableRange(lo, hi);
  // control points
  std::vector<std::array<double, 4>> cp;
  if (kind == "diverging") // Moreland cool-warm
    cp = {{0.0, 0.230, 0.299, 0.754}, {0.5, 0.865, 0.865, 0.865}, {1.0, 0.706, 0.016, 0.150}};
  else // viridis
    cp = {{0.0, 0.267, 0.005, 0.329},
          {0.25, 0.229, 0.322, 0.546},
          {0.5, 0.128, 0.567, 0.551},
          {0.75, 0.369, 0.789, 0.383},
          {1.0, 0.993, 0.906, 0.144}};
  for (int k = 0; k < 256; ++k) {
    double t = k / 255.0;
    size_t s = 0;
    while (s + 2 < cp.size() && t > cp[s + 1][0]) ++s;
    double u = (t - cp[s][0]) / (cp[s + 1][0] - cp[s][0]);
    u = std::clamp(u, 0.0, 1.0);
    double rgb[3];
    for (int c = 0; c < 3; ++c)
      rgb[c] =
          cp[s][static_cast<size_t>(c) + 1] * (1 - u) + cp[s + 1][static_cast<size_t>(c) + 1] * u;
    lut->SetTableValue(k, rgb[0], rgb[1], rgb[2], 1.0);
  }
  lut->SetNanColor(0.82, 0.82, 0.82, 1.0);
  lut->SetBelowRangeColor(lut->GetTableValue(0));
  lut->SetAboveRangeColor(lut->GetTableValue(255));
  lut->UseBelowRangeColorOn();
  lut->UseAboveRangeColorOn();
  return lut;
}

namespace {

vtkSmartPointer<vtkPolyData> disks_polydata(const Frame& f, bool as_lines) {
  constexpr int kSides = 32;
  vtkNew<vtkPoints> pts;
  pts->SetDataTypeToDouble();
  pts->Allocate(static_cast<vtkIdType>(f.id.size() * kSides));
  vtkNew<vtkCellArray> cells;
  for (size_t p = 0; p < f.id.size(); ++p) {
    vtkIdType ids[kSides + 1];
    for (int k = 0; k < kSides; ++k) {
      double a = 2 * kPi * k / kSides;
      ids[k] =
          pts->InsertNextPoint(f.x[p] + f.r[p] * std::cos(a), f.y[p] + f.r[p] * std::sin(a), 0.0);
    }
    ids[kSides] = ids[0];
    cells->InsertNextCell(as_lines ? kSides + 1 : kSides, ids);
  }
  auto pd = vtkSmartPointer<vtkPolyData>::New();
  pd->SetPoints(pts);
  if (as_lines)
    pd->SetLines(cells);
  else
    pd->SetPolys(cells);
  return pd;
}

} // namespace

vtkSmartPointer<vtkActor> disks_actor(const Frame& f, const std::vector<double>& values,
                                      vtkLookupTable* lut, Rgb fill, bool edges) {
  auto pd = disks_polydata(f, false);
  if (values.empty() || !lut) {
    auto a = actor_of(pd, fill);
    if (edges) a->GetProperty()->EdgeVisibilityOn();
    return a;
  }
  vtkNew<vtkDoubleArray> s;
  s->SetName("value");
  for (double v : values) s->InsertNextValue(v);
  pd->GetCellData()->SetScalars(s);
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(pd);
  mapper->SetLookupTable(lut);
  mapper->SetScalarModeToUseCellData();
  mapper->UseLookupTableScalarRangeOn();
  mapper->ScalarVisibilityOn();
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  actor->GetProperty()->LightingOff();
  actor->GetProperty()->SetAmbient(1.0);
  actor->GetProperty()->SetDiffuse(0.0);
  return actor;
}

vtkSmartPointer<vtkActor> disk_edges_actor(const Frame& f, Rgb color, double line_px) {
  auto pd = disks_polydata(f, true);
  auto a = actor_of(pd, color);
  a->GetProperty()->SetLineWidth(static_cast<float>(line_px));
  a->SetPosition(0, 0, 0.005);
  return a;
}

vtkSmartPointer<vtkActor> chains_actor(const std::vector<Chain>& chains, double wmax, double fmax) {
  vtkNew<vtkPoints> pts;
  pts->SetDataTypeToDouble();
  vtkNew<vtkCellArray> quads;
  vtkNew<vtkUnsignedCharArray> colors;
  colors->SetNumberOfComponents(3);
  colors->SetName("colour");
  for (const auto& c : chains) {
    double dx = c.xj - c.xi, dy = c.yj - c.yi;
    double len = std::hypot(dx, dy);
    if (!(len > 0) || !(fmax > 0)) continue;
    double w = wmax * std::abs(c.fn) / fmax;
    double ox = -dy / len * 0.5 * w, oy = dx / len * 0.5 * w;
    vtkIdType ids[4] = {pts->InsertNextPoint(c.xi + ox, c.yi + oy, 0.01),
                        pts->InsertNextPoint(c.xi - ox, c.yi - oy, 0.01),
                        pts->InsertNextPoint(c.xj - ox, c.yj - oy, 0.01),
                        pts->InsertNextPoint(c.xj + ox, c.yj + oy, 0.01)};
    quads->InsertNextCell(4, ids);
    const Rgb& col = c.fn < 0 ? kTension : kBlack;
    unsigned char rgb[3] = {static_cast<unsigned char>(col[0] * 255),
                            static_cast<unsigned char>(col[1] * 255),
                            static_cast<unsigned char>(col[2] * 255)};
    colors->InsertNextTypedTuple(rgb);
  }
  vtkNew<vtkPolyData> pd;
  pd->SetPoints(pts);
  pd->SetPolys(quads);
  pd->GetCellData()->SetScalars(colors);
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(pd);
  mapper->SetScalarModeToUseCellData();
  mapper->SetColorModeToDirectScalars();
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  actor->GetProperty()->LightingOff();
  actor->GetProperty()->SetAmbient(1.0);
  actor->GetProperty()->SetDiffuse(0.0);
  return actor;
}

vtkSmartPointer<vtkActor> walls_actor(const Box& b, double t) {
  vtkNew<vtkPoints> pts;
  vtkNew<vtkCellArray> quads;
  auto quad = [&](double x0, double y0, double x1, double y1) {
    vtkIdType ids[4] = {pts->InsertNextPoint(x0, y0, 0.02), pts->InsertNextPoint(x1, y0, 0.02),
                        pts->InsertNextPoint(x1, y1, 0.02), pts->InsertNextPoint(x0, y1, 0.02)};
    quads->InsertNextCell(4, ids);
  };
  quad(b.x0 - t, b.y0 - t, b.x0, b.y1 + t); // left
  quad(b.x1, b.y0 - t, b.x1 + t, b.y1 + t); // right
  quad(b.x0 - t, b.y0 - t, b.x1 + t, b.y0); // bottom
  quad(b.x0 - t, b.y1, b.x1 + t, b.y1 + t); // top
  vtkNew<vtkPolyData> pd;
  pd->SetPoints(pts);
  pd->SetPolys(quads);
  return actor_of(pd, kWall);
}

vtkSmartPointer<vtkActor> cells_actor(const Grid& g, const Box& b, vtkLookupTable* lut) {
  vtkNew<vtkPoints> pts;
  pts->SetDataTypeToDouble();
  vtkNew<vtkCellArray> quads;
  vtkNew<vtkDoubleArray> s;
  s->SetName("value");
  double dx = b.w() / g.nx, dy = b.h() / g.ny;
  for (int iy = 0; iy < g.ny; ++iy)
    for (int ix = 0; ix < g.nx; ++ix) {
      double x0 = b.x0 + ix * dx, y0 = b.y0 + iy * dy;
      vtkIdType ids[4] = {
          pts->InsertNextPoint(x0, y0, -0.01), pts->InsertNextPoint(x0 + dx, y0, -0.01),
          pts->InsertNextPoint(x0 + dx, y0 + dy, -0.01), pts->InsertNextPoint(x0, y0 + dy, -0.01)};
      quads->InsertNextCell(4, ids);
      s->InsertNextValue(g.v[static_cast<size_t>(iy * g.nx + ix)]);
    }
  vtkNew<vtkPolyData> pd;
  pd->SetPoints(pts);
  pd->SetPolys(quads);
  pd->GetCellData()->SetScalars(s);
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(pd);
  mapper->SetLookupTable(lut);
  mapper->SetScalarModeToUseCellData();
  mapper->UseLookupTableScalarRangeOn();
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  actor->GetProperty()->LightingOff();
  actor->GetProperty()->SetAmbient(1.0);
  actor->GetProperty()->SetDiffuse(0.0);
  return actor;
}

vtkSmartPointer<vtkActor> grid_lines_actor(int nx, int ny, const Box& b, Rgb color,
                                           double line_px) {
  vtkNew<vtkPoints> pts;
  pts->SetDataTypeToDouble();
  vtkNew<vtkCellArray> lines;
  auto seg = [&](double x0, double y0, double x1, double y1) {
    vtkIdType ids[2] = {pts->InsertNextPoint(x0, y0, 0.015), pts->InsertNextPoint(x1, y1, 0.015)};
    lines->InsertNextCell(2, ids);
  };
  for (int ix = 0; ix <= nx; ++ix) seg(b.x0 + ix * b.w() / nx, b.y0, b.x0 + ix * b.w() / nx, b.y1);
  for (int iy = 0; iy <= ny; ++iy) seg(b.x0, b.y0 + iy * b.h() / ny, b.x1, b.y0 + iy * b.h() / ny);
  return lines_actor(pts, lines, color, line_px);
}

vtkSmartPointer<vtkActor> crosses_actor(const std::vector<std::array<double, 2>>& at, double size,
                                        Rgb color, double line_px) {
  vtkNew<vtkPoints> pts;
  pts->SetDataTypeToDouble();
  vtkNew<vtkCellArray> lines;
  double h = 0.5 * size;
  for (const auto& p : at) {
    vtkIdType a[2] = {pts->InsertNextPoint(p[0] - h, p[1] - h, 0.018),
                      pts->InsertNextPoint(p[0] + h, p[1] + h, 0.018)};
    vtkIdType b[2] = {pts->InsertNextPoint(p[0] - h, p[1] + h, 0.018),
                      pts->InsertNextPoint(p[0] + h, p[1] - h, 0.018)};
    lines->InsertNextCell(2, a);
    lines->InsertNextCell(2, b);
  }
  return lines_actor(pts, lines, color, line_px);
}

void draw_rose(Canvas& canvas, vtkRenderer* view, const Fabric& fab, const std::string& caption) {
  const double s = canvas.font_scale();
  const size_t bins = fab.counts.size();
  double cmax = 0;
  for (double c : fab.counts) cmax = std::max(cmax, c);
  // grid: rings and spokes (below the wedges)
  {
    vtkNew<vtkPoints> pts;
    vtkNew<vtkCellArray> lines;
    for (double rr : {0.25, 0.5, 0.75, 1.0}) {
      std::vector<vtkIdType> ids;
      for (int k = 0; k <= 180; ++k) {
        double a = 2 * kPi * k / 180;
        ids.push_back(pts->InsertNextPoint(rr * std::cos(a), rr * std::sin(a), -0.01));
      }
      lines->InsertNextCell(static_cast<vtkIdType>(ids.size()), ids.data());
    }
    for (int k = 0; k < 12; ++k) {
      double a = 2 * kPi * k / 12;
      vtkIdType ids[2] = {pts->InsertNextPoint(0, 0, -0.01),
                          pts->InsertNextPoint(std::cos(a), std::sin(a), -0.01)};
      lines->InsertNextCell(2, ids);
    }
    view->AddActor(lines_actor(pts, lines, {0.6, 0.6, 0.6}, std::max(1.0, 1.5 * s)));
  }
  if (bins > 0 && cmax > 0) {
    vtkNew<vtkPoints> pts;
    pts->SetDataTypeToDouble();
    vtkNew<vtkCellArray> polys;
    for (size_t b = 0; b < 2 * bins; ++b) {
      double rr = fab.counts[b % bins] / cmax;
      if (rr <= 0) continue;
      std::vector<vtkIdType> ids{pts->InsertNextPoint(0, 0, 0)};
      for (int k = 0; k <= 8; ++k) {
        double a = kPi * (static_cast<double>(b) + k / 8.0) / static_cast<double>(bins);
        ids.push_back(pts->InsertNextPoint(rr * std::cos(a), rr * std::sin(a), 0));
      }
      polys->InsertNextCell(static_cast<vtkIdType>(ids.size()), ids.data());
    }
    vtkNew<vtkPolyData> pd;
    pd->SetPoints(pts);
    pd->SetPolys(polys);
    view->AddActor(actor_of(pd, kRose));
    auto edges = actor_of(pd, {0.1, 0.2, 0.35});
    edges->GetProperty()->SetRepresentationToWireframe();
    edges->GetProperty()->SetLineWidth(static_cast<float>(std::max(1.0, 1.2 * s)));
    edges->SetPosition(0, 0, 0.005);
    view->AddActor(edges);
    // second-order curve of the fabric tensor: expected count per bin N/bins (1 + a cos 2(t - d))
    double total = fab.total();
    vtkNew<vtkPoints> cp;
    std::vector<vtkIdType> ids;
    for (int k = 0; k <= 360; ++k) {
      double a = 2 * kPi * k / 360;
      double rr = total / static_cast<double>(bins) *
                  std::max(0.0, 1 + fab.anisotropy * std::cos(2 * (a - fab.direction))) / cmax;
      ids.push_back(cp->InsertNextPoint(rr * std::cos(a), rr * std::sin(a), 0.01));
    }
    vtkNew<vtkCellArray> curve;
    curve->InsertNextCell(static_cast<vtkIdType>(ids.size()), ids.data());
    view->AddActor(lines_actor(cp, curve, kEllipse, std::max(2.0, 4.0 * s)));
  }
  for (int k = 0; k < 12; ++k) {
    int deg = 30 * k;
    double a = deg * kPi / 180;
    canvas.world_text(view, std::to_string(deg) + "\xC2\xB0", 1.14 * std::cos(a),
                      1.14 * std::sin(a), 24 * s, 1, 1, {0.25, 0.25, 0.25});
  }
  char buf[160];
  std::snprintf(buf, sizeof buf, "a = %.3f,  theta_a = %.1f\xC2\xB0,  N = %.0f", fab.anisotropy,
                fab.direction * 180 / kPi, fab.total());
  canvas.world_text(view, buf, 0.0, -1.32, 28 * s, 1, 1);
  if (!caption.empty()) canvas.world_text(view, caption, 0.0, 1.32, 28 * s, 1, 1);
}

Box frame_box(const Frame& f) {
  return Box{f.wall[0], f.wall[2], f.wall[1], f.wall[3]};
}

double mean_radius(const Frame& f) {
  if (f.r.empty()) return 0.02 * std::min(f.width(), f.height());
  double s = 0;
  for (double r : f.r) s += r;
  return s / static_cast<double>(f.r.size());
}

} // namespace mhdem::render
