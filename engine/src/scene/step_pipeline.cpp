#include "scene/step_pipeline.hpp"

namespace mhdem::scene {

namespace {

template <bool Rolling, bool Damping, bool Energy> PairKernel pick_pair_kernel(bool bonds) {
  return bonds ? &contact::pair_forces<Rolling, Damping, true, Energy>
               : &contact::pair_forces<Rolling, Damping, false, Energy>;
}

template <bool Energy> PairKernel pick_pair_kernel(bool rolling, bool damping, bool bonds) {
  if (rolling)
    return damping ? pick_pair_kernel<true, true, Energy>(bonds)
                   : pick_pair_kernel<true, false, Energy>(bonds);
  return damping ? pick_pair_kernel<false, true, Energy>(bonds)
                 : pick_pair_kernel<false, false, Energy>(bonds);
}

template <bool Energy> void pick_kernels(StepPipeline& p, bool rolling, bool damping, bool bonds) {
  p.pair_kernel = pick_pair_kernel<Energy>(rolling, damping, bonds);
  if (bonds) {
    if (rolling)
      p.bond_kernel = damping ? &contact::bonded_pair_forces<true, true, Energy>
                              : &contact::bonded_pair_forces<true, false, Energy>;
    else
      p.bond_kernel = damping ? &contact::bonded_pair_forces<false, true, Energy>
                              : &contact::bonded_pair_forces<false, false, Energy>;
  }
  p.wall_kernel =
      damping ? &contact::wall_forces<true, Energy> : &contact::wall_forces<false, Energy>;
}

} // namespace

StepPipeline build_pipeline(const Effects& effects, bool energy) {
  StepPipeline p;
  const bool rolling = effects.rolling_resistance, damping = effects.viscous_damping;
  const bool bonds = effects.bonds;
  if (energy)
    pick_kernels<true>(p, rolling, damping, bonds);
  else
    pick_kernels<false>(p, rolling, damping, bonds);
  p.gather_kernel = &contact::gather_forces;
  p.energy = energy;

  p.passes = {"integrate_first_half", "neighbour_update", "contact_forces"};
  if (rolling) p.passes.push_back("rolling_resistance");
  if (damping) p.passes.push_back("viscous_damping");
  if (bonds) p.passes.push_back("bond_forces");
  p.passes.insert(p.passes.end(), {"gather_forces", "wall_forces"});
  if (bonds) p.passes.push_back("bond_breakage");
  if (effects.gravity) p.passes.push_back("gravity");
  if (effects.pore_fluid) p.passes.push_back("pore_fluid");
  p.passes.push_back("integrate_second_half");
  if (energy) p.passes.push_back("energy_accounting");
  return p;
}

} // namespace mhdem::scene
