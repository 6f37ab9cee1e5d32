#pragma once
// The micromechanical recorders a scene asks for (outputs.record, docs/output-schema.md): the
// series channels they add, their values at a recording point, and the groups they add to a
// snapshot. A recorder that is not asked for adds nothing and runs no code; `invocations()`
// counts the recorder calls that did run (tests check it stays 0 without `record`).

#include <cstdint>
#include <vector>

#include "mhdem/results.hpp"
#include "mhdem/scene.hpp"

namespace mhdem {
class Simulation;
}

namespace mhdem::measure {

class RecorderSet {
public:
  explicit RecorderSet(const Outputs& outputs)
      : record_(outputs.record)
      , bins_(outputs.fabric_bins)
      , apr_cells_(outputs.apr_cells) {}

  const Recorders& record() const { return record_; }
  // The channels the recorders add to /series, in row order (after the engine's own).
  std::vector<SeriesChannel> channels() const;
  // Appends one value per channel of channels() for the current state. `threshold_saturation` is
  // S_MH0 of the activation (Eq. 28).
  void append_series(const Simulation& sim, double threshold_saturation, std::vector<double>& row);
  // Adds the force_chains, fabric and apr groups the scene records to `s` (built from `sim`).
  void decorate(const Simulation& sim, Snapshot& s);

  std::int64_t invocations() const { return invocations_; }

private:
  Recorders record_;
  int bins_;
  std::array<int, 2> apr_cells_;
  std::int64_t invocations_ = 0;
};

} // namespace mhdem::measure
