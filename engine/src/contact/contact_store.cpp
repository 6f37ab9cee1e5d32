#include "contact/contact_store.hpp"

#include <algorithm>
#include <stdexcept>

namespace mhdem::contact {

namespace {
bool pair_less(std::int32_t ai, std::int32_t aj, std::int32_t bi, std::int32_t bj) {
  return ai < bi || (ai == bi && aj < bj);
}
} // namespace

namespace {
// The slots [0, split) and [split, i.size()), each sorted by (i, j), merged into (i, j) order.
std::vector<std::int32_t> merged_slots(const std::vector<std::int32_t>& i,
                                       const std::vector<std::int32_t>& j, std::size_t split) {
  std::vector<std::int32_t> slots(i.size());
  for (std::size_t k = 0; k < slots.size(); ++k) slots[k] = static_cast<std::int32_t>(k);
  if (split == 0 || split == slots.size()) return slots;
  std::vector<std::int32_t> merged(slots.size());
  std::merge(slots.begin(), slots.begin() + static_cast<std::ptrdiff_t>(split),
             slots.begin() + static_cast<std::ptrdiff_t>(split), slots.end(), merged.begin(),
             [&](std::int32_t a, std::int32_t b) { return pair_less(i[a], j[a], i[b], j[b]); });
  return merged;
}
} // namespace

std::vector<std::int32_t> ContactStore::slots_in_pair_order() const {
  return merged_slots(i, j, bonded_count);
}

void ContactStore::rebuild(std::vector<std::int32_t> new_i, std::vector<std::int32_t> new_j,
                           std::size_t particle_count, const std::vector<std::int32_t>& bond_i,
                           const std::vector<std::int32_t>& bond_j) {
  const std::size_t nb = bond_i.size();
  for (std::size_t b = 1; b < nb; ++b)
    if (!pair_less(bond_i[b - 1], bond_j[b - 1], bond_i[b], bond_j[b]))
      throw std::logic_error("ContactStore::rebuild: bonds not sorted by (i, j)");
  if (nb > 0) { // the bonded pairs, then the others in their order
    std::vector<std::int32_t> li(bond_i), lj(bond_j);
    li.reserve(nb + new_i.size());
    lj.reserve(nb + new_i.size());
    std::size_t b = 0;
    for (std::size_t k = 0; k < new_i.size(); ++k) {
      while (b < nb && pair_less(bond_i[b], bond_j[b], new_i[k], new_j[k])) ++b;
      if (b < nb && bond_i[b] == new_i[k] && bond_j[b] == new_j[k]) continue;
      li.push_back(new_i[k]);
      lj.push_back(new_j[k]);
    }
    new_i = std::move(li);
    new_j = std::move(lj);
  }
  const std::size_t n = new_i.size();
  PairHistory h;
  h.shear_force.assign(n, 0.0);
  h.rolling_moment.assign(n, 0.0);
  h.delta_max.assign(n, 0.0);
  h.bond_broken.assign(n, 0);
  // Old and new slots walked in (i, j) order.
  const std::vector<std::int32_t> old_order = slots_in_pair_order();
  const std::vector<std::int32_t> new_order = merged_slots(new_i, new_j, nb);
  std::size_t o = 0;
  for (const std::int32_t k : new_order) {
    while (o < old_order.size() && pair_less(i[old_order[o]], j[old_order[o]], new_i[k], new_j[k]))
      ++o;
    if (o == old_order.size()) break;
    const std::int32_t old = old_order[o];
    if (i[old] == new_i[k] && j[old] == new_j[k]) {
      h.shear_force[k] = history.shear_force[old];
      h.rolling_moment[k] = history.rolling_moment[old];
      h.delta_max[k] = history.delta_max[old];
      h.bond_broken[k] = history.bond_broken[old];
    }
  }
  i = std::move(new_i);
  j = std::move(new_j);
  bonded_count = nb;
  history = std::move(h);
  constants.clear();
  needs_scalar_pass.clear();
  load.assign(n, PairLoad{});
  for (auto* v : {&normal_force, &shear_force_total, &moment_total}) v->assign(n, 0.0);
  build_particle_index(particle_count);
}

void ContactStore::lay_out_bonds(const std::vector<std::int32_t>& bond_i,
                                 const std::vector<std::int32_t>& bond_j,
                                 std::size_t particle_count) {
  std::vector<std::int32_t> si, sj;
  si.reserve(size());
  sj.reserve(size());
  for (const std::int32_t k : slots_in_pair_order()) {
    si.push_back(i[k]);
    sj.push_back(j[k]);
  }
  rebuild(std::move(si), std::move(sj), particle_count, bond_i, bond_j);
}

void ContactStore::build_particle_index(std::size_t particle_count) {
  pairs_of_particle_offset.assign(particle_count + 1, 0);
  for (std::size_t k = 0; k < i.size(); ++k) {
    ++pairs_of_particle_offset[i[k] + 1];
    ++pairs_of_particle_offset[j[k] + 1];
  }
  for (std::size_t p = 0; p < particle_count; ++p)
    pairs_of_particle_offset[p + 1] += pairs_of_particle_offset[p];
  pairs_of_particle.assign(2 * i.size(), 0);
  std::vector<std::int32_t> fill(pairs_of_particle_offset.begin(),
                                 pairs_of_particle_offset.end() - 1);
  // Pair order within a particle's list is increasing pair index: sums are order-fixed.
  for (std::size_t k = 0; k < i.size(); ++k) {
    pairs_of_particle[fill[i[k]]++] = static_cast<std::int32_t>(2 * k);
    pairs_of_particle[fill[j[k]]++] = static_cast<std::int32_t>(2 * k + 1);
  }
}

std::int64_t ContactStore::active_count() const {
  std::int64_t n = 0;
  for (double f : normal_force) n += f > 0.0 ? 1 : 0;
  return n;
}

std::int64_t ContactStore::find(std::int32_t a, std::int32_t b) const {
  // In each sorted run: the bonded pairs, then the others.
  const auto search = [&](std::size_t lo, std::size_t hi) -> std::int64_t {
    const std::size_t end = hi;
    while (lo < hi) {
      const std::size_t mid = (lo + hi) / 2;
      if (pair_less(i[mid], j[mid], a, b))
        lo = mid + 1;
      else
        hi = mid;
    }
    return lo < end && i[lo] == a && j[lo] == b ? static_cast<std::int64_t>(lo) : -1;
  };
  const std::int64_t bonded = search(0, bonded_count);
  return bonded >= 0 ? bonded : search(bonded_count, i.size());
}

void WallContacts::rebuild(std::vector<std::int32_t> new_particles) {
  std::vector<double> fs(new_particles.size(), 0.0);
  std::size_t old = 0;
  for (std::size_t k = 0; k < new_particles.size(); ++k) {
    while (old < particle.size() && particle[old] < new_particles[k]) ++old;
    if (old < particle.size() && particle[old] == new_particles[k]) fs[k] = shear_force[old];
  }
  particle = std::move(new_particles);
  shear_force = std::move(fs);
  normal_force.assign(particle.size(), 0.0);
  shear_force_total.assign(particle.size(), 0.0);
}

} // namespace mhdem::contact
