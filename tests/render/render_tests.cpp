// Tests of mhdem-render (issue 7): pure functions, then the CLI on synthetic result files made by
// make_fixtures.py, run with DISPLAY unset (the renderer starts its own Xvfb).
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <vtkCellData.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPNGReader.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkUnsignedCharArray.h>
#include <vtkXMLPolyDataReader.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <regex>
#include <sstream>
#include <string>

#include "analysis.hpp"
#include "result.hpp"

namespace fs = std::filesystem;
using namespace mhdem::render;

namespace {

const std::string kBin = MHDEM_RENDER_BIN;
const std::string kFix = MHDEM_RENDER_FIXTURES;
const std::string kGolden = MHDEM_RENDER_GOLDEN;

std::string fixture(const std::string& name) {
  return kFix + "/" + name;
}

std::string out_path(const std::string& name) {
  fs::create_directories(MHDEM_RENDER_OUT);
  return std::string(MHDEM_RENDER_OUT) + "/" + name;
}

struct CliRun {
  int rc = -1;
  std::string err; // stderr
};

// Runs mhdem-render with DISPLAY unset; `env` is extra "VAR=value" words for env(1).
CliRun render(const std::string& args, const std::string& env = "") {
  static int counter = 0;
  std::string err =
      out_path("stderr_" + std::to_string(getpid()) + "_" + std::to_string(counter++) + ".txt");
  std::string cmd = "env -u DISPLAY " + env + " " + kBin + " " + args + " 2>" + err;
  int status = std::system(cmd.c_str());
  CliRun r;
  r.rc = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  std::ifstream in(err);
  std::stringstream ss;
  ss << in.rdbuf();
  r.err = ss.str();
  return r;
}

struct Image {
  int w = 0, h = 0;
  std::vector<unsigned char> rgb; // row 0 = bottom (VTK order)
  std::array<int, 3> at(int x, int y) const {
    size_t k = 3 * (static_cast<size_t>(y) * static_cast<size_t>(w) + static_cast<size_t>(x));
    return {rgb[k], rgb[k + 1], rgb[k + 2]};
  }
};

Image read_png(const std::string& path) {
  Image im;
  if (!fs::exists(path)) return im;
  vtkNew<vtkPNGReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  vtkImageData* data = reader->GetOutput();
  int dims[3];
  data->GetDimensions(dims);
  im.w = dims[0];
  im.h = dims[1];
  auto* arr = vtkUnsignedCharArray::SafeDownCast(data->GetPointData()->GetScalars());
  int comps = arr->GetNumberOfComponents();
  im.rgb.resize(3 * static_cast<size_t>(im.w) * static_cast<size_t>(im.h));
  for (vtkIdType p = 0; p < static_cast<vtkIdType>(im.w) * im.h; ++p)
    for (int c = 0; c < 3; ++c)
      im.rgb[static_cast<size_t>(3 * p + c)] = arr->GetValue(p * comps + std::min(c, comps - 1));
  return im;
}

double grey_variance(const Image& im) {
  double s = 0, s2 = 0;
  size_t n = static_cast<size_t>(im.w) * static_cast<size_t>(im.h);
  for (size_t p = 0; p < n; ++p) {
    double g = (im.rgb[3 * p] + im.rgb[3 * p + 1] + im.rgb[3 * p + 2]) / 3.0;
    s += g;
    s2 += g * g;
  }
  double m = s / static_cast<double>(n);
  return s2 / static_cast<double>(n) - m * m;
}

size_t count_red(const Image& im) {
  size_t n = 0;
  for (int y = 0; y < im.h; ++y)
    for (int x = 0; x < im.w; ++x) {
      auto c = im.at(x, y);
      n += c[0] > 150 && c[1] < 80 && c[2] < 80;
    }
  return n;
}

// Pixels of the rose wedges (steel blue fill).
std::vector<char> rose_mask(const Image& im) {
  std::vector<char> m(static_cast<size_t>(im.w) * static_cast<size_t>(im.h), 0);
  for (int y = 0; y < im.h; ++y)
    for (int x = 0; x < im.w; ++x) {
      auto c = im.at(x, y);
      m[static_cast<size_t>(y * im.w + x)] =
          std::abs(c[0] - 69) < 30 && std::abs(c[1] - 130) < 30 && std::abs(c[2] - 181) < 30;
    }
  return m;
}

struct BBox {
  int x0 = 1 << 30, y0 = 1 << 30, x1 = -1, y1 = -1;
  int w() const { return x1 - x0 + 1; }
  int h() const { return y1 - y0 + 1; }
};

BBox bbox(const std::vector<char>& m, int w, int h) {
  BBox b;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      if (m[static_cast<size_t>(y * w + x)]) {
        b.x0 = std::min(b.x0, x);
        b.x1 = std::max(b.x1, x);
        b.y0 = std::min(b.y0, y);
        b.y1 = std::max(b.y1, y);
      }
  return b;
}

void expect_png(const std::string& args, const std::string& png, int w, int h) {
  CliRun r = render(args + " -o " + png + " --quiet");
  ASSERT_EQ(r.rc, 0) << r.err;
  Image im = read_png(png);
  EXPECT_EQ(im.w, w);
  if (h > 0) {
    EXPECT_EQ(im.h, h);
  }
  EXPECT_GT(im.h, 64);
  EXPECT_GT(grey_variance(im), 100.0) << png << " looks blank";
}

} // namespace

