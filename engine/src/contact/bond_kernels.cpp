// The instantiations of the MH bond force pass the engine uses (scene::build_pipeline), compiled
// with the options that let GCC vectorise it (MHDEM_KERNEL_COMPILE_OPTIONS, top-level
// CMakeLists.txt); every other file sees only the extern declarations of mh_bond_law.hpp.
#include "contact/mh_bond_law.hpp"

namespace mhdem::contact {

template void bond_forces<false, false>(const BondForceArgs&);
template void bond_forces<false, true>(const BondForceArgs&);
template void bond_forces<true, false>(const BondForceArgs&);
template void bond_forces<true, true>(const BondForceArgs&);

} // namespace mhdem::contact
