#include <gtest/gtest.h>

#include <cmath>

#include "material/seawater_eos.hpp"

namespace mhdem::material {
namespace {

constexpr double kMPa = 1e6;

TEST(SeawaterEos, TaitParameterAtTenDegreesAndS35) {
  const SeawaterEos eos; // defaults: S = 35 per mille, t_C = 10 °C
  // A* = (2670 + 6.89656*35) + (19.39 - 0.0703178*35)*10 - 0.223*100 = 3058.36837 bar exactly in
  // decimal; 1e-9 bar covers the double rounding of a handful of operations on ~3e3.
  EXPECT_NEAR(eos.a_star_bar(), 3058.36837, 1e-9);
  // physics.md §6.2 quotes "A* = 3059 bar", rounded up from 3058.4: within 1 bar.
  EXPECT_NEAR(eos.a_star_bar(), 3059.0, 1.0);
  // C' = 0.315 (1 - 0.035) = 0.303975; 1e-15 is the rounding of one product.
  EXPECT_NEAR(eos.c_prime(), 0.303975, 1e-15);
}

TEST(SeawaterEos, ReferenceStateAndQuotedNumbers) {
  const SeawaterEos eos;
  // At P0 the logarithm vanishes: rho = rho0 to rounding (1e-12 relative).
  EXPECT_NEAR(eos.density(10 * kMPa), 1000.0, 1e-12 * 1000.0);
  // K_f = ln10 (A* + P)/C' = 2.3924e9 Pa at 10 MPa; §6.2 quotes 2.39 GPa (3 digits: +-0.005).
  EXPECT_NEAR(eos.bulk_modulus(10 * kMPa), 2.39e9, 0.005e9);
  // Closed form of the same number, to rounding (1e-12 relative).
  EXPECT_NEAR(eos.bulk_modulus(10 * kMPa), 2392437511.9486, 1e-12 * 2.4e9);
  // 10 -> 11 MPa raises rho from 1000.00 to 1000.42 (§6.2, 2 decimals: +-0.005).
  EXPECT_NEAR(eos.density(11 * kMPa), 1000.42, 0.005);
  EXPECT_NEAR(eos.density(11 * kMPa), 1000.4174977, 1e-6); // closed form, 7 decimals
  // Sound speed about 1546 m/s (§11, rounded to the metre: +-1 m/s).
  EXPECT_NEAR(eos.sound_speed(10 * kMPa), 1546.75, 1.0);
}

TEST(SeawaterEos, StateIsDensityAndBulkModulusToTheBit) {
  // One logarithm for both (the gridded Newton's per-cell call): the very values of the two
  // functions, so that using it changes no result. 0.1-100 MPa, and in tension.
  const SeawaterEos eos;
  for (double p = -50 * kMPa; p <= 100 * kMPa; p += 0.731 * kMPa) {
    const SeawaterEos::State s = eos.state(p);
    EXPECT_EQ(s.density, eos.density(p)) << p;
    EXPECT_EQ(s.bulk_modulus, eos.bulk_modulus(p)) << p;
  }
  // And the quoted number through it (as above: closed form, 1e-12 relative).
  EXPECT_NEAR(eos.state(10 * kMPa).bulk_modulus, 2392437511.9486, 1e-12 * 2.4e9);
}

TEST(SeawaterEos, PressureIsTheExactInverseOfDensity) {
  const SeawaterEos eos;
  for (double p = 0.1 * kMPa; p <= 100 * kMPa; p *= 1.37) {
    // 1e-12 relative: two transcendental evaluations of a ~1e-3 relative density change lose
    // about three digits to the (A* + P) offset (~3e8 Pa against 1e7).
    EXPECT_NEAR(eos.pressure(eos.density(p)), p, 1e-12 * (eos.a_star_bar() * 1e5 + p)) << p;
  }
}

TEST(SeawaterEos, BulkModulusIsTheDerivativeOfTheClosedForm) {
  const SeawaterEos eos;
  for (double p : {1 * kMPa, 10 * kMPa, 30 * kMPa, 80 * kMPa}) {
    const double rho = eos.density(p);
    const double h = 1e-3; // [kg/m^3]
    const double dp_drho = (eos.pressure(rho + h) - eos.pressure(rho - h)) / (2 * h);
    // Central difference: truncation ~ (h/(rho C'))^2 ~ 1e-11, rounding ~ eps p/h / (dp/drho) ~
    // 1e-12 relative; 1e-8 leaves margin and still catches any missing factor (rho0/rho ~ 1e-4).
    EXPECT_NEAR(eos.bulk_modulus(p), rho * dp_drho, 1e-8 * eos.bulk_modulus(p)) << p;
  }
}

TEST(SeawaterEos, ColderOrFresherWaterIsSofter) {
  // Li's A* grows with S and with t_C (up to ~40 °C), and K_f ~ (A* + P): a sign check that the
  // units (°C, per mille) are the ones the formula wants.
  SeawaterParameters fresh;
  fresh.salinity = 0.0;
  SeawaterParameters cold;
  cold.temperature_C = 2.0;
  const SeawaterEos base, fresh_eos(fresh), cold_eos(cold);
  EXPECT_LT(fresh_eos.a_star_bar(), base.a_star_bar());
  EXPECT_LT(cold_eos.a_star_bar(), base.a_star_bar());
  EXPECT_GT(cold_eos.a_star_bar(), 0.0); // kelvin would have given a negative A* (§6.2)
}

} // namespace
} // namespace mhdem::material
