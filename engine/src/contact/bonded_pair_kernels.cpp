// The instantiations of the bonded pair pass the engine uses (scene::build_pipeline), compiled
// with the options that let GCC vectorise it (MHDEM_KERNEL_COMPILE_OPTIONS, top-level
// CMakeLists.txt); every other file sees only the extern declarations of bonded_pair_forces.hpp.
#include "contact/bonded_pair_forces.hpp"

namespace mhdem::contact {

template void bonded_pair_forces<false, false, false>(const PairForceArgs&, const BondForceArgs&);
template void bonded_pair_forces<false, true, false>(const PairForceArgs&, const BondForceArgs&);
template void bonded_pair_forces<true, false, false>(const PairForceArgs&, const BondForceArgs&);
template void bonded_pair_forces<true, true, false>(const PairForceArgs&, const BondForceArgs&);
template void bonded_pair_forces<false, false, true>(const PairForceArgs&, const BondForceArgs&);
template void bonded_pair_forces<false, true, true>(const PairForceArgs&, const BondForceArgs&);
template void bonded_pair_forces<true, false, true>(const PairForceArgs&, const BondForceArgs&);
template void bonded_pair_forces<true, true, true>(const PairForceArgs&, const BondForceArgs&);

} // namespace mhdem::contact
