#pragma once
// A seeded sequence of doubles in [0, 1) (a 64-bit LCG, its top 53 bits) for test scenes that
// must be the same on every platform and standard library (std::uniform_real_distribution is not).

#include <cstdint>

namespace mhdem::test {

class UniformSequence {
public:
  explicit UniformSequence(std::uint64_t seed)
      : state_(seed) {}
  double operator()() {
    state_ = state_ * 6364136223846793005ULL + 1442695040888963407ULL;
    return static_cast<double>(state_ >> 11) * 0x1.0p-53;
  }

private:
  std::uint64_t state_;
};

} // namespace mhdem::test
