#include "commands.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <numbers>

#include "analysis.hpp"
#include "draw.hpp"
#include "export_vtk.hpp"
#include "headless.hpp"
#include "result.hpp"

namespace mhdem::render {

std::vector<std::string> split_list(const std::string& s) {
  std::vector<std::string> out;
  size_t pos = 0;
  while (pos <= s.size()) {
    size_t end = s.find(',', pos);
    if (end == std::string::npos) end = s.size();
    std::string item = s.substr(pos, end - pos);
    item.erase(0, item.find_first_not_of(' '));
    while (!item.empty() && item.back() == ' ') item.pop_back();
    if (!item.empty()) out.push_back(item);
    pos = end + 1;
  }
  return out;
}

namespace {

constexpr Rgb kBreakMark{0.1, 0.35, 0.95};
constexpr Rgb kSand{0.90, 0.80, 0.62};
constexpr Rgb kGridLine{0.0, 0.3, 0.85};

// Pixel layout of a figure: title band on top, optional colour-bar band on the right.
struct Layout {
  double s = 1;       // font scale (width / 1600)
  double title = 0;   // px
  double margin = 0;  // px
  double bar = 0;     // px (0 without a colour bar)
  double caption = 0; // px above each panel
};

Layout layout_for(int width, bool bar, bool captions, int title_lines) {
  Layout l;
  l.s = std::max(0.35, width / 1600.0);
  l.title = (18 + 44 * title_lines) * l.s;
  l.margin = 36 * l.s;
  l.bar = bar ? 330 * l.s : 0;
  l.caption = captions ? 96 * l.s : 0;
  return l;
}

Box padded(const Box& b, double pad) {
  return Box{b.x0 - pad, b.y0 - pad, b.x1 + pad, b.y1 + pad};
}

int default_height(const Layout& l, int width, const Box& world, int panels) {
  double plot_w = (width - 2 * l.margin - l.bar - (panels - 1) * l.margin) / panels;
  double h = l.title + l.caption + 2 * l.margin + plot_w * world.h() / world.w();
  return std::clamp(static_cast<int>(std::lround(h)), 120, 16384);
}

void title_lines(Canvas& c, const Layout& l, const std::vector<std::string>& lines) {
  double y = c.height() - 14 * l.s;
  for (size_t k = 0; k < lines.size(); ++k) {
    if (lines[k].empty()) continue;
    // Shrunk to fit the width: Arial's mean advance is about 0.55 of the font size (0.6 bold).
    const double nominal = (k == 0 ? 36 : 29) * l.s;
    const double fit = (c.width() - 2.0 * l.margin) /
                       ((k == 0 ? 0.6 : 0.55) * static_cast<double>(lines[k].size()));
    c.text(lines[k], l.margin, y, std::min(nominal, fit), 0, 2, k == 0);
    y -= 44 * l.s;
  }
}

std::string headline(const Result& res, const std::string& what) {
  std::string name = res.scene_name();
  return name.empty() ? what : name + ": " + what;
}

// One field to colour: per disk or per cell.
struct Field {
  bool cells = false;
  std::vector<double> values; // per disk (cells = false) or row-major grid
  Grid grid;
  std::string title; // bar title with unit
  std::string kind;  // diverging | sequential
  std::vector<std::array<double, 2>> marks;
};

Field field_of(const Result& res, const Frame& f, const std::string& q) {
  Field fd;
  if (q == "spin") {
    fd.values = f.omega;
    fd.title = "spin omega [rad/s]";
    fd.kind = "diverging";
  } else if (q == "displacement") {
    Frame ref = res.frame(0);
    fd.values = displacement(f, ref);
    for (double& v : fd.values) v *= 1e3;
    fd.title = "displacement |u| [mm]";
    fd.kind = "sequential";
  } else if (q == "breakage") {
    auto breaks = res.bond_breaks();
    fd.values = breakage(f, breaks);
    for (const auto& b : breaks)
      if (b.time <= f.time) fd.marks.push_back({b.x, b.y});
    fd.title = "broken bonds per disk [1]";
    fd.kind = "sequential";
  } else if (q == "apr") {
    fd.cells = true;
    fd.grid = apr_of(f);
    fd.title = "APR [rad/s]";
    fd.kind = "diverging";
  } else if (q == "pore_pressure") {
    if (f.pressure.empty())
      res.h5().fail(f.group + "/fluid/pressure",
                    "a pore-fluid grid (a run with pore_fluid in grid mode writes it)", "none");
    fd.cells = true;
    fd.grid = f.pressure;
    for (double& v : fd.grid.v) v /= 1e6;
    fd.title = "pore pressure [MPa]";
    fd.kind = "sequential";
  } else {
    throw RenderError("--quantity: expected apr, pore_pressure, spin, displacement or breakage, "
                      "got \"" +
                      q + "\"");
  }
  return fd;
}

void range_of(const Field& fd, double& lo, double& hi) {
  const auto& v = fd.cells ? fd.grid.v : fd.values;
  for (double x : v) {
    if (!std::isfinite(x)) continue;
    lo = std::min(lo, x);
    hi = std::max(hi, x);
  }
}

void finish_range(const std::string& kind, double& lo, double& hi) {
  if (!(lo <= hi)) lo = hi = 0;
  if (kind == "diverging") {
    double m = std::max(std::abs(lo), std::abs(hi));
    lo = -m;
    hi = m;
  } else if (lo >= 0 && kind == "sequential") {
    lo = 0;
  }
  if (!(hi > lo)) hi = lo + 1;
}

void add_field(vtkRenderer* view, const Frame& f, const Field& fd, vtkLookupTable* lut) {
  const Box box = frame_box(f);
  const double rm = mean_radius(f);
  if (fd.cells) {
    view->AddActor(cells_actor(fd.grid, box, lut));
    view->AddActor(disk_edges_actor(f, {0.25, 0.25, 0.25}, 1.0));
  } else {
    view->AddActor(disks_actor(f, fd.values, lut));
  }
  if (!fd.marks.empty()) view->AddActor(crosses_actor(fd.marks, 1.2 * rm, kBreakMark, 2.0));
  view->AddActor(walls_actor(box, 0.5 * rm));
}

double chain_fmax(const std::vector<Chain>& chains) {
  double m = 0;
  for (const auto& c : chains) m = std::max(m, std::abs(c.fn));
  return m;
}

void add_chains(vtkRenderer* view, const Result& res, const Frame& f,
                const std::vector<Chain>& chains, double fmax, bool breaks) {
  const Box box = frame_box(f);
  const double rm = mean_radius(f);
  view->AddActor(disks_actor(f, {}, nullptr, kDiskGrey));
  view->AddActor(chains_actor(chains, 0.8 * rm, fmax));
  if (breaks && res.has_bond_breaks()) {
    std::vector<std::array<double, 2>> at;
    for (const auto& b : res.bond_breaks())
      if (b.time <= f.time) at.push_back({b.x, b.y});
    view->AddActor(crosses_actor(at, 1.2 * rm, kBreakMark, 2.0));
  }
  view->AddActor(walls_actor(box, 0.5 * rm));
}

std::string chain_note(double fmax, size_t n, size_t tension) {
  return "black: compression, red: tension (" + std::to_string(tension) + " of " +
         std::to_string(n) + "); width ~ |F_n|, max |F_n| = " + format_number(fmax) + " N";
}

PxRect plot_rect(const Canvas& c, const Layout& l, int panel, int panels) {
  double plot_w = (c.width() - 2 * l.margin - l.bar - (panels - 1) * l.margin) / panels;
  double x0 = l.margin + panel * (plot_w + l.margin);
  return PxRect{x0, l.margin, x0 + plot_w, c.height() - l.title - l.caption};
}

PxRect bar_rect(const Canvas& c, const Layout& l) {
  double x0 = c.width() - l.bar + 40 * l.s;
  double top = c.height() - l.title - l.caption;
  double h = std::min(top - l.margin, 900.0 * l.s);
  double y0 = l.margin + 0.5 * (top - l.margin - h);
  return PxRect{x0, y0, x0 + 250 * l.s, y0 + h};
}

void done(const Options& o, const std::string& out, std::chrono::steady_clock::time_point start) {
  if (o.quiet) return;
  double ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  std::fprintf(stderr, "mhdem-render %s: wrote %s (%.0f ms)\n", o.command.c_str(), out.c_str(), ms);
}

int width_of(const Options& o) {
  if (o.width < 64 || o.width > 16384)
    throw RenderError("--width: expected 64..16384 pixels, got " + std::to_string(o.width));
  if (o.height != 0 && (o.height < 64 || o.height > 16384))
    throw RenderError("--height: expected 64..16384 pixels, got " + std::to_string(o.height));
  return o.width;
}

int cmd_force_chains(const Options& o, const Result& res) {
  const int W = width_of(o);
  Frame f = res.frame(res.resolve(o.at.empty() ? "-1" : o.at));
  auto chains = chains_of(f);
  double fmax = chain_fmax(chains);
  size_t tension = 0;
  for (const auto& c : chains) tension += c.fn < 0;
  Layout l = layout_for(W, false, false, 3);
  const double rm = mean_radius(f);
  Box world = padded(frame_box(f), 0.5 * rm);
  int H = o.height ? o.height : default_height(l, W, world, 1);
  ensure_display();
  Canvas c(W, H);
  vtkRenderer* view = c.add_view(world, plot_rect(c, l, 0, 1));
  add_chains(view, res, f, chains, fmax, o.breaks);
  title_lines(
      c, l,
      {headline(res, "force chains, " + Result::moment_text(f)), res.conditions(),
       chain_note(fmax, chains.size(), tension) + (f.force_chains ? "" : "  [from contacts]")});
  c.write_png(o.output);
  return 0;
}

int cmd_fabric_rose(const Options& o, const Result& res) {
  const int W = width_of(o);
  if (o.set != "all" && o.set != "force" && o.set != "bonded")
    throw RenderError("--set: expected all, force or bonded, got \"" + o.set + "\"");
  Frame f = res.frame(res.resolve(o.at.empty() ? "-1" : o.at));
  Fabric fab = fabric_of(f, o.set);
  Layout l = layout_for(W, false, false, 2);
  Box world{-1.45, -1.45, 1.45, 1.45};
  int H = o.height ? o.height : default_height(l, W, world, 1);
  ensure_display();
  Canvas c(W, H);
  vtkRenderer* view = c.add_view(world, plot_rect(c, l, 0, 1));
  std::string setname = o.set == "all"     ? "all contacts"
                        : o.set == "force" ? "force-carrying contacts"
                                           : "bonded contacts";
  draw_rose(c, view, fab, "");
  title_lines(c, l,
              {headline(res, "fabric rose (" + setname + "), " + Result::moment_text(f)),
               res.conditions() + (f.fabric.count(o.set) ? "" : "  [from contacts]")});
  c.write_png(o.output);
  return 0;
}

int cmd_field(const Options& o, const Result& res) {
  const int W = width_of(o);
  Frame f = res.frame(res.resolve(o.at.empty() ? "-1" : o.at));
  Field fd = field_of(res, f, o.quantity);
  double lo = INFINITY, hi = -INFINITY;
  range_of(fd, lo, hi);
  finish_range(fd.kind, lo, hi);
  Layout l = layout_for(W, true, false, 2);
  const double rm = mean_radius(f);
  Box world = padded(frame_box(f), 0.5 * rm);
  int H = o.height ? o.height : default_height(l, W, world, 1);
  ensure_display();
  Canvas c(W, H);
  auto lut = make_lut(fd.kind, lo, hi);
  vtkRenderer* view = c.add_view(world, plot_rect(c, l, 0, 1));
  add_field(view, f, fd, lut);
  c.colour_bar(lut, fd.title, bar_rect(c, l));
  title_lines(c, l, {headline(res, o.quantity + ", " + Result::moment_text(f)), res.conditions()});
  c.write_png(o.output);
  return 0;
}

int cmd_sample(const Options& o, const Result& res) {
  const int W = width_of(o);
  Frame f = res.frame(res.resolve(o.at.empty() ? "0" : o.at));
  Layout l = layout_for(W, false, false, 3);
  const double rm = mean_radius(f);
  const Box box = frame_box(f);
  Box world = padded(box, 0.5 * rm);
  int H = o.height ? o.height : default_height(l, W, world, 1);
  ensure_display();
  Canvas c(W, H);
  vtkRenderer* view = c.add_view(world, plot_rect(c, l, 0, 1));
  view->AddActor(disks_actor(f, {}, nullptr, kSand));
  view->AddActor(disk_edges_actor(f, {0.45, 0.35, 0.2}, std::max(1.0, 1.0 * l.s)));
  std::string grid_note;
  if (!f.pressure.empty()) {
    view->AddActor(
        grid_lines_actor(f.pressure.nx, f.pressure.ny, box, kGridLine, std::max(2.0, 2.5 * l.s)));
    grid_note = "fluid grid " + std::to_string(f.pressure.nx) + " \xC3\x97 " +
                std::to_string(f.pressure.ny) + " cells";
  } else {
    grid_note = "no fluid grid in this file (dry or lumped pore fluid)";
  }
  view->AddActor(walls_actor(box, 0.5 * rm));
  char size[200];
  std::snprintf(size, sizeof size, "%zu disks, box %.4g m \xC3\x97 %.4g m; %s", f.id.size(),
                f.width(), f.height(), grid_note.c_str());
  title_lines(c, l, {headline(res, "specimen, " + Result::moment_text(f)), res.conditions(), size});
  c.write_png(o.output);
  return 0;
}

int cmd_panel(const Options& o, const Result& res) {
  const int W = width_of(o);
  auto ats = split_list(o.at.empty() ? "O,A,B,C" : o.at);
  if (ats.empty()) throw RenderError("--at: expected a comma-separated list of moments, got none");
  std::vector<Frame> frames;
  for (const auto& a : ats) frames.push_back(res.frame(res.resolve(a)));
  const int n = static_cast<int>(frames.size());
  const bool field = o.view == "field";
  const bool chains_view = o.view == "force-chains";
  const bool rose = o.view == "fabric-rose";
  if (!field && !chains_view && !rose)
    throw RenderError("--view: expected field, force-chains or fabric-rose, got \"" + o.view +
                      "\"");

  Box world{-1.45, -1.45, 1.45, 1.45};
  if (!rose) {
    // the largest box over the moments, so every panel has the same scale
    double w = 0, h = 0;
    for (const auto& f : frames) {
      w = std::max(w, f.width() + mean_radius(f));
      h = std::max(h, f.height() + mean_radius(f));
    }
    world = Box{0, 0, w, h};
  }
  Layout l = layout_for(W, field, true, 2);
  int H = o.height ? o.height : default_height(l, W, world, n);

  std::vector<Field> fields;
  double lo = INFINITY, hi = -INFINITY, fmax = 0;
  std::vector<std::vector<Chain>> chains;
  std::string kind;
  if (field) {
    for (const auto& f : frames) {
      fields.push_back(field_of(res, f, o.quantity));
      range_of(fields.back(), lo, hi);
    }
    kind = fields.front().kind;
    finish_range(kind, lo, hi);
  }
  if (chains_view) {
    for (const auto& f : frames) {
      chains.push_back(chains_of(f));
      fmax = std::max(fmax, chain_fmax(chains.back()));
    }
  }
  ensure_display();
  Canvas c(W, H);
  vtkSmartPointer<vtkLookupTable> lut;
  if (field) lut = make_lut(kind, lo, hi);
  for (int k = 0; k < n; ++k) {
    const Frame& f = frames[static_cast<size_t>(k)];
    PxRect r = plot_rect(c, l, k, n);
    Box wk = world;
    if (!rose) { // centre this moment's box in the common world extent
      double cx = 0.5 * (f.wall[0] + f.wall[1]), cy = 0.5 * (f.wall[2] + f.wall[3]);
      wk = Box{cx - world.w() / 2, cy - world.h() / 2, cx + world.w() / 2, cy + world.h() / 2};
    }
    vtkRenderer* view = c.add_view(wk, r);
    if (field) add_field(view, f, fields[static_cast<size_t>(k)], lut);
    if (chains_view) add_chains(view, res, f, chains[static_cast<size_t>(k)], fmax, o.breaks);
    if (rose) draw_rose(c, view, fabric_of(f, o.set), "");
    // caption: the label, and under it time, strain and q, sized to the panel
    double cs = std::min(l.s, (r.x1 - r.x0) / 330.0);
    double cx = 0.5 * (r.x0 + r.x1);
    std::string detail = !std::isnan(f.axial_strain) || !std::isnan(f.q)
                             ? (std::isnan(f.axial_strain)
                                    ? std::string()
                                    : "eps_a = " + format_number(f.axial_strain * 100.0) + " %") +
                                   (std::isnan(f.q) ? std::string()
                                                    : (std::isnan(f.axial_strain) ? "" : ", ") +
                                                          std::string("q = ") + format_stress(f.q))
                             : "t = " + format_number(f.time) + " s";
    c.text(f.label, cx, r.y1 + 12 * l.s + 34 * cs, 34 * cs, 1, 0, true);
    c.text(detail, cx, r.y1 + 12 * l.s, 24 * cs, 1, 0, false);
  }
  if (field) c.colour_bar(lut, fields.front().title, bar_rect(c, l));
  std::string what = field ? o.quantity : chains_view ? "force chains" : "fabric roses";
  std::string second = res.conditions();
  if (chains_view)
    second += std::string(second.empty() ? "" : ";  ") +
              "shared width scale, max |F_n| = " + format_number(fmax) + " N, red: tension";
  if (field) second += std::string(second.empty() ? "" : ";  ") + "shared colour scale";
  title_lines(c, l, {headline(res, what + " at " + o.at), second});
  c.write_png(o.output);
  return 0;
}

} // namespace

int run(const Options& o) {
  auto start = std::chrono::steady_clock::now();
  if (o.input.empty())
    throw RenderError("mhdem-render " + o.command + ": expected RUN.h5, got none");
  if (o.output.empty())
    throw RenderError("mhdem-render " + o.command + ": expected -o " +
                      (o.command == "export-vtk" ? "DIR/" : "out.png") + ", got none");
  Result res(o.input);
  int rc = 0;
  if (o.command == "force-chains")
    rc = cmd_force_chains(o, res);
  else if (o.command == "fabric-rose")
    rc = cmd_fabric_rose(o, res);
  else if (o.command == "field")
    rc = cmd_field(o, res);
  else if (o.command == "sample")
    rc = cmd_sample(o, res);
  else if (o.command == "panel") {
    Options p = o;
    if (p.at.empty()) p.at = "O,A,B,C";
    rc = cmd_panel(p, res);
  } else if (o.command == "export-vtk")
    rc = export_vtk(res, o.output, o.quiet);
  else
    throw RenderError("mhdem-render: expected a command (force-chains, fabric-rose, field, sample, "
                      "panel, export-vtk), got \"" +
                      o.command + "\"");
  done(o, o.output, start);
  return rc;
}

} // namespace mhdem::render