// ---------------------------------------------------------------- pure functions

TEST(Fabric, IsotropicNormalsGiveZeroAnisotropy) {
  std::vector<double> nx, ny;
  for (int k = 0; k < 360; ++k) {
    double a = (k + 0.5) * std::numbers::pi / 360;
    nx.push_back(std::cos(a));
    ny.push_back(std::sin(a));
  }
  Fabric f = fabric_from_normals(nx, ny, 18);
  ASSERT_EQ(f.counts.size(), 18u);
  for (double c : f.counts) EXPECT_DOUBLE_EQ(c, 20.0);
  EXPECT_NEAR(f.anisotropy, 0.0, 1e-12);
  EXPECT_NEAR(f.tensor[0] + f.tensor[3], 1.0, 1e-12);
}

TEST(Fabric, VerticalNormalsPointUp) {
  // normals +-y and a few tilted; also opposite normals (-n) count in the same bin
  std::vector<double> nx{0, 0, 0.1, -0.1, 0}, ny{1, -1, 0.995, 0.995, 1};
  Fabric f = fabric_from_normals(nx, ny, 18);
  EXPECT_GT(f.tensor[3], f.tensor[0]);
  EXPECT_NEAR(f.direction, std::numbers::pi / 2, 1e-9);
  EXPECT_GT(f.anisotropy, 1.5);
  EXPECT_DOUBLE_EQ(f.counts[9] + f.counts[8], 5.0);
}

TEST(Fabric, PureShearDirections) {
  std::vector<double> nx{1, -1}, ny{0, 0};
  Fabric f = fabric_from_normals(nx, ny, 4);
  EXPECT_DOUBLE_EQ(f.counts[0], 2.0); // theta 0 and pi mod pi -> bin 0
  EXPECT_NEAR(f.anisotropy, 2.0, 1e-12);
  EXPECT_NEAR(f.direction, 0.0, 1e-12);
}

TEST(Chains, FromContactsIncludeWallsAndSkipZeroForce) {
  Frame f;
  f.id = {10, 11};
  f.x = {1, 3};
  f.y = {1, 1};
  f.r = {1, 1};
  f.wall = {0, 4, 0, 2};
  f.ci = {10, 10, 11};
  f.cj = {11, -3, -2};
  f.fn = {5, -2, 0};
  f.fs = {0, 0, 0};
  f.cnx = {1, 0, 1};
  f.cny = {0, -1, 0};
  f.bonded = {1, 0, 0};
  auto ch = chains_from_contacts(f);
  ASSERT_EQ(ch.size(), 2u);
  EXPECT_FALSE(ch[0].wall);
  EXPECT_TRUE(ch[0].bonded);
  EXPECT_DOUBLE_EQ(ch[0].xj, 3.0);
  EXPECT_TRUE(ch[1].wall);
  EXPECT_DOUBLE_EQ(ch[1].yj, 0.0); // bottom wall
  EXPECT_DOUBLE_EQ(ch[1].fn, -2.0);
}

