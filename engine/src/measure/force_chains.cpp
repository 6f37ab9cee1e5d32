#include "measure/force_chains.hpp"

#include <cstddef>

namespace mhdem::measure {

ForceChainSnapshot force_chains(const Snapshot& s) {
  const ContactSnapshot& c = s.contacts;
  const ParticleSnapshot& p = s.particles;
  ForceChainSnapshot f;
  for (std::size_t k = 0; k < c.i.size(); ++k) {
    if (c.fn[k] == 0.0) continue;
    const auto a = static_cast<std::size_t>(c.i[k]);
    f.i.push_back(c.i[k]);
    f.j.push_back(c.j[k]);
    f.xi.push_back(p.x[a]);
    f.yi.push_back(p.y[a]);
    if (c.j[k] >= 0) {
      const auto b = static_cast<std::size_t>(c.j[k]);
      f.xj.push_back(p.x[b]);
      f.yj.push_back(p.y[b]);
    } else {
      const int w = static_cast<int>(-1 - c.j[k]);
      const bool vertical = w == kLeft || w == kRight;
      f.xj.push_back(vertical ? s.walls.position[w] : p.x[a]);
      f.yj.push_back(vertical ? p.y[a] : s.walls.position[w]);
    }
    f.fn.push_back(c.fn[k]);
    f.fs.push_back(c.fs[k]);
    f.bonded.push_back(c.bonded.empty() ? 0 : c.bonded[k]);
  }
  return f;
}

} // namespace mhdem::measure
