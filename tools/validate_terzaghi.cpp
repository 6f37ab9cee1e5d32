// Terzaghi 1D consolidation of a bonded DEM bed in the gridded fluid (physics.md §6.8b): the
// set-up of tools/cases/terzaghi_case.hpp, the one tests/validation/test_terzaghi.cpp asserts on
// (u/u0 against Skempton's u0 from the measured M, n and K_f). This tool writes the curves the
// figure shows, whatever they are.
#include <stdexcept>

#include "cases/terzaghi_case.hpp"
#include "validate.hpp"

namespace mhdem::tools {

void write_terzaghi(std::FILE* out, unsigned seed) {
  using namespace cases;
  const Scene scene = terzaghi_column_scene();
  const Simulation column = terzaghi_bonded_column(scene, seed, nullptr);
  const TerzaghiCoefficients c = terzaghi_coefficients(scene, column);
  if (!c.drained_settled) throw std::runtime_error("terzaghi: the drained column did not settle");
  const double dy = c.height / kTerzaghiCells;

  std::fprintf(out, "kind,name,tv,z_over_h,dem,theory\n");
  std::fprintf(out, "param,disks,,,%zu,\nparam,bonds,,,%zu,\n", column.particles.size(),
               column.bonds.size());
  std::fprintf(out, "param,height_m,,,%.9g,\nparam,porosity,,,%.9g,\n", c.height, c.porosity);
  std::fprintf(out, "param,constrained_modulus_Pa,,,%.9g,\nparam,fluid_bulk_modulus_Pa,,,%.9g,\n",
               c.constrained_modulus, c.fluid_modulus);
  std::fprintf(out, "param,permeability_m2,,,%.9g,\nparam,cv_m2_s,,,%.9g,\n", c.permeability.series,
               c.cv);

  Simulation sim = column;
  sim.set_drained(false);
  const auto& grid = *sim.pore_fluid()->grid();
  // The first check fires at the first step after the ramp (T_v ~ 0.025): the curve's first point.
  const std::vector<double> checks = {0.02, 0.05, 0.1, 0.2, 0.3, 0.5, 0.75, 1.0};
  consolidate_undrained(
      sim, c, checks,
      [&](double u0) { std::fprintf(out, "param,u0_Pa,,,%.9g,%.9g\n", u0, c.u0_theory); },
      [&](double tv, double) {
        double mean = 0.0;
        for (int k = 0; k < kTerzaghiCells; ++k) {
          const double u = grid.cell_pressure()[k] - c.pore_pressure;
          const double z = (kTerzaghiCells - k - 0.5) * dy / c.height;
          mean += u / kTerzaghiCells;
          std::fprintf(out, "isochrone,,%.6g,%.6g,%.9g,%.9g\n", tv, z, u / c.u0_theory,
                       terzaghi_excess(z, tv));
        }
        std::fprintf(out, "degree,,%.6g,,%.9g,%.9g\n", tv, 1.0 - mean / c.u0_theory,
                     terzaghi_degree(tv));
        std::fflush(out);
      });
  std::fprintf(out, "param,bond_breaks,,,%zu,\n", sim.bonds.breaks.size());
}

} // namespace mhdem::tools
