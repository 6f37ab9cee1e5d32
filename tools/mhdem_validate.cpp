// mhdem-validate: the verification runs of paper Fig. 7 (physics.md §6.8) as CSV for the
// workflow. The set-ups are tools/cases/, shared with tests/validation/test_settling.cpp and
// test_terzaghi.cpp (the tests assert; this tool only writes the curves).
//
//   mhdem-validate settling [--reynolds 0.1,10,500] -o OUT.csv
//   mhdem-validate terzaghi [--seed 7] -o OUT.csv
#include <cstdio>
#include <exception>
#include <sstream>
#include <string>
#include <vector>

#include "validate.hpp"

namespace {
int usage() {
  std::fprintf(stderr, "usage: mhdem-validate settling [--reynolds R1,R2,...] -o OUT.csv\n"
                       "       mhdem-validate terzaghi [--seed N] -o OUT.csv\n");
  return 2;
}
} // namespace

int main(int argc, char** argv) {
  if (argc < 2) return usage();
  const std::string what = argv[1];
  std::string out;
  std::vector<double> reynolds = {0.1, 10.0, 500.0};
  unsigned seed = 7;
  for (int a = 2; a < argc; ++a) {
    const std::string arg = argv[a];
    if (a + 1 >= argc) return usage();
    const std::string value = argv[++a];
    if (arg == "-o")
      out = value;
    else if (arg == "--reynolds") {
      reynolds.clear();
      std::stringstream in(value);
      std::string item;
      while (std::getline(in, item, ',')) reynolds.push_back(std::stod(item));
    } else if (arg == "--seed")
      seed = static_cast<unsigned>(std::stoul(value));
    else
      return usage();
  }
  if (out.empty()) return usage();
  try {
    const std::string tmp = out + ".partial";
    std::FILE* f = std::fopen(tmp.c_str(), "w");
    if (!f) {
      std::fprintf(stderr, "mhdem-validate: %s: cannot write\n", tmp.c_str());
      return 2;
    }
    if (what == "settling")
      mhdem::tools::write_settling(f, reynolds);
    else if (what == "terzaghi")
      mhdem::tools::write_terzaghi(f, seed);
    else {
      std::fclose(f);
      return usage();
    }
    std::fclose(f);
    if (std::rename(tmp.c_str(), out.c_str()) != 0) return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "mhdem-validate: %s\n", e.what());
    return 1;
  }
  return 0;
}
