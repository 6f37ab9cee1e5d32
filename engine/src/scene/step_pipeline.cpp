#include "scene/step_pipeline.hpp"

namespace mhdem::scene {

namespace {

template <bool Rolling, bool Damping> PairKernel pick_pair_kernel() {
  return &contact::pair_forces<Rolling, Damping>;
}

} // namespace

StepPipeline build_pipeline(const Effects& effects) {
  StepPipeline p;
  const bool rolling = effects.rolling_resistance, damping = effects.viscous_damping;
  if (rolling)
    p.pair_kernel = damping ? pick_pair_kernel<true, true>() : pick_pair_kernel<true, false>();
  else
    p.pair_kernel = damping ? pick_pair_kernel<false, true>() : pick_pair_kernel<false, false>();
  p.wall_kernel = damping ? &contact::wall_forces<true> : &contact::wall_forces<false>;

  p.passes = {"integrate_first_half", "neighbour_update", "contact_forces"};
  if (rolling) p.passes.push_back("rolling_resistance");
  if (damping) p.passes.push_back("viscous_damping");
  p.passes.insert(p.passes.end(), {"gather_forces", "wall_forces", "integrate_second_half"});
  return p;
}

} // namespace mhdem::scene
