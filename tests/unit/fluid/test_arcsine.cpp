#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <random>

#include "fluid/arcsine.hpp"

namespace mhdem::fluid {
namespace {

// Units in the last place between two finite doubles of the same sign.
std::int64_t ulps_apart(double a, double b) {
  return std::abs(std::bit_cast<std::int64_t>(a) - std::bit_cast<std::int64_t>(b));
}

TEST(Arcsine, WithinOneUlpOfGlibc) {
  // 1 ulp: the approximations' own error is ~1e-18 (Cephes' peak relative error), so what
  // remains is the rounding of their dozen operations against glibc's (almost always correctly
  // rounded) result. Over [0, 1] uniformly, near 0, across the 0.625 switch and near 1, where a
  // disk's edge is nearly tangent.
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::int64_t worst = 0;
  int differ = 0;
  constexpr int kSamples = 2000000;
  for (int k = 0; k < kSamples; ++k) {
    double s = unit(rng);
    if (k % 4 == 1) s *= 1e-6;
    if (k % 4 == 2) s = 0.625 + 1e-3 * (s - 0.5);
    if (k % 4 == 3) s = 1.0 - 1e-7 * s;
    const std::int64_t apart = ulps_apart(arcsine(s), std::asin(s));
    worst = std::max(worst, apart);
    differ += apart != 0;
    ASSERT_LE(apart, 1) << "asin(" << s << ")";
  }
  std::printf("arcsine: %d of %d differ from glibc's, by at most %lld ulp\n", differ, kSamples,
              static_cast<long long>(worst));
}

TEST(Arcsine, TheClosedFormValues) {
  EXPECT_EQ(arcsine(0.0), 0.0);
  EXPECT_EQ(arcsine(1.0), std::numbers::pi / 2); // the double nearest pi/2
  EXPECT_EQ(arcsine(-1.0), -std::numbers::pi / 2);
  EXPECT_LE(ulps_apart(arcsine(0.5), std::numbers::pi / 6), 1); // 1 ulp, as above
  EXPECT_EQ(arcsine(1e-300), 1e-300);                           // asin x = x to the bit below ~1e-8
  EXPECT_TRUE(std::isnan(arcsine(1.0 + 1e-15)));                // outside the domain, as glibc's
}

TEST(Arcsine, OddToTheBit) {
  // set_disk_row_edge takes H(-w) as -H(w): exact only if arcsine(-s) is -arcsine(s) to the bit.
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int k = 0; k < 1000000; ++k) {
    double s = unit(rng);
    if (k % 3 == 1) s *= 1e-4;
    if (k % 3 == 2) s = 1.0 - 1e-6 * s;
    ASSERT_EQ(arcsine(-s), -arcsine(s)) << s;
  }
}

} // namespace
} // namespace mhdem::fluid
