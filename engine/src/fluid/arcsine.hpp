#pragma once
// asin for the porosity's exact disk-cell areas, where glibc's asin (correctly rounded in most
// cases, and out of line) took 7-8 % of a gridded step: 3x faster, within 1 ulp of glibc's on
// [-1, 1] (tests/unit/fluid/test_arcsine.cpp) and odd to the bit by construction, which the
// shared-edge areas rely on (set_disk_row_edge takes H(-w) as -H(w)). The rational
// approximations are S. L. Moshier's, from the Cephes library (also the base of the SIMD asin of
// GROMACS and of Agner Fog's vector class library):
//   |x| <= 0.625: asin(x) = x + x z P(z)/Q(z), z = x^2;
//   |x| >  0.625: asin(x) = pi/2 - sqrt(2w) (1 + w R(w)/S(w)), w = 1 - |x|,
// pi/2 split in two parts so that the large branch keeps its last bits.
#include <array>
#include <cmath>
#include <cstddef>

namespace mhdem::fluid {

namespace detail {
// c[0] z^(N-1) + ... + c[N-1].
template <std::size_t N> constexpr double horner(double z, const std::array<double, N>& c) {
  double sum = c[0];
  for (std::size_t k = 1; k < N; ++k) sum = sum * z + c[k];
  return sum;
}
} // namespace detail

inline double arcsine(double x) {
  constexpr std::array<double, 6> p{4.253011369004428248960e-3, -6.019598008014123785661e-1,
                                    5.444622390564711410273e0,  -1.626247967210700244449e1,
                                    1.956261983317594739197e1,  -8.198089802484824371615e0};
  constexpr std::array<double, 6> q{1.0,
                                    -1.474091372988853791896e1,
                                    7.049610280856842141659e1,
                                    -1.471791292232726029859e2,
                                    1.395105614657485689735e2,
                                    -4.918853881490881290097e1};
  constexpr std::array<double, 5> r{2.967721961301243206100e-3, -5.634242780008963776856e-1,
                                    6.968710824104713396794e0, -2.556901049652824852289e1,
                                    2.853665548261061424989e1};
  constexpr std::array<double, 5> s{1.0, -2.194779531642920639778e1, 1.470656354026814941758e2,
                                    -3.838770957603691357202e2, 3.424398657913078477438e2};
  constexpr double quarter_pi = 7.85398163397448309616e-1;
  constexpr double half_pi_low_bits = 6.123233995736765886130e-17; // pi/2 - double(pi/2)
  const double a = std::abs(x);
  double angle;
  if (a > 0.625) {
    const double w = 1.0 - a;
    const double root = std::sqrt(w + w);
    const double tail = root * (w * detail::horner(w, r) / detail::horner(w, s)) - half_pi_low_bits;
    angle = ((quarter_pi - root) - tail) + quarter_pi;
  } else {
    const double z = a * a;
    angle = a * (z * detail::horner(z, p) / detail::horner(z, q)) + a;
  }
  return std::copysign(angle, x);
}

} // namespace mhdem::fluid