TEST(Result, ResolvesLabelsAndIndices) {
  Result r(fixture("basic.h5"));
  ASSERT_EQ(r.count(), 6);
  EXPECT_EQ(r.resolve("O"), 1);
  EXPECT_EQ(r.resolve("C"), 4);
  EXPECT_EQ(r.resolve("start"), 0);
  EXPECT_EQ(r.resolve("0"), 0);
  EXPECT_EQ(r.resolve("-1"), 5);
  EXPECT_THROW(r.resolve("D"), RenderError);
  EXPECT_THROW(r.resolve("6"), RenderError);
  Frame a = r.frame(2);
  EXPECT_TRUE(a.force_chains.has_value());
  EXPECT_EQ(a.fabric.size(), 3u);
  EXPECT_TRUE(a.apr_rate.has_value());
  EXPECT_FALSE(r.frame(1).force_chains.has_value());
  // the recorded chains match those built from the contacts
  auto built = chains_from_contacts(a);
  ASSERT_EQ(built.size(), a.force_chains->size());
  for (size_t k = 0; k < built.size(); ++k) {
    EXPECT_DOUBLE_EQ(built[k].fn, (*a.force_chains)[k].fn);
    EXPECT_DOUBLE_EQ(built[k].yj, (*a.force_chains)[k].yj);
  }
  // the recorded fabric matches the computed one
  Fabric rec = a.fabric.at("all"), comp = fabric_from_contacts(a, "all", 18);
  for (size_t k = 0; k < 18; ++k) EXPECT_DOUBLE_EQ(rec.counts[k], comp.counts[k]);
  EXPECT_NEAR(rec.anisotropy, comp.anisotropy, 1e-9);
  EXPECT_NE(r.conditions().find("T = 283 K"), std::string::npos);
  EXPECT_NE(r.conditions().find("S_MH = 25 %"), std::string::npos);
}

// ---------------------------------------------------------------- the CLI

TEST(Cli, ForceChainsPngOfRequestedSize) {
  expect_png("force-chains " + fixture("basic.h5") + " --at A --breaks --width 800 --height 1200",
             out_path("fc_A.png"), 800, 1200);
}

TEST(Cli, ForceChainsDefaultSizeFromAspect) {
  std::string png = out_path("fc_default.png");
  expect_png("force-chains " + fixture("basic.h5") + " --at O", png, 1600, 0);
  Image im = read_png(png);
  EXPECT_GT(im.h, im.w); // a tall specimen gives a tall image
}

TEST(Cli, FabricRoseEverySet) {
  for (std::string set : {"all", "force", "bonded"})
    expect_png("fabric-rose " + fixture("basic.h5") + " --at A --set " + set + " --width 600",
               out_path("rose_" + set + ".png"), 600, 0);
  // computed from contacts where /fabric is absent
  expect_png("fabric-rose " + fixture("basic.h5") + " --at B --width 600", out_path("rose_B.png"),
             600, 0);
}

TEST(Cli, FieldEveryQuantity) {
  for (std::string q : {"apr", "pore_pressure", "spin", "displacement", "breakage"})
    expect_png("field " + fixture("basic.h5") + " --at B --quantity " + q + " --width 700",
               out_path("field_" + q + ".png"), 700, 0);
}

TEST(Cli, SampleAndPanel) {
  expect_png("sample " + fixture("basic.h5") + " --at O --width 700", out_path("sample.png"), 700,
             0);
  expect_png("panel " + fixture("basic.h5") +
                 " --at O,A,B,C --quantity apr --width 1600 "
                 "--height 900",
             out_path("panel_apr.png"), 1600, 900);
  expect_png("panel " + fixture("basic.h5") + " --at O,-1 --view force-chains --width 1000",
             out_path("panel_fc.png"), 1000, 0);
  expect_png("panel " + fixture("basic.h5") + " --at A,B --view fabric-rose --width 1000",
             out_path("panel_rose.png"), 1000, 0);
}

TEST(Cli, TensileBondsAreRedCompressionIsNot) {
  std::string t = out_path("red_tension.png"), c = out_path("red_compression.png");
  ASSERT_EQ(
      render("force-chains " + fixture("basic.h5") + " --at A --breaks --width 800 -o " + t).rc, 0);
  ASSERT_EQ(render("force-chains " + fixture("compression.h5") + " --at A --width 800 -o " + c).rc,
            0);
  size_t red_t = count_red(read_png(t)), red_c = count_red(read_png(c));
  std::printf("red pixels: tension %zu, compression %zu\n", red_t, red_c);
  EXPECT_GT(red_t, 100u);
  EXPECT_EQ(red_c, 0u);
}

