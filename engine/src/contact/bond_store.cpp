#include "contact/bond_store.hpp"

#include <algorithm>
#include <array>

namespace mhdem::contact {

namespace {

template <typename F> void for_each_column(BondStore& b, F&& f) {
  f(b.kn);
  f(b.ks);
  f(b.kr);
  f(b.width);
  f(b.inv_width);
  f(b.mean_thickness);
  f(b.min_thickness);
  f(b.area);
  f(b.shear_factor);
  f(b.rolling_factor);
  f(b.normal_displacement);
  f(b.shear_force);
  f(b.moment);
  f(b.load);
  f(b.normal_force);
  f(b.normal_strain_rate);
  f(b.shear_strain_rate);
}

} // namespace

void BondStore::add(std::int32_t a, std::int32_t b, const BondConstants& k) {
  i.push_back(std::min(a, b));
  j.push_back(std::max(a, b));
  kn.push_back(k.kn);
  ks.push_back(k.ks);
  kr.push_back(k.kr);
  width.push_back(k.width);
  inv_width.push_back(1.0 / k.width);
  mean_thickness.push_back(k.mean_thickness);
  min_thickness.push_back(k.min_thickness);
  area.push_back(k.area);
  shear_factor.push_back(k.shear_factor);
  rolling_factor.push_back(k.rolling_factor);
  for (auto* v : {&normal_displacement, &shear_force, &moment, &normal_force, &normal_strain_rate,
                  &shear_strain_rate})
    v->push_back(0.0);
  load.push_back(PairLoad{});
  broke.push_back(BondBreak::intact);
  needs_exact_check.push_back(0);
  drop_dashpots(); // for all again
  ++version;
}

void BondStore::drop_dashpots() {
  for (auto* v : {&dashpot_normal, &dashpot_shear, &dashpot_rolling}) v->clear();
}

void BondStore::derive() {
  needs_exact_check.resize(width.size());
  inv_width.resize(width.size());
  std::transform(width.begin(), width.end(), inv_width.begin(), [](double w) { return 1.0 / w; });
  drop_dashpots();
  ++version;
}

std::size_t BondStore::remove_broken() {
  // Columns that are sized only some of the time move with their bonds when they are: the energy
  // kernels' dashpot parts (only with `record: [energy]`; read after the removal by
  // Simulation::account_energy) and the dashpot coefficients (once prepared). Else they are
  // emptied (the coefficients then wait for prepare_bond_dashpots).
  const std::array<std::vector<double>*, 6> optional_columns{
      &fn_damp, &fs_damp, &m_damp, &dashpot_normal, &dashpot_shear, &dashpot_rolling};
  std::size_t kept = 0;
  const std::size_t n = size();
  for (std::size_t k = 0; k < n; ++k) {
    if (broke[k] != BondBreak::intact) continue;
    if (kept != k) {
      i[kept] = i[k];
      j[kept] = j[k];
      for_each_column(*this, [&](auto& v) { v[kept] = v[k]; });
      for (auto* v : optional_columns)
        if (v->size() == n) (*v)[kept] = (*v)[k];
    }
    broke[kept] = BondBreak::intact;
    ++kept;
  }
  i.resize(kept);
  j.resize(kept);
  broke.resize(kept);
  needs_exact_check.resize(kept);
  for_each_column(*this, [&](auto& v) { v.resize(kept); });
  for (auto* v : optional_columns) v->resize(v->size() == n ? kept : 0);
  if (kept != n) ++version;
  return n - kept;
}

void BondStore::sort_by_pair() {
  const std::size_t n = size();
  std::vector<std::size_t> order(n);
  for (std::size_t k = 0; k < n; ++k) order[k] = k;
  const auto less = [&](std::size_t a, std::size_t b) {
    return i[a] < i[b] || (i[a] == i[b] && j[a] < j[b]);
  };
  if (std::is_sorted(order.begin(), order.end(), less)) return;
  std::stable_sort(order.begin(), order.end(), less);
  const auto permute = [&](auto& v) {
    if (v.size() != n) return;
    auto copy = v;
    for (std::size_t k = 0; k < n; ++k) v[k] = copy[order[k]];
  };
  permute(i);
  permute(j);
  permute(broke);
  permute(needs_exact_check);
  for_each_column(*this, permute);
  for (auto* v : {&fn_damp, &fs_damp, &m_damp, &dashpot_normal, &dashpot_shear, &dashpot_rolling})
    permute(*v);
  ++version;
}

void BondStore::clear() {
  i.clear();
  j.clear();
  broke.clear();
  needs_exact_check.clear();
  for_each_column(*this, [](auto& v) { v.clear(); });
  drop_dashpots();
  breaks.clear();
  activated = 0;
  ++version;
}

std::int64_t BondStore::broken_count(BondBreak type) const {
  return std::count_if(breaks.begin(), breaks.end(),
                       [type](const BondBreakEvent& e) { return e.type == type; });
}

} // namespace mhdem::contact
