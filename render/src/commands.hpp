#pragma once
// The subcommands of mhdem-render.

#include <string>
#include <vector>

namespace mhdem::render {

struct Options {
  std::string command; // force-chains, fabric-rose, field, sample, panel, export-vtk
  std::string input;
  std::string output;
  std::string at; // "" = the command's default
  int width = 1600;
  int height = 0;               // 0 = from the box aspect
  std::string set = "all";      // fabric-rose
  std::string quantity = "apr"; // field, panel
  std::string view = "field";   // panel: field | force-chains | fabric-rose
  bool breaks = false;          // force-chains: mark broken bonds
  bool quiet = false;
};

// Throws RenderError for bad input. Returns the process exit code.
int run(const Options& o);

// Splits "O,A,B,C".
std::vector<std::string> split_list(const std::string& s);

} // namespace mhdem::render
