// MH material formulas (physics.md §1, §4, §5.4) against the hand-computed table of docs/model.md
// ("MH bonds"). The reference literals were computed independently of this code with mpmath at
// 50 digits from the printed formulas (closed forms, and A_b also by numerical quadrature of
// h(y) over the bond width), e.g.
//   E = pa*(3*sw/pa - 1.98*(T - 273.15) + 4950.50*rho/rhow - 1821.78)
//   A_b = R**2*(2*b - b*sqrt(1 - b**2/4) - 2*asin(b/2) + t0*b/R)
//   X(F) = (F + Rt)*log((Rc + Rt)/(F + Rt))**0.59
// and are written with >= 17 significant digits (or exactly, when the decimal is finite).
//
// Tolerances. `kFormula` = 1e-12 relative (issue 4) is used wherever a formula is evaluated once:
// double rounding of a handful of operations is ~1e-15, and the worst cancellation (the lens area
// 2 beta - beta sqrt(1 - beta^2/4) - 2 asin(beta/2) at beta ~ 1, three O(1) terms summing to
// O(0.1)) costs one more digit. Other tolerances carry their own reason.

#include <gtest/gtest.h>

#include <cmath>
#include <iomanip>
#include <stdexcept>
#include <vector>

#include "material/bond_geometry.hpp"
#include "material/bond_resistance.hpp"
#include "material/mh_modulus.hpp"
#include "material/mh_saturation.hpp"
#include "material/mh_strength.hpp"
#include "mhdem/mh_parameters.hpp"

