#include "contact/contact_store.hpp"

#include <algorithm>

namespace mhdem::contact {

namespace {
bool pair_less(std::int32_t ai, std::int32_t aj, std::int32_t bi, std::int32_t bj) {
  return ai < bi || (ai == bi && aj < bj);
}
} // namespace

void ContactStore::rebuild(std::vector<std::int32_t> new_i, std::vector<std::int32_t> new_j,
                           std::size_t particle_count) {
  const std::size_t n = new_i.size();
  PairHistory h;
  h.shear_force.assign(n, 0.0);
  h.rolling_moment.assign(n, 0.0);
  h.delta_max.assign(n, 0.0);
  h.bond_broken.assign(n, 0);
  std::size_t old = 0;
  for (std::size_t k = 0; k < n; ++k) {
    while (old < i.size() && pair_less(i[old], j[old], new_i[k], new_j[k])) ++old;
    if (old < i.size() && i[old] == new_i[k] && j[old] == new_j[k]) {
      h.shear_force[k] = history.shear_force[old];
      h.rolling_moment[k] = history.rolling_moment[old];
      h.delta_max[k] = history.delta_max[old];
      h.bond_broken[k] = history.bond_broken[old];
    }
  }
  i = std::move(new_i);
  j = std::move(new_j);
  history = std::move(h);
  constants.clear();
  needs_scalar_pass.clear();
  load.assign(n, PairLoad{});
  for (auto* v : {&normal_force, &shear_force_total, &moment_total}) v->assign(n, 0.0);
  build_particle_index(particle_count);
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
  std::size_t lo = 0, hi = i.size();
  while (lo < hi) {
    const std::size_t mid = (lo + hi) / 2;
    if (pair_less(i[mid], j[mid], a, b))
      lo = mid + 1;
    else
      hi = mid;
  }
  return lo < i.size() && i[lo] == a && j[lo] == b ? static_cast<std::int64_t>(lo) : -1;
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
