// The instantiations of the unbonded pair force pass, with and without energy bookkeeping, compiled
// with the options that let GCC vectorise it (MHDEM_KERNEL_COMPILE_OPTIONS, top-level
// CMakeLists.txt); every other file sees only the extern declarations of pair_forces.hpp.
#include "contact/pair_forces.hpp"

namespace mhdem::contact {

template void pair_forces<false, false, false, false>(const PairForceArgs&);
template void pair_forces<false, false, true, false>(const PairForceArgs&);
template void pair_forces<false, true, false, false>(const PairForceArgs&);
template void pair_forces<false, true, true, false>(const PairForceArgs&);
template void pair_forces<true, false, false, false>(const PairForceArgs&);
template void pair_forces<true, false, true, false>(const PairForceArgs&);
template void pair_forces<true, true, false, false>(const PairForceArgs&);
template void pair_forces<true, true, true, false>(const PairForceArgs&);
template void pair_forces<false, false, false, true>(const PairForceArgs&);
template void pair_forces<false, false, true, true>(const PairForceArgs&);
template void pair_forces<false, true, false, true>(const PairForceArgs&);
template void pair_forces<false, true, true, true>(const PairForceArgs&);
template void pair_forces<true, false, false, true>(const PairForceArgs&);
template void pair_forces<true, false, true, true>(const PairForceArgs&);
template void pair_forces<true, true, false, true>(const PairForceArgs&);
template void pair_forces<true, true, true, true>(const PairForceArgs&);

} // namespace mhdem::contact