TEST(Cli, IsotropicRoseIsCentrallySymmetric) {
  std::string png = out_path("rose_iso.png");
  ASSERT_EQ(render("fabric-rose " + fixture("iso.h5") + " --width 800 -o " + png).rc, 0);
  Image im = read_png(png);
  auto m = rose_mask(im);
  BBox b = bbox(m, im.w, im.h);
  ASSERT_GT(b.w(), 100);
  // centre of the bounding box; every wedge pixel's point reflection is a wedge pixel within 1 px
  int sx = b.x0 + b.x1, sy = b.y0 + b.y1;
  size_t bad = 0, total = 0;
  for (int y = b.y0; y <= b.y1; ++y)
    for (int x = b.x0; x <= b.x1; ++x) {
      if (!m[static_cast<size_t>(y * im.w + x)]) continue;
      ++total;
      int rx = sx - x, ry = sy - y;
      bool ok = false;
      for (int dy = -1; dy <= 1 && !ok; ++dy)
        for (int dx = -1; dx <= 1 && !ok; ++dx) {
          int xx = rx + dx, yy = ry + dy;
          ok = xx >= 0 && yy >= 0 && xx < im.w && yy < im.h &&
               m[static_cast<size_t>(yy * im.w + xx)];
        }
      bad += !ok;
    }
  std::printf("iso rose: bbox %d x %d px, %zu of %zu wedge pixels off by more than 1 px\n", b.w(),
              b.h(), bad, total);
  EXPECT_EQ(bad, 0u);
  EXPECT_LE(std::abs(b.w() - b.h()), 1);
}

TEST(Cli, VerticalRoseIsTallerThanWide) {
  std::string png = out_path("rose_vertical.png");
  ASSERT_EQ(render("fabric-rose " + fixture("vertical.h5") + " --width 800 -o " + png).rc, 0);
  Image im = read_png(png);
  BBox b = bbox(rose_mask(im), im.w, im.h);
  std::printf("vertical rose: bbox %d x %d px\n", b.w(), b.h());
  EXPECT_GT(b.h(), 1.5 * b.w());
}

// Golden image: a tiny force-chain scene compared with tests/render/golden/force_chains.png by the
// mean absolute difference per channel. The reference is bit-identical on the same Mesa/llvmpipe
// and VTK; the tolerance (1.0 of 255) absorbs small anti-aliasing and font-hinting changes of
// another Mesa or FreeType version while a moved, recoloured, missing or resized element (a chain
// changes ~1 % of the pixels by ~200) still fails. Regenerate on purpose only:
// tests/render/regenerate_golden.sh (or MHDEM_RENDER_REGENERATE_GOLDEN=1 for this test).
TEST(Cli, GoldenImage) {
  const std::string ref = kGolden + "/force_chains.png";
  const std::string png = out_path("golden_now.png");
  const std::string args = "force-chains " + fixture("golden.h5") + " --width 480 --quiet -o ";
  if (std::getenv("MHDEM_RENDER_REGENERATE_GOLDEN")) {
    ASSERT_EQ(render(args + ref).rc, 0);
    GTEST_SKIP() << "regenerated " << ref;
  }
  ASSERT_TRUE(fs::exists(ref)) << ref << " missing: run tests/render/regenerate_golden.sh";
  ASSERT_EQ(render(args + png).rc, 0);
  Image a = read_png(png), b = read_png(ref);
  ASSERT_EQ(a.w, b.w);
  ASSERT_EQ(a.h, b.h);
  double sum = 0;
  for (size_t k = 0; k < a.rgb.size(); ++k) sum += std::abs(int(a.rgb[k]) - int(b.rgb[k]));
  double mad = sum / static_cast<double>(a.rgb.size());
  std::printf("golden: mean absolute difference %.4f (tolerance 1.0)\n", mad);
  EXPECT_LT(mad, 1.0);
}

