#pragma once
// Per-cycle dynamic modulus and damping ratio of q–eps_a loops (physics.md §8, paper Eqs. 26–27
// with the missing A_L restored): E_d = (q_max - q_min)/(eps_max - eps_min),
// A_L = |shoelace area|, A_T = q_a eps_a / 2 with half-amplitudes, lambda_d = A_L/(4 pi A_T).

#include <vector>

namespace mhdem::measure {

struct LoopStats {
  double q_max = 0, q_min = 0, eps_max = 0, eps_min = 0;
  double modulus = 0;       // E_d [Pa]
  double area = 0;          // A_L [Pa]
  double damping_ratio = 0; // lambda_d
};

// One closed loop from samples (the first and last sample are joined).
LoopStats analyse_loop(const std::vector<double>& q, const std::vector<double>& eps);

struct CycleTable {
  std::vector<double> cycle, q_max, q_min, eps_max, eps_min, modulus, area, damping_ratio,
      start_time, end_time;
};

// Splits a sampled history at the boundary times (ascending; cycle k runs from boundary k to
// k + 1) and analyses each cycle's loop.
CycleTable analyse_cycles(const std::vector<double>& time, const std::vector<double>& q,
                          const std::vector<double>& eps, const std::vector<double>& boundaries);

} // namespace mhdem::measure