namespace mhdem::material {
namespace {

constexpr double kFormula = 1e-12;

// |actual - expected| <= rel |expected|.
::testing::AssertionResult near_rel(double actual, double expected, double rel) {
  const double err = std::abs(actual - expected);
  if (err <= rel * std::abs(expected)) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure()
         << "actual " << std::setprecision(17) << actual << ", expected " << expected
         << ", relative error " << err / std::abs(expected) << " > " << rel;
}

// The reference state of physics.md §4, §11: sigma_w = 10 MPa, T = 283 K, rho = 900 kg/m^3.
constexpr double kWaterPressure = 10.0e6;
constexpr double kTemperature = 283.0;
constexpr double kDensity = 900.0;

MhBondParameters reference_mh() {
  MhBondParameters mh;
  mh.temperature = kTemperature;
  mh.density = kDensity;
  return mh;
}

// ---------------------------------------------------------------------------------- Eq. 22
TEST(MhModulus, CelsiusFormAtReferenceState) {
  // 283 K = 9.85 °C: E = 0.1 MPa (300 - 19.503 + 4455.45 - 1821.78) = 291.4167 MPa.
  EXPECT_TRUE(near_rel(young_modulus(kWaterPressure, reference_mh()), 291416700.0, kFormula));
}

TEST(MhModulus, KelvinFormAtReferenceState) {
  MhBondParameters mh = reference_mh();
  mh.modulus_temperature = ModulusTemperature::kelvin_over_273K;
  EXPECT_TRUE(near_rel(young_modulus(kWaterPressure, mh), 293161747.25274725275, kFormula));
}

TEST(MhModulus, IcsmgeCrossCheckAtLowDensity) {
  // physics.md §4.1: ~244 MPa at rho = 0.8 g/cm^3, sigma_w = 8 MPa, -30 °C.
  EXPECT_TRUE(near_rel(
      young_modulus(8.0e6, 243.15, 800.0, ModulusTemperature::celsius_over_1C, 0.1e6, 1000.0),
      243802000.0, kFormula));
}

// ---------------------------------------------------------------------------------- §4.2 q*
TEST(MhPeakStrength, LinearPlaceholderAtReferenceAndColderStates) {
  MhBondParameters mh = reference_mh();
  EXPECT_TRUE(near_rel(peak_strength(kWaterPressure, mh), 6.0e6, kFormula));
  mh.temperature = 268.0; // +15 K colder: +2.25 MPa
  EXPECT_TRUE(near_rel(peak_strength(kWaterPressure, mh), 8.25e6, kFormula));
  mh.temperature = 274.0;
  EXPECT_TRUE(near_rel(peak_strength(kWaterPressure, mh), 7.35e6, kFormula));
}

TEST(MhPeakStrength, PaperFormDefaultsEqualTheLinearPlaceholderEverywhere) {
  MhBondParameters linear = reference_mh();
  MhBondParameters paper = linear;
  paper.strength_form = PeakStrengthForm::paper_form;
  for (const double t : {268.0, 274.0, 283.0}) {
    linear.temperature = paper.temperature = t;
    EXPECT_TRUE(near_rel(peak_strength(kWaterPressure, paper),
                         peak_strength(kWaterPressure, linear), kFormula))
        << "T = " << t;
  }
  // Off the reference state in every variable: 6 - 2.1 - 1.05 - 1 = 1.85 MPa.
  linear.temperature = paper.temperature = 290.0;
  linear.density = paper.density = 850.0;
  EXPECT_TRUE(near_rel(peak_strength(5.0e6, linear), 1.85e6, kFormula));
  EXPECT_TRUE(near_rel(peak_strength(5.0e6, paper), 1.85e6, kFormula));
}

TEST(MhPeakStrength, NPhiIsOnePlusTheWaterPressureSlopeOfTheChosenForm) {
  MhBondParameters mh = reference_mh();
  EXPECT_DOUBLE_EQ(mohr_coulomb_n_phi(mh), 1.42);
  mh.strength_form = PeakStrengthForm::paper_form;
  mh.paper_strength.a1 = 0.3;
  EXPECT_DOUBLE_EQ(mohr_coulomb_n_phi(mh), 1.3);
  // Both forms are linear in sigma_w, so a 1 MPa difference gives the slope up to the rounding of
  // q* ~ 6 MPa (ulp ~1e-9 Pa), i.e. ~1e-15 relative of the 0.3 MPa difference.
  const double slope = (peak_strength(11.0e6, mh) - peak_strength(10.0e6, mh)) / 1.0e6;
  EXPECT_TRUE(near_rel(1.0 + slope, mohr_coulomb_n_phi(mh), kFormula));
}

TEST(MhPeakStrength, ParameterCheckRejectsNegativeFrictionAndZeroRateFloor) {
  MhBondParameters mh = reference_mh();
  EXPECT_NO_THROW(check_strength_parameters(mh));
  mh.linear_strength.k_sigma = -0.1;
  EXPECT_THROW(check_strength_parameters(mh), std::invalid_argument);
  mh = reference_mh();
  mh.rate.min_rate = 0.0;
  EXPECT_THROW(check_strength_parameters(mh), std::invalid_argument);
}

// ---------------------------------------------------------------------------------- Eq. 9 xi
TEST(MhRateCoefficient, PublishedSignAtThreeTemperatures) {
  const RateCoefficient c; // a = -3.7, b = -1, T* = 273 K
  // xi = -3.7 x 10 MPa x (T/273 - 1): exact rationals 37e6 x 5/273, -37e6/273, -37e6 x 10/273.
  EXPECT_TRUE(
      near_rel(rate_coefficient(kWaterPressure, 268.0, c), 677655.67765567765568, kFormula));
  EXPECT_TRUE(
      near_rel(rate_coefficient(kWaterPressure, 274.0, c), -135531.13553113553114, kFormula));
  EXPECT_TRUE(
      near_rel(rate_coefficient(kWaterPressure, 283.0, c), -1355311.3553113553114, kFormula));
}

TEST(MhRateCoefficient, SignFixMakesStrengthRiseWithRateAboveTStarOnly) {
  RateCoefficient c;
  c.sign_fix = true;
  EXPECT_TRUE(
      near_rel(rate_coefficient(kWaterPressure, 283.0, c), 1355311.3553113553114, kFormula));
  // Below T* the published a already gives xi > 0: unchanged.
  EXPECT_TRUE(
      near_rel(rate_coefficient(kWaterPressure, 268.0, c), 677655.67765567765568, kFormula));
}

TEST(MhRateCoefficient, SignFixAppliedAheadGivesTheSameXi) {
  // The bond pass applies the sign fix once per step (with_sign_fix_applied) instead of per
  // bond: the same a, so xi bit for bit, with and without the fix, above and below T*.
  for (const bool fix : {false, true})
    for (const double t : {268.0, 273.0, 274.0, 283.0}) {
      RateCoefficient c;
      c.sign_fix = fix;
      const RateCoefficient applied = with_sign_fix_applied(c, t);
      EXPECT_FALSE(applied.sign_fix);
      EXPECT_EQ(rate_coefficient(kWaterPressure, t, applied),
                rate_coefficient(kWaterPressure, t, c))
          << "T " << t << " sign_fix " << fix;
    }
  RateCoefficient c;
  c.sign_fix = true;
  EXPECT_GT(rate_coefficient(kWaterPressure, 283.0, with_sign_fix_applied(c, 283.0)), 0.0);
}

// ---------------------------------------------------------------------------------- Eq. 8
TEST(MhRateDependentStrength, TenTimesTheReferenceRateAddsXi) {
  // Issue 4: q_max(10 %/min) - q_max(1 %/min) = xi (Eq. 9) at 268, 274 and 283 K. The difference
  // of two ~6 MPa numbers loses log10(6e6/1.4e5) ~ 1.6 digits against xi: still < 1e-13.
  for (const double t : {268.0, 274.0, 283.0}) {
    MhBondParameters mh = reference_mh();
    mh.temperature = t;
    const double at_reference = bond_strength_limits(kWaterPressure, 1.0, mh).compression;
    const double at_ten_times = bond_strength_limits(kWaterPressure, 10.0, mh).compression;
    EXPECT_TRUE(near_rel(at_reference, peak_strength(kWaterPressure, mh), kFormula)) << t;
    EXPECT_TRUE(near_rel(at_ten_times - at_reference, rate_coefficient(kWaterPressure, t, mh.rate),
                         kFormula))
        << "T = " << t;
  }
}

TEST(MhRateDependentStrength, PerSecondRatesConvertToPercentPerMinute) {
  // 1 %/min = 0.01/60 1/s. The conversion result may be 1 ulp off 1, so log10 ~ 1e-16 and q_max
  // equals q* to ~1e-16 relative.
  EXPECT_DOUBLE_EQ(percent_per_minute(1.0), 6000.0);
  const MhBondParameters mh = reference_mh();
  EXPECT_TRUE(near_rel(
      bond_strength_limits(kWaterPressure, percent_per_minute(0.01 / 60.0), mh).compression, 6.0e6,
      kFormula));
}

TEST(MhRateDependentStrength, RateFloorAndStrengthFloor) {
  MhBondParameters mh = reference_mh();
  mh.temperature = 268.0; // q* = 8.25 MPa, xi = +0.6777 MPa/decade
  const double xi = rate_coefficient(kWaterPressure, 268.0, mh.rate);
  // A resting bond: the rate is floored at 1e-3 %/min, three decades below the reference.
  // log10(1e-3) = -3 to 1 ulp, so the result is exact to ~1e-16.
  EXPECT_TRUE(
      near_rel(rate_dependent_strength(8.25e6, xi, 0.0, mh.rate), 8.25e6 - 3.0 * xi, kFormula));
  // 283 K, 1e9 %/min: q* + 9 xi = 6 - 12.2 MPa < 0, floored at 0.05 q* = 0.3 MPa (exact).
  const double xi_warm = rate_coefficient(kWaterPressure, 283.0, mh.rate);
  EXPECT_DOUBLE_EQ(rate_dependent_strength(6.0e6, xi_warm, 1e9, mh.rate), 0.05 * 6.0e6);
  // A non-positive q* means no strength at all.
  EXPECT_EQ(rate_dependent_strength(-1.0e6, xi, 1.0, mh.rate), 0.0);
}

TEST(MhStrengthLimits, MohrCoulombSplitDividesTensionByNPhi) {
  const StrengthLimits q = bond_strength_limits(kWaterPressure, 1.0, reference_mh());
  EXPECT_TRUE(near_rel(q.compression, 6.0e6, kFormula));
  EXPECT_TRUE(near_rel(q.tension, 4225352.112676056338, kFormula)); // 6 MPa / 1.42
}

// ---------------------------------------------------------------------------------- §1.1
// The bond of the hand-computed table: R̄ = 3.9 mm, beta = 1.05, t0 = 1e-5 m.
constexpr double kRbar = 3.9e-3;
constexpr double kBeta = 1.05;
constexpr double kT0 = 1.0e-5;

TEST(BondGeometry, CommonRadiusWidthAndInitialThickness) {
  EXPECT_TRUE(near_rel(common_radius(3.0e-3, 6.0e-3), 4.0e-3, kFormula));
  EXPECT_TRUE(near_rel(bond_width(kBeta, kRbar), 0.004095, kFormula));
  EXPECT_EQ(initial_min_thickness(-2.0e-6, 1.0e-5), 1.0e-5); // overlapping pair: the floor
  EXPECT_EQ(initial_min_thickness(3.0e-5, 1.0e-5), 3.0e-5);  // bonded near-neighbour: its gap
}

TEST(BondGeometry, ReferenceBond) {
  const BondGeometry g = bond_geometry(kRbar, kBeta, kT0);
  EXPECT_TRUE(near_rel(g.width, 0.004095, kFormula));
  EXPECT_TRUE(near_rel(g.area, 1.5758281508390544182e-6, kFormula));
  EXPECT_TRUE(near_rel(g.max_thickness, 0.0011714026330858112509, kFormula));
  EXPECT_TRUE(near_rel(g.mean_thickness, 0.00038481761925251634144, kFormula));
  EXPECT_EQ(g.min_thickness, kT0);
}

TEST(BondGeometry, AreaAndMaxThicknessAcrossTheWidthRange) {
  struct Case {
    double beta, area, max_thickness;
  };
  // beta = 0.01 and 0.3 test the small-beta evaluation: the printed closed form in double would
  // lose ~5 digits at 0.01 (terms O(beta) summing to O(beta^3)). beta = 1 +- 1e-7 straddle the
  // switch between the series and the closed form. beta = 2 is the end of the asin domain.
  const Case cases[] = {
      {0.01, 3.9126750475316743913e-10, 0.000010097500609382617307},
      {0.3, 4.6038939354195317295e-8, 0.000098249226018776480496},
      {0.9999999, 1.3588784432877586835e-6, std::nan("")},
      {1.0, 1.3588788547384364637e-6, std::nan("")},
      {1.0000001, 1.3588792661892020589e-6, std::nan("")},
      {1.9, 0.000010724954140161559142, 0.0053744507806246246997},
      {2.0, 0.000013134375738899244843, 0.00781},
  };
  for (const Case& c : cases) {
    EXPECT_TRUE(near_rel(bond_area(kRbar, c.beta, kT0), c.area, kFormula)) << "beta " << c.beta;
    if (!std::isnan(c.max_thickness)) {
      EXPECT_TRUE(near_rel(bond_max_thickness(kRbar, c.beta, kT0), c.max_thickness, kFormula))
          << "beta " << c.beta;
    }
  }
}

TEST(BondGeometry, SmallWidthLimitIsRbarSquaredBetaCubedOverTwelve) {
  // physics.md §1.1: A_b -> R̄^2 beta^3/12 for t0 = 0; the next term is R̄^2 beta^5/320, i.e.
  // 3 beta^2/80 = 3.75e-6 relative at beta = 0.01.
  const double beta = 0.01;
  EXPECT_TRUE(
      near_rel(bond_area(kRbar, beta, 0.0), kRbar * kRbar * std::pow(beta, 3) / 12.0, 4e-6));
}

TEST(BondGeometry, RejectsWidthRatioOutsideTheAsinDomain) {
  EXPECT_THROW(bond_geometry(kRbar, 2.01, kT0), std::invalid_argument);
  EXPECT_THROW(bond_geometry(kRbar, 0.0, kT0), std::invalid_argument);
  EXPECT_THROW(bond_geometry(0.0, kBeta, kT0), std::invalid_argument);
  EXPECT_THROW(bond_geometry(kRbar, kBeta, -1e-6), std::invalid_argument);
}

// ---------------------------------------------------------------------------------- §1.4
TEST(BondStiffness, ReferenceBondWithCelsiusModulus) {
  const BondGeometry g = bond_geometry(kRbar, kBeta, kT0);
  const BondStiffness k = bond_stiffness(g, young_modulus(kWaterPressure, reference_mh()), 1.0);
  EXPECT_TRUE(near_rel(k.normal, 3101083024.2596710735, kFormula));
  EXPECT_TRUE(near_rel(k.shear, 2067388682.8397807157, kFormula));
  EXPECT_TRUE(near_rel(k.rolling, 4333.5115634071692269, kFormula));
  // L_z scales all three (forces are per L_z in 2D).
  EXPECT_TRUE(near_rel(bond_stiffness(g, 291416700.0, 0.5).normal, 0.5 * k.normal, kFormula));
}

TEST(BondStiffness, RejectsNonPositiveModulus) {
  const BondGeometry g = bond_geometry(kRbar, kBeta, kT0);
  // Eq. 22 at rho = 300 kg/m^3 is negative (4950.5 x 0.3 < 1821.78 - 300).
  const double e = young_modulus(kWaterPressure, kTemperature, 300.0,
                                 ModulusTemperature::celsius_over_1C, 0.1e6, 1000.0);
  ASSERT_LT(e, 0.0);
  EXPECT_THROW(bond_stiffness(g, e, 1.0), std::invalid_argument);
}

// ---------------------------------------------------------------------------------- §1.5
// R_t, R_c of the reference bond at the reference state and rate: q* = 6 MPa, N_phi = 1.42.
BondNormalStrength reference_strength() {
  return bond_normal_strength(bond_width(kBeta, kRbar), 1.0,
                              bond_strength_limits(kWaterPressure, 1.0, reference_mh()));
}

TEST(BondResistance, NormalStrengthsOfTheReferenceBond) {
  const BondNormalStrength r = reference_strength();
  EXPECT_TRUE(near_rel(r.compression, 24570.0, kFormula));
  EXPECT_TRUE(near_rel(r.tension, 17302.816901408450704, kFormula));
}

TEST(BondResistance, EnvelopePeaksAtExpMinus059) {
  const BondNormalStrength r = reference_strength();
  const double span = r.compression + r.tension;
  EXPECT_TRUE(near_rel(envelope_peak_position(), 0.55432728473450703535, kFormula));
  EXPECT_TRUE(near_rel(envelope_peak_ratio(), 0.4060401154117326537, kFormula));
  const double f_peak = envelope_peak_position() * span - r.tension;
  const double x_max = envelope_factor(f_peak, r.tension, r.compression);
  EXPECT_TRUE(near_rel(x_max, 17002.043407262237007, kFormula));
  // A maximum: 1e-4 of the span either side lowers X (by ~1e-8 relative, far above rounding).
  EXPECT_LT(envelope_factor(f_peak + 1e-4 * span, r.tension, r.compression), x_max);
  EXPECT_LT(envelope_factor(f_peak - 1e-4 * span, r.tension, r.compression), x_max);
}

TEST(BondResistance, EnvelopeValuesAndEnds) {
  const BondNormalStrength r = reference_strength();
  const auto x = [&](double f) { return envelope_factor(f, r.tension, r.compression); };
  EXPECT_TRUE(near_rel(x(0.0), 16086.303543463940477, kFormula));
  EXPECT_TRUE(near_rel(x(-0.5 * r.tension), 11318.624670273123471, kFormula));
  EXPECT_TRUE(near_rel(x(0.5 * r.compression), 15852.935280260175679, kFormula));
  EXPECT_EQ(x(-r.tension), 0.0);
  EXPECT_EQ(x(r.compression), 0.0);
  EXPECT_EQ(x(-2.0 * r.tension), 0.0);
  EXPECT_EQ(x(2.0 * r.compression), 0.0);
  // Continuous at R_c, vanishing like (R_c - F)^0.59: 1e-9 R_c below it,
  // X/(R_c + R_t) ~ (1e-9 R_c/(R_c + R_t))^0.59 = 3.6e-6.
  EXPECT_LT(x(r.compression * (1.0 - 1e-9)), 4e-6 * (r.compression + r.tension));
}

TEST(BondResistance, ThicknessFactors) {
  // h_min -> 0 (physics.md §1.5: 0.743 and 1.498).
  EXPECT_TRUE(near_rel(shear_thickness_factor(0.0), 0.74326571812784505164, kFormula));
  EXPECT_TRUE(near_rel(rolling_thickness_factor(0.0), 1.4980248077895929883, kFormula));
  // h_min = 1e-5 m, i.e. 0.01 mm in the fit.
  EXPECT_TRUE(near_rel(shear_factor_f(kT0), 1.8073496634745575168, kFormula));
  EXPECT_TRUE(near_rel(shear_factor_g(kT0), 0.4093893, kFormula));
  EXPECT_TRUE(near_rel(rolling_factor_f(kT0), 1.7991704386478572084, kFormula));
  EXPECT_TRUE(near_rel(rolling_factor_g(kT0), 0.8285364, kFormula));
  // g_r < 0 above 5.67 mm and g_s < 0 above 6.71 mm: floored at no resistance.
  EXPECT_EQ(rolling_thickness_factor(6.0e-3), 0.0);
  EXPECT_GT(shear_thickness_factor(6.0e-3), 0.0);
  EXPECT_EQ(shear_thickness_factor(7.0e-3), 0.0);
}

TEST(BondResistance, ShearAndRollingResistanceOfTheReferenceBondAtZeroNormalForce) {
  const BondNormalStrength r = reference_strength();
  const double width = bond_width(kBeta, kRbar);
  EXPECT_TRUE(near_rel(shear_resistance(0.0, r, kT0), 11902.410638856782472, kFormula));
  EXPECT_TRUE(
      near_rel(rolling_resistance(0.0, r, kT0,
                                  rolling_length(RollingLengthFactor::bond_width, width, kRbar)),
               98.196060617316258839, kFormula));
  EXPECT_TRUE(
      near_rel(rolling_resistance(0.0, r, kT0,
                                  rolling_length(RollingLengthFactor::common_radius, width, kRbar)),
               93.52005773077738937, kFormula));
}

// ---------------------------------------------------------------------------------- §1.6
class BondFailureTest : public ::testing::Test {
protected:
  const double rt = 17000.0, rc = 24000.0, rs = 12000.0, rr = 98.0;
  BondFailure at(double fn, double fs, double m) const {
    return classify_bond_failure(fn, fs, m, rt, rc, rs, rr);
  }
};

TEST_F(BondFailureTest, TensionAndCompressionIncludeTheirLimits) {
  EXPECT_EQ(at(-rt, 0.0, 0.0), BondFailure::tension);
  EXPECT_EQ(at(std::nextafter(-rt, 0.0), 0.0, 0.0), BondFailure::intact);
  EXPECT_EQ(at(rc, 0.0, 0.0), BondFailure::compression);
  EXPECT_EQ(at(std::nextafter(rc, 0.0), 0.0, 0.0), BondFailure::intact);
}

TEST_F(BondFailureTest, NormalChecksComeFirst) {
  // §1.6 order: a bond beyond R_t under a shear load above R_s is a tensile break.
  EXPECT_EQ(at(-2.0 * rt, 2.0 * rs, 2.0 * rr), BondFailure::tension);
  EXPECT_EQ(at(2.0 * rc, 2.0 * rs, 2.0 * rr), BondFailure::compression);
}

TEST_F(BondFailureTest, EllipseBoundary) {
  // On an axis the ratio is exactly 1: breaks (the criterion is >= 1).
  EXPECT_EQ(at(0.0, rs, 0.0), BondFailure::shear_rolling);
  EXPECT_EQ(at(0.0, 0.0, -rr), BondFailure::shear_rolling);
  EXPECT_EQ(at(0.0, std::nextafter(rs, 0.0), 0.0), BondFailure::intact);
  // Off the axes: points 1e-9 inside and outside the ellipse (rounding of the ratio sum is
  // ~1e-16, far below 1e-9), in all four quadrants.
  for (const double angle : {0.3, 1.2, 2.5, 4.0, 5.5}) {
    const double fs = rs * std::cos(angle), m = rr * std::sin(angle);
    EXPECT_EQ(at(0.0, fs * (1.0 - 1e-9), m * (1.0 - 1e-9)), BondFailure::intact) << angle;
    EXPECT_EQ(at(0.0, fs * (1.0 + 1e-9), m * (1.0 + 1e-9)), BondFailure::shear_rolling) << angle;
  }
}

TEST_F(BondFailureTest, ZeroResistanceFailsOnlyUnderLoad) {
  EXPECT_EQ(classify_bond_failure(0.0, 0.0, 10.0, rt, rc, 0.0, rr), BondFailure::intact);
  EXPECT_EQ(classify_bond_failure(0.0, 1e-30, 0.0, rt, rc, 0.0, rr), BondFailure::shear_rolling);
  EXPECT_EQ(classify_bond_failure(0.0, 10.0, 0.0, rt, rc, rs, 0.0), BondFailure::intact);
  EXPECT_EQ(classify_bond_failure(0.0, 0.0, -1e-30, rt, rc, rs, 0.0), BondFailure::shear_rolling);
}

TEST(BondFailure, NamesForLogs) {
  EXPECT_STREQ(to_string(BondFailure::shear_rolling), "shear_rolling");
  EXPECT_STREQ(to_string(BondFailure::tension), "tension");
}

// ---------------------------------------------------------------------------------- Eq. 28
struct BondSet {
  std::vector<double> rbar, t0;
};

BondSet uniform_bonds(std::size_t n, double rbar, double t0) {
  return {std::vector<double>(n, rbar), std::vector<double>(n, t0)};
}

// R̄ in [3, 4.5] mm and t0 in [1e-5, 5e-4] m, spread by the golden-ratio sequence
// (deterministic and uniform enough).
BondSet varied_bonds(std::size_t n) {
  BondSet b;
  for (std::size_t i = 0; i < n; ++i) {
    const double u = std::fmod(0.5 + 0.6180339887498949 * static_cast<double>(i), 1.0);
    const double v = std::fmod(0.2 + 0.7548776662466927 * static_cast<double>(i), 1.0);
    b.rbar.push_back(3.0e-3 + 1.5e-3 * u);
    b.t0.push_back(1.0e-5 + 4.9e-4 * v);
  }
  return b;
}

// The base-case specimen: 6000 disks of 0.2686 m^2 at e_p = 0.25 (physics.md §5.1).
constexpr PoreSpace kSpecimen{0.33575, 0.25};

TEST(MhSaturation, Eq28ForAHundredReferenceBonds) {
  // 100 bonds in A = 0.003 m^2 at e_p = 0.25 (100 equal terms: summation error ~1e-14).
  const BondSet b = uniform_bonds(100, kRbar, kT0);
  const PoreSpace pores{0.003, 0.25};
  EXPECT_TRUE(
      near_rel(mh_saturation(b.rbar, b.t0, kBeta, pores, 0.0), 0.26263802513984240303, kFormula));
  EXPECT_TRUE(
      near_rel(mh_saturation(b.rbar, b.t0, kBeta, pores, 0.05), 0.31263802513984240303, kFormula));
}

TEST(MhSaturation, SolvedWidthRatioMatchesIndependentRoot) {
  // 11000 bonds (Z ~ 3.7 on 6000 disks) at S_MH = 25 %: the mpmath root of Eq. 28. The solver
  // brackets beta to 1e-13; the sum of 11000 terms is accurate to ~1e-13, hence ~1e-13 in beta.
  const BondSet b = uniform_bonds(11000, kRbar, kT0);
  BondActivation activation;
  activation.saturation = 0.25;
  const WidthRatioSolution s = solve_width_ratio(b.rbar, b.t0, kSpecimen, activation, 1.9);
  EXPECT_FALSE(s.clamped);
  EXPECT_TRUE(near_rel(s.width_ratio, 1.0389992136558568336, kFormula));
  EXPECT_TRUE(near_rel(s.saturation, 0.25, 1e-9));
}

TEST(MhSaturation, BaseCaseWidthRatioIsNearPhysicsTable) {
  // physics.md §5.4, §11: ~10,500-12,000 bonds of R̄ = 3.9 mm give beta ~ 1.01-1.06 at 25 %
  // (Eq. 28 with t0 = 1e-5 m; the §5.4 table prints 1.03-1.08, see docs/model.md).
  BondActivation activation;
  activation.saturation = 0.25;
  for (const std::size_t n : {10500u, 12000u}) {
    const BondSet b = uniform_bonds(n, kRbar, kT0);
    const double beta = solve_width_ratio(b.rbar, b.t0, kSpecimen, activation, 1.9).width_ratio;
    EXPECT_GT(beta, 1.0) << n;
    EXPECT_LT(beta, 1.06) << n;
  }
}

TEST(MhSaturation, InversionRoundTripsForVariedBondSets) {
  // Issue 4: solve for beta, recompute Eq. 28: the target within 1e-9.
  const BondSet sets[] = {uniform_bonds(11000, kRbar, kT0), varied_bonds(11000), varied_bonds(37),
                          uniform_bonds(1, 4.5e-3, 2e-4)};
  const PoreSpace pores[] = {kSpecimen, kSpecimen, {0.002, 0.3}, {3.0e-4, 0.2}};
  for (std::size_t k = 0; k < 4; ++k) {
    for (const double threshold : {0.0, 0.05}) {
      for (const double target : {1e-6 + threshold, 0.1, 0.25, 0.4}) {
        BondActivation activation;
        activation.saturation = target;
        activation.threshold_saturation = threshold;
        const WidthRatioSolution s =
            solve_width_ratio(sets[k].rbar, sets[k].t0, pores[k], activation, 1.9);
        if (s.clamped) continue; // covered below
        const double again =
            mh_saturation(sets[k].rbar, sets[k].t0, s.width_ratio, pores[k], threshold);
        EXPECT_TRUE(near_rel(again, target, 1e-9)) << "set " << k << " target " << target;
        EXPECT_EQ(again, s.saturation);
      }
    }
  }
}

TEST(MhSaturation, UnreachableTargetIsClampedAtMaxWidthRatio) {
  // One bond in a large pore space: even beta = 1.9 fills little of it.
  const BondSet b = uniform_bonds(1, kRbar, kT0);
  BondActivation activation;
  activation.saturation = 0.5;
  const PoreSpace pores{1.0e-3, 0.25};
  const WidthRatioSolution s = solve_width_ratio(b.rbar, b.t0, pores, activation, 1.9);
  EXPECT_TRUE(s.clamped);
  EXPECT_EQ(s.width_ratio, 1.9);
  EXPECT_TRUE(near_rel(s.saturation, mh_saturation(b.rbar, b.t0, 1.9, pores, 0.0), kFormula));
  EXPECT_LT(s.saturation, activation.saturation);
}

TEST(MhSaturation, InvalidTargetsAndInputsThrow) {
  const BondSet b = uniform_bonds(10, kRbar, kT0);
  BondActivation activation;
  activation.threshold_saturation = 0.25;
  activation.saturation = 0.25; // at the threshold: no bond material to place
  EXPECT_THROW(solve_width_ratio(b.rbar, b.t0, kSpecimen, activation, 1.9), std::invalid_argument);
  activation.saturation = 0.2;
  EXPECT_THROW(solve_width_ratio(b.rbar, b.t0, kSpecimen, activation, 1.9), std::invalid_argument);
  activation = BondActivation{};
  EXPECT_THROW(solve_width_ratio({}, {}, kSpecimen, activation, 1.9), std::invalid_argument);
  EXPECT_THROW(solve_width_ratio(b.rbar, b.t0, kSpecimen, activation, 2.5), std::invalid_argument);
  const std::vector<double> short_t0(9, kT0);
  EXPECT_THROW(mh_saturation(b.rbar, short_t0, 1.0, kSpecimen, 0.0), std::invalid_argument);
}

} // namespace
} // namespace mhdem::material
