// mhdem-render: off-screen figures and ParaView files from an mhdem result file.
#include <vtkObject.h>

#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>

#include "commands.hpp"
#include "h5read.hpp"
#include "headless.hpp"

namespace {

const char* kUsage = R"(usage: mhdem-render COMMAND RUN.h5 [options]

commands:
  force-chains   contact forces as segments (width ~ |F_n|, black compression, red tension)
  fabric-rose    polar histogram of contact normals with the fabric-tensor curve
  field          disks or cells coloured by --quantity, with a colour bar
  sample         the specimen with the fluid grid over it
  panel          several moments side by side (--at O,A,B,C), shared scale, captions
  export-vtk     .vtp particles and contacts per snapshot + a .pvd series (-o DIR/)

options:
  -o PATH            output PNG (export-vtk: output directory)
  --at WHERE         snapshot: a label (O, A, B, C, D, start, end:..., any label) or an index
                     (0 = first, -1 = last); panel: a comma-separated list (default O,A,B,C).
                     Default: last snapshot (sample: first)
  --width PX         image width (default 1600)
  --height PX        image height (default: from the box aspect)
  --set S            fabric-rose / panel --view fabric-rose: all | force | bonded (default all)
  --quantity Q       field / panel: apr | pore_pressure | spin | displacement | breakage
                     (default apr)
  --view V           panel: field | force-chains | fabric-rose (default field)
  --breaks           force-chains / panel: mark where bonds broke (blue crosses)
  --quiet            no timing line on stderr

Headless: without a usable DISPLAY a private Xvfb is started and stopped (package xvfb).
Exit status: 0 ok, 2 bad input or no way to render (one-line message), 1 internal error.
)";

bool take(int& k, int argc, char** argv, const std::string& name, std::string& value) {
  std::string a = argv[k];
  if (a == name) {
    if (k + 1 >= argc) throw mhdem::render::RenderError(name + ": expected a value, got none");
    value = argv[++k];
    return true;
  }
  if (a.rfind(name + "=", 0) == 0) {
    value = a.substr(name.size() + 1);
    return true;
  }
  return false;
}

int parse_int(const std::string& name, const std::string& v) {
  try {
    size_t used = 0;
    int x = std::stoi(v, &used);
    if (used == v.size()) return x;
  } catch (...) {
  }
  throw mhdem::render::RenderError(name + ": expected a whole number of pixels, got \"" + v + "\"");
}

} // namespace

int main(int argc, char** argv) {
  using namespace mhdem::render;
  if (!std::getenv("MHDEM_RENDER_VTK_WARNINGS")) vtkObject::GlobalWarningDisplayOff();
  try {
    Options o;
    for (int k = 1; k < argc; ++k) {
      std::string a = argv[k], v;
      if (a == "-h" || a == "--help") {
        std::fputs(kUsage, stdout);
        return 0;
      }
      if (take(k, argc, argv, "-o", v) || take(k, argc, argv, "--output", v))
        o.output = v;
      else if (take(k, argc, argv, "--at", v))
        o.at = v;
      else if (take(k, argc, argv, "--width", v))
        o.width = parse_int("--width", v);
      else if (take(k, argc, argv, "--height", v))
        o.height = parse_int("--height", v);
      else if (take(k, argc, argv, "--set", v))
        o.set = v;
      else if (take(k, argc, argv, "--quantity", v))
        o.quantity = v;
      else if (take(k, argc, argv, "--view", v))
        o.view = v;
      else if (a == "--breaks")
        o.breaks = true;
      else if (a == "--quiet")
        o.quiet = true;
      else if (!a.empty() && a[0] == '-' && a != "-")
        throw RenderError("mhdem-render: expected an option (see --help), got \"" + a + "\"");
      else if (o.command.empty())
        o.command = a;
      else if (o.input.empty())
        o.input = a;
      else
        throw RenderError("mhdem-render: expected one RUN.h5, got a second argument \"" + a + "\"");
    }
    if (o.command.empty()) {
      std::fputs(kUsage, stderr);
      return 2;
    }
    int rc = run(o);
    stop_display();
    return rc;
  } catch (const RenderError& e) {
    stop_display();
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    stop_display();
    std::fprintf(stderr, "mhdem-render: internal error: %s\n", e.what());
    return 1;
  }
}
