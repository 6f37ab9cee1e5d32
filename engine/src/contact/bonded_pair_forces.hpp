#pragma once
// The bonded contacts of a step in one pass: for each bonded pair (pair slots [0, bonded_count),
// which are the bonds of the bond store in its order), the particle part (the unbonded law,
// pair_lane) and the bond part (bond_lane) from the same kinematics, their loads summed into the
// pair's load. The bond part alone read its two disks again (12 gathers per bond, ~60 % of the
// bond pass: docs/performance.md round 12) and the gather summed a second entry per bonded pair.

#include <algorithm>
#include <cstdint>

#include <omp.h>

#include "contact/mh_bond_law.hpp"
#include "contact/pair_forces.hpp"

namespace mhdem::contact {

inline PairLoad sum_of_loads(const PairLoad& a, const PairLoad& b) {
  return {a.fx + b.fx, a.fy + b.fy, {a.torque[0] + b.torque[0], a.torque[1] + b.torque[1]}};
}

// The particle part's load of pair q from its written forces (pair_force's expressions: the same
// roundings), for a bonded pair whose bond broke in this step.
inline PairLoad particle_part_load(const PairKernelView& v, std::int64_t q) {
  const PairCentres c = pair_centres(v, q);
  if (c.apart()) return PairLoad{};
  const PairKinematics kin = pair_kinematics(v, c);
  const double fn = v.o_fn[q], fs = v.o_fs[q], moment = v.o_m[q];
  return PairLoad{-fn * kin.nx + fs * kin.tx,
                  -fn * kin.ny + fs * kin.ty,
                  {c.ri * fs + moment, c.rj * fs - moment}};
}

// Bonded pair q with the scalar particle law (no per-pair constants, or constants made for other
// radii: pair_force) and the bond part. `bond_loads_written`: the vector loop has already advanced
// the bond's springs and left its bond part alone in the pair's load (0 + the bond part).
template <bool Rolling, bool Damping, bool Energy>
void bonded_pair_scalar(const PairKernelView& v, const BondLaneView& bv, std::int64_t q,
                        bool bond_loads_written) {
  PairLoad* const o_load = v.o_load;
  PairLoad bond_part;
  if (bond_loads_written) {
    bond_part = o_load[q];
  } else {
    const PairCentres c = pair_centres(v, q);
    bond_part =
        bond_lane<Damping, Energy>(bv, q, pair_kinematics(v, c), c.ri, c.rj, v.pw[c.i], v.pw[c.j]);
  }
  pair_force<Rolling, Damping, true, Energy>(v, q);
  o_load[q] = sum_of_loads(o_load[q], bond_part);
}

// Both parts of bonded pairs [begin, end) as one vectorisable loop (pair_lane, bond_lane), for
// pairs whose constants were made for their radii; flags the others as pair_forces_vector_pass
// does (their bond part alone in their load) and returns whether there were any.
template <bool Rolling, bool Damping, bool Energy>
bool bonded_pair_vector_pass(const PairKernelView& v, const BondLaneView& bv, std::int64_t begin,
                             std::int64_t end) {
  std::int32_t* const scalar = v.scalar;
  // Copies whose address nothing else holds, as pair_forces_vector_pass's.
  const PairKernelView lane_view = v;
  const BondLaneView bond_view = bv;
  const auto bond_part = [&bond_view](std::int64_t q, const PairKinematics& kin, double ri,
                                      double rj, double wi, double wj) {
    return bond_lane<Damping, Energy>(bond_view, q, kin, ri, rj, wi, wj);
  };
  std::int32_t any_scalar = 0;
#pragma omp simd safelen(8) reduction(| : any_scalar)
  for (std::int64_t q = begin; q < end; ++q) {
    const std::int32_t flag = pair_lane<Rolling, Damping, true, Energy>(lane_view, q, bond_part);
    scalar[q] = flag;
    any_scalar |= flag;
  }
  return any_scalar != 0;
}

// Called inside a parallel region (orphaned: ends with a barrier). Requires the bond store's
// dashpot columns prepared (prepare_bond_dashpots) and bond q to be pair q for q < bonded_count;
// Energy: pairs->work and the bonds' dashpot parts sized by the caller. Per chunk of each thread's
// share: both parts as one vectorised loop, the scalar law for the pairs it left (stale
// constants; the kink work), the strength bound (flag_exact_checks) and the exact strength of the
// bonds it cannot clear (break_flagged_bonds), whose break leaves the particle part alone in the
// pair's load.
template <bool Rolling, bool Damping, bool Energy, bool PerBondFloor>
void bonded_pair_forces_pass(const PairForceArgs& pa, const BondForceArgs& ba) {
  const PairKernelView v = pair_kernel_view(pa);
  BondStore& b = *ba.bonds;
  const BondLaneView bv = bond_lane_view(b, ba.dt);
  const ExactCheckArgs checks = exact_check_args(ba, PerBondFloor);
  const std::int64_t n = static_cast<std::int64_t>(v.c.bonded_count);
  PairLoad* const o_load = v.o_load;
  const auto drop_bond_load = [&v, o_load](std::int64_t q) {
    o_load[q] = particle_part_load(v, q);
  };
  const auto [share_begin, share_end] =
      thread_share(0, n, omp_get_thread_num(), omp_get_num_threads(), pa.last_thread_share);
  for (std::int64_t chunk = share_begin; chunk < share_end; chunk += kBondChunk) {
    const std::int64_t chunk_end = std::min(share_end, chunk + kBondChunk);
    if (v.have_constants) {
      const std::int32_t* const scalar = v.scalar;
      if (bonded_pair_vector_pass<Rolling, Damping, Energy>(v, bv, chunk, chunk_end))
        for (std::int64_t q = chunk; q < chunk_end; ++q) {
          if (scalar[q] == ContactStore::kStaleConstants)
            bonded_pair_scalar<Rolling, Damping, Energy>(v, bv, q, true);
          if constexpr (Energy)
            if (scalar[q] == ContactStore::kKinkWork) pair_kink_work(v, q);
        }
    } else {
      for (std::int64_t q = chunk; q < chunk_end; ++q)
        bonded_pair_scalar<Rolling, Damping, Energy>(v, bv, q, false);
    }
    // Most chunks have no bond near its strength: nothing to evaluate exactly.
    if (flag_exact_checks<PerBondFloor>(b, chunk, chunk_end, checks))
      break_flagged_bonds<Energy, PerBondFloor>(ba, chunk, chunk_end, drop_bond_load);
  }
  if (pa.barrier_after_bonded) {
#pragma omp barrier
  }
}

template <bool Rolling, bool Damping, bool Energy = false>
void bonded_pair_forces(const PairForceArgs& pa, const BondForceArgs& ba) {
  if (ba.bond_water_pressure)
    bonded_pair_forces_pass<Rolling, Damping, Energy, true>(pa, ba);
  else
    bonded_pair_forces_pass<Rolling, Damping, Energy, false>(pa, ba);
}

// Instantiated in bonded_pair_kernels.cpp only (compiled to vectorise the pass), so that every
// caller, the unit tests included, runs that code.
extern template void bonded_pair_forces<false, false, false>(const PairForceArgs&,
                                                             const BondForceArgs&);
extern template void bonded_pair_forces<false, true, false>(const PairForceArgs&,
                                                            const BondForceArgs&);
extern template void bonded_pair_forces<true, false, false>(const PairForceArgs&,
                                                            const BondForceArgs&);
extern template void bonded_pair_forces<true, true, false>(const PairForceArgs&,
                                                           const BondForceArgs&);
extern template void bonded_pair_forces<false, false, true>(const PairForceArgs&,
                                                            const BondForceArgs&);
extern template void bonded_pair_forces<false, true, true>(const PairForceArgs&,
                                                           const BondForceArgs&);
extern template void bonded_pair_forces<true, false, true>(const PairForceArgs&,
                                                           const BondForceArgs&);
extern template void bonded_pair_forces<true, true, true>(const PairForceArgs&,
                                                          const BondForceArgs&);

} // namespace mhdem::contact
