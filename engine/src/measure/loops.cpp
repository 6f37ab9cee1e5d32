#include "measure/loops.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace mhdem::measure {

LoopStats analyse_loop(const std::vector<double>& q, const std::vector<double>& eps) {
  LoopStats s;
  const std::size_t n = q.size();
  if (n < 3) return s;
  s.q_max = *std::max_element(q.begin(), q.end());
  s.q_min = *std::min_element(q.begin(), q.end());
  s.eps_max = *std::max_element(eps.begin(), eps.end());
  s.eps_min = *std::min_element(eps.begin(), eps.end());
  const double deps = s.eps_max - s.eps_min;
  s.modulus = deps > 0.0 ? (s.q_max - s.q_min) / deps : 0.0;
  double twice_area = 0.0; // shoelace in the (eps, q) plane, closed from the last to the first
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t m = (k + 1) % n;
    twice_area += eps[k] * q[m] - eps[m] * q[k];
  }
  s.area = 0.5 * std::abs(twice_area);
  const double triangle = 0.5 * (0.5 * (s.q_max - s.q_min)) * (0.5 * deps);
  s.damping_ratio = triangle > 0.0 ? s.area / (4.0 * std::numbers::pi * triangle) : 0.0;
  return s;
}

CycleTable analyse_cycles(const std::vector<double>& time, const std::vector<double>& q,
                          const std::vector<double>& eps, const std::vector<double>& boundaries) {
  CycleTable t;
  for (std::size_t c = 0; c + 1 < boundaries.size(); ++c) {
    std::vector<double> qs, es;
    for (std::size_t k = 0; k < time.size(); ++k)
      if (time[k] >= boundaries[c] && time[k] < boundaries[c + 1]) {
        qs.push_back(q[k]);
        es.push_back(eps[k]);
      }
    const LoopStats s = analyse_loop(qs, es);
    t.cycle.push_back(static_cast<double>(c + 1));
    t.q_max.push_back(s.q_max);
    t.q_min.push_back(s.q_min);
    t.eps_max.push_back(s.eps_max);
    t.eps_min.push_back(s.eps_min);
    t.modulus.push_back(s.modulus);
    t.area.push_back(s.area);
    t.damping_ratio.push_back(s.damping_ratio);
    t.start_time.push_back(boundaries[c]);
    t.end_time.push_back(boundaries[c + 1]);
  }
  return t;
}

} // namespace mhdem::measure
