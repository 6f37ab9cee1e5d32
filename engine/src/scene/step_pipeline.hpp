#pragma once
// The passes a step runs, chosen once from the scene's declared effects (architecture.md,
// "only the effects a scene calls for"). The force kernels are template instantiations, so no
// per-contact branch on flags remains.

#include <string>
#include <vector>

#include "contact/bonded_pair_forces.hpp"
#include "contact/mh_bond_law.hpp"
#include "contact/pair_forces.hpp"
#include "mhdem/scene.hpp"

namespace mhdem::scene {

using PairKernel = void (*)(const contact::PairForceArgs&);
// The bonded pairs (both parts of each, contact::bonded_pair_forces); pair_kernel does the rest.
using BondKernel = void (*)(const contact::PairForceArgs&, const contact::BondForceArgs&);
using GatherKernel = void (*)(ParticleSet&, const contact::ContactStore&);
using WallKernel = void (*)(ParticleSet&, Walls&, contact::WallContacts*,
                            const contact::ContactParameters&, double);

struct StepPipeline {
  std::vector<std::string> passes; // in execution order, for tests and timings
  PairKernel pair_kernel = nullptr;
  BondKernel bond_kernel = nullptr; // nullptr unless the scene declares `bonds`
  GatherKernel gather_kernel = nullptr;
  WallKernel wall_kernel = nullptr;
  bool energy = false; // the kernels write ContactWork; Simulation accounts it after each step
};

// `energy` (record: [energy]) selects the kernels that also write the per-contact work terms.
StepPipeline build_pipeline(const Effects& effects, bool energy = false);

} // namespace mhdem::scene
