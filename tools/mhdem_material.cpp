// mhdem-material: the MH strength of a scene as a CSV table, for the workflow's Fig. 5.
//
//   mhdem-material SCENE.yaml [--temperatures 268,274,283] [--rates-min 1e-3] [--rates-max 1e4]
//                  [--points 71] [--water-pressure PA] [--set key.path=value]...
//
// The scene (any valid scene with the bonds effect; its `mh:` block holds the calibration) is
// loaded by io::load_scene, so the values are exactly those the engine uses. For each temperature
// (the scene's own when --temperatures is absent) and each strain rate (log-spaced, %/min) it
// prints q* (Eq. 22-style placeholder, physics.md §4.2), xi (Eq. 9), q_max (Eq. 8 with the §1.7
// floors) and the tensile limit q_max / N_phi, all via material/mh_strength.hpp.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <sstream>
#include <string>
#include <vector>

#include "io/scene_yaml.hpp"
#include "material/mh_modulus.hpp"
#include "material/mh_strength.hpp"
#include "mhdem/errors.hpp"

namespace {

std::vector<double> parse_list(const std::string& text) {
  std::vector<double> out;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) out.push_back(std::stod(item));
  return out;
}

int usage() {
  std::fprintf(stderr, "usage: mhdem-material SCENE.yaml [--temperatures T1,T2,...] "
                       "[--rates-min R] [--rates-max R] [--points N] [--water-pressure PA] "
                       "[--set key.path=value]...\n");
  return 2;
}

} // namespace

int main(int argc, char** argv) {
  if (argc < 2) return usage();
  std::string scene_path = argv[1];
  std::vector<double> temperatures;
  std::vector<std::string> overrides;
  double rate_min = 1e-3, rate_max = 1e4, water_pressure = NAN;
  int points = 71;
  for (int a = 2; a < argc; ++a) {
    const std::string arg = argv[a];
    if (a + 1 >= argc) return usage();
    const std::string value = argv[++a];
    if (arg == "--temperatures")
      temperatures = parse_list(value);
    else if (arg == "--rates-min")
      rate_min = std::stod(value);
    else if (arg == "--rates-max")
      rate_max = std::stod(value);
    else if (arg == "--points")
      points = std::stoi(value);
    else if (arg == "--water-pressure")
      water_pressure = std::stod(value);
    else if (arg == "--set")
      overrides.push_back(value);
    else
      return usage();
  }
  if (points < 2 || !(rate_min > 0.0) || !(rate_max > rate_min)) return usage();
  try {
    const mhdem::Scene scene = mhdem::io::load_scene(scene_path, overrides).scene;
    if (!scene.effects.bonds) {
      std::fprintf(stderr, "mhdem-material: %s: expected a scene with the bonds effect\n",
                   scene_path.c_str());
      return 2;
    }
    mhdem::MhBondParameters mh = scene.mh;
    mhdem::material::check_strength_parameters(mh);
    const double sigma_w = std::isnan(water_pressure) ? scene.fluid.pressure : water_pressure;
    if (temperatures.empty()) temperatures.push_back(mh.temperature);
    std::printf("temperature_K,water_pressure_Pa,strain_rate_percent_per_min,q_star_Pa,xi_Pa,"
                "q_max_Pa,q_max_tension_Pa,young_modulus_Pa\n");
    for (const double t : temperatures) {
      mh.temperature = t;
      const double q_star = mhdem::material::peak_strength(sigma_w, mh);
      const double xi = mhdem::material::rate_coefficient(sigma_w, t, mh.rate);
      const double e = mhdem::material::young_modulus(sigma_w, mh);
      for (int k = 0; k < points; ++k) {
        const double rate =
            rate_min * std::pow(rate_max / rate_min, static_cast<double>(k) / (points - 1));
        const auto limits = mhdem::material::bond_strength_limits(sigma_w, rate, mh);
        std::printf("%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g\n", t, sigma_w, rate, q_star,
                    xi, limits.compression, limits.tension, e);
      }
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "mhdem-material: %s\n", e.what());
    return 2;
  }
  return 0;
}
