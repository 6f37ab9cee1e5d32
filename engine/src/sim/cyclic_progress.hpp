#pragma once
// How far a cyclic stage is, for its progress line's ETA: the share of its deviatoric stress path
// done. The stage loads from q ~ 0 to +q_cyc (the first cycle boundary), then each cycle runs
// +q_cyc -> -q_cyc -> +q_cyc, 4 q_cyc of path: 1 + 4 N q_cyc in all for N cycles. A count of whole
// cycles stays 0 through the whole first cycle, and the step budget (max_steps) then gave ETAs of
// weeks (a paper-profile run printed "0%  ETA 1550019 s" for its first 20 minutes).

#include <algorithm>
#include <cstddef>

namespace mhdem {

// q_ratio = q / q_cyc now; boundaries: the +q_cyc reversals so far; unloading: heading for
// -q_cyc; cycles: the stage's end.cycles (> 0).
inline double cyclic_path_fraction(double q_ratio, std::size_t boundaries, bool unloading,
                                   int cycles) {
  double done = 0.0; // in units of q_cyc
  if (boundaries == 0)
    done = std::clamp(q_ratio, 0.0, 1.0);
  else
    done = 1.0 + 4.0 * static_cast<double>(boundaries - 1) +
           (unloading ? std::clamp(1.0 - q_ratio, 0.0, 2.0)
                      : 2.0 + std::clamp(q_ratio + 1.0, 0.0, 2.0));
  return std::clamp(done / (1.0 + 4.0 * cycles), 0.0, 1.0);
}

} // namespace mhdem