TEST(Cli, ExportVtkReadsBack) {
  const std::string dir = out_path("vtk");
  fs::remove_all(dir);
  CliRun r = render("export-vtk " + fixture("basic.h5") + " -o " + dir + " --quiet");
  ASSERT_EQ(r.rc, 0) << r.err;
  Result res(fixture("basic.h5"));
  for (int k = 0; k < res.count(); ++k) {
    Frame f = res.frame(k);
    vtkNew<vtkXMLPolyDataReader> p;
    p->SetFileName((dir + "/particles_" + std::to_string(k) + ".vtp").c_str());
    p->Update();
    EXPECT_EQ(p->GetOutput()->GetNumberOfPoints(), static_cast<vtkIdType>(f.id.size()));
    EXPECT_EQ(p->GetOutput()->GetNumberOfVerts(), static_cast<vtkIdType>(f.id.size()));
    for (const char* name : {"id", "radius", "velocity", "spin", "stress"})
      EXPECT_NE(p->GetOutput()->GetPointData()->GetArray(name), nullptr) << name;
    vtkNew<vtkXMLPolyDataReader> c;
    c->SetFileName((dir + "/contacts_" + std::to_string(k) + ".vtp").c_str());
    c->Update();
    EXPECT_EQ(c->GetOutput()->GetNumberOfCells(), static_cast<vtkIdType>(f.ci.size()));
    EXPECT_EQ(c->GetOutput()->GetNumberOfLines(), static_cast<vtkIdType>(f.ci.size()));
    for (const char* name : {"fn", "fs", "bonded", "normal", "wall"})
      EXPECT_NE(c->GetOutput()->GetCellData()->GetArray(name), nullptr) << name;
  }
  std::ifstream pvd(dir + "/basic.pvd");
  std::stringstream ss;
  ss << pvd.rdbuf();
  std::string text = ss.str();
  size_t n = 0;
  for (size_t pos = text.find("<DataSet"); pos != std::string::npos;
       pos = text.find("<DataSet", pos + 1))
    ++n;
  EXPECT_EQ(n, 2u * static_cast<size_t>(res.count()));
}

// ---------------------------------------------------------------- errors: one line, exit 2

void expect_error(const CliRun& r, const std::string& contains) {
  EXPECT_EQ(r.rc, 2) << r.err;
  EXPECT_NE(r.err.find(contains), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
}

TEST(Errors, BadInputIsOneLineExit2) {
  const std::string png = " -o " + out_path("never.png");
  expect_error(render("force-chains " + fixture("missing.h5") + png),
               "missing.h5: expected an existing mhdem result file, got no such file");
  expect_error(render("force-chains " + fixture("not_hdf5.h5") + png),
               "not_hdf5.h5: expected an HDF5 file (an mhdem result), got a file that is not HDF5");
  expect_error(
      render("force-chains " + fixture("not_mhdem.h5") + png),
      "not_mhdem.h5: /@format: expected \"mhdem-result\" (an mhdem result file), got none");
  expect_error(render("panel " + fixture("basic.h5") + " --at O,A,Z" + png),
               "basic.h5: /snapshots@label: expected a snapshot labelled \"Z\"");
  expect_error(render("field " + fixture("basic.h5") + " --at 9" + png),
               "basic.h5: /snapshots/9: expected an existing snapshot (0..5), got 9");
  expect_error(render("field " + fixture("compression.h5") + " --quantity pore_pressure" + png),
               "compression.h5: /snapshots/5/fluid/pressure: expected a pore-fluid grid");
  expect_error(render("field " + fixture("compression.h5") + " --quantity breakage" + png),
               "compression.h5: /bond_breaks: expected a table bond_breaks");
  expect_error(render("field " + fixture("basic.h5") + " --quantity nope" + png), "--quantity");
}

TEST(Errors, NoXvfbNamesThePackage) {
  CliRun r = render("force-chains " + fixture("basic.h5") + " -o " + out_path("never.png"),
                    "MHDEM_XVFB=/nonexistent/Xvfb");
  expect_error(r, "install the package xvfb");
}

TEST(Errors, XvfbIsStoppedOnAnErrorAfterStart) {
  // The PNG cannot be written: the error comes after Xvfb started; it must be gone afterwards.
  CliRun r = render("force-chains " + fixture("basic.h5") + " -o /nonexistent/dir/x.png",
                    "MHDEM_RENDER_DEBUG=1");
  EXPECT_EQ(r.rc, 2) << r.err;
  std::smatch m;
  ASSERT_TRUE(std::regex_search(r.err, m, std::regex("Xvfb pid ([0-9]+) on display :([0-9]+)")))
      << r.err;
  pid_t pid = std::stoi(m[1].str());
  EXPECT_NE(kill(pid, 0), 0) << "Xvfb " << pid << " still running";
  EXPECT_FALSE(fs::exists("/tmp/.X" + m[2].str() + "-lock") &&
               fs::exists("/proc/" + std::to_string(pid)));
}
