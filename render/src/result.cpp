#include "result.hpp"

#include <algorithm>
#include <charconv>
#include <cstdio>
#include <regex>
#include <sstream>

namespace mhdem::render {

double Fabric::total() const {
  double s = 0;
  for (double c : counts) s += c;
  return s;
}

namespace {

std::string join(const std::vector<std::string>& v, size_t limit = 12) {
  std::string s;
  for (size_t k = 0; k < v.size() && k < limit; ++k) s += (k ? ", " : "") + v[k];
  if (v.size() > limit) s += ", ...";
  return s;
}

std::optional<long> parse_int(const std::string& s) {
  long v = 0;
  auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || p != s.data() + s.size() || s.empty()) return std::nullopt;
  return v;
}

template <class T> std::vector<T> as(const std::vector<double>& v) {
  return std::vector<T>(v.begin(), v.end());
}

} // namespace

std::string format_number(double v, int significant) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*g", significant, v);
  return buf;
}

std::string format_stress(double pa) {
  if (std::abs(pa) >= 1e5) return format_number(pa / 1e6) + " MPa";
  if (std::abs(pa) >= 1e2) return format_number(pa / 1e3) + " kPa";
  return format_number(pa) + " Pa";
}

Result::Result(const std::string& path)
    : h5_(path) {
  if (!h5_.exists("/snapshots"))
    h5_.fail("/snapshots", "a group of snapshots (an mhdem result)", "none");
  int n = 0;
  if (h5_.has_attr("/snapshots", "count"))
    n = static_cast<int>(h5_.attr_f64("/snapshots", "count"));
  else
    n = static_cast<int>(h5_.children("/snapshots").size());
  for (int k = 0; k < n; ++k) {
    std::string g = "/snapshots/" + std::to_string(k);
    labels_.push_back(h5_.has_attr(g, "label") ? h5_.attr_string(g, "label") : std::string());
  }
  for (const auto& key : h5_.attr_names("/summary")) {
    try {
      summary_[key] = h5_.attr_f64("/summary", key);
    } catch (const RenderError&) {
      // non-numeric summary attributes are not used
    }
  }
  if (h5_.exists("/config")) config_ = h5_.read_string("/config");
}

int Result::resolve(const std::string& at) const {
  const int n = count();
  if (n == 0) h5_.fail("/snapshots", "at least one snapshot", "none (@count = 0)");
  for (int k = 0; k < n; ++k)
    if (labels_[k] == at) return k;
  if (auto idx = parse_int(at)) {
    long k = *idx < 0 ? n + *idx : *idx;
    if (k >= 0 && k < n) return static_cast<int>(k);
    h5_.fail("/snapshots/" + at, "an existing snapshot (0.." + std::to_string(n - 1) + ")", at);
  }
  // "end" matches "end:compress", "A" matches "A@cyclic2" (the first such snapshot)
  if (at.find_first_of(":@") == std::string::npos) {
    for (int k = 0; k < n; ++k) {
      const auto& l = labels_[k];
      size_t cut = l.find_first_of(":@");
      if (cut != std::string::npos && l.substr(0, cut) == at) return k;
    }
  }
  std::vector<std::string> distinct;
  for (const auto& l : labels_)
    if (std::find(distinct.begin(), distinct.end(), l) == distinct.end()) distinct.push_back(l);
  h5_.fail("/snapshots@label",
           "a snapshot labelled \"" + at + "\" or an index (labels: " + join(distinct) + ")",
           "no such snapshot");
}

Frame Result::frame(int index) const {
  Frame f;
  f.index = index;
  const std::string g = "/snapshots/" + std::to_string(index);
  f.group = g;
  if (!h5_.exists(g))
    h5_.fail(g, "an existing snapshot (0.." + std::to_string(count() - 1) + ")", "none");
  f.label = labels_.at(static_cast<size_t>(index));
  if (h5_.has_attr(g, "stage")) f.stage = h5_.attr_string(g, "stage");
  if (h5_.has_attr(g, "time")) f.time = h5_.attr_f64(g, "time");
  if (h5_.has_attr(g, "step")) f.step = static_cast<std::int64_t>(h5_.attr_f64(g, "step"));
  if (h5_.has_attr(g, "axial_strain")) f.axial_strain = h5_.attr_f64(g, "axial_strain");
  if (h5_.has_attr(g, "q")) f.q = h5_.attr_f64(g, "q");

  auto column = [&](const std::string& grp, const std::string& name, size_t expect,
                    const std::string& as_what) {
    std::string p = g + "/" + grp + "/" + name;
    auto v = h5_.read_f64(p, "a 1-D dataset " + grp + "/" + name);
    if (expect != static_cast<size_t>(-1) && v.size() != expect)
      h5_.fail(p, std::to_string(expect) + " values (as " + as_what + ")",
               std::to_string(v.size()));
    return v;
  };
  const size_t any = static_cast<size_t>(-1);
  f.id = as<std::int64_t>(column("particles", "id", any, ""));
  const size_t np = f.id.size();
  f.x = column("particles", "x", np, "particles/id");
  f.y = column("particles", "y", np, "particles/id");
  f.r = column("particles", "r", np, "particles/id");
  f.vx = column("particles", "vx", np, "particles/id");
  f.vy = column("particles", "vy", np, "particles/id");
  f.omega = column("particles", "omega", np, "particles/id");

  f.ci = as<std::int64_t>(column("contacts", "i", any, ""));
  const size_t nc = f.ci.size();
  f.cj = as<std::int64_t>(column("contacts", "j", nc, "contacts/i"));
  f.fn = column("contacts", "fn", nc, "contacts/i");
  f.fs = column("contacts", "fs", nc, "contacts/i");
  f.cnx = column("contacts", "nx", nc, "contacts/i");
  f.cny = column("contacts", "ny", nc, "contacts/i");
  if (h5_.exists(g + "/contacts/bonded"))
    f.bonded = as<int>(column("contacts", "bonded", nc, "contacts/i"));

  auto walls = column("walls", "position", 4, "left, right, bottom, top");
  std::copy(walls.begin(), walls.end(), f.wall.begin());
  if (!(f.width() > 0) || !(f.height() > 0))
    h5_.fail(g + "/walls/position", "left < right and bottom < top",
             format_number(walls[0]) + ", " + format_number(walls[1]) + ", " +
                 format_number(walls[2]) + ", " + format_number(walls[3]));

  auto grid = [&](const std::string& grp, const std::string& name) {
    Grid out;
    std::string gp = g + "/" + grp;
    out.nx = static_cast<int>(h5_.attr_f64(gp, "nx"));
    out.ny = static_cast<int>(h5_.attr_f64(gp, "ny"));
    std::string p = gp + "/" + name;
    out.v = h5_.read_f64(p, "a 2-D float64 dataset " + grp + "/" + name);
    if (out.v.size() != static_cast<size_t>(out.nx) * static_cast<size_t>(out.ny))
      h5_.fail(p,
               "(" + std::to_string(out.ny) + ", " + std::to_string(out.nx) + ") values (as " + gp +
                   "@ny, @nx)",
               std::to_string(out.v.size()) + " values");
    return out;
  };
  if (h5_.exists(g + "/fluid")) {
    f.pressure = grid("fluid", "pressure");
    if (h5_.exists(g + "/fluid/porosity")) f.porosity = grid("fluid", "porosity");
  }
  if (h5_.exists(g + "/apr")) {
    f.apr_rate = grid("apr", "rate");
    if (h5_.exists(g + "/apr/spin")) f.apr_spin = grid("apr", "spin");
  }
  if (h5_.exists(g + "/force_chains")) {
    auto i = column("force_chains", "i", any, "");
    const size_t n = i.size();
    auto j = column("force_chains", "j", n, "force_chains/i");
    auto xi = column("force_chains", "xi", n, "force_chains/i");
    auto yi = column("force_chains", "yi", n, "force_chains/i");
    auto xj = column("force_chains", "xj", n, "force_chains/i");
    auto yj = column("force_chains", "yj", n, "force_chains/i");
    auto fn = column("force_chains", "fn", n, "force_chains/i");
    std::vector<double> bonded(n, 0.0);
    if (h5_.exists(g + "/force_chains/bonded"))
      bonded = column("force_chains", "bonded", n, "force_chains/i");
    std::vector<Chain> chains(n);
    for (size_t k = 0; k < n; ++k)
      chains[k] = Chain{xi[k], yi[k], xj[k], yj[k], fn[k], bonded[k] != 0, j[k] < 0};
    f.force_chains = std::move(chains);
  }
  if (h5_.exists(g + "/fabric")) {
    for (const char* set : {"all", "force", "bonded"}) {
      std::string sp = g + "/fabric/" + set;
      if (!h5_.exists(sp)) continue;
      Fabric fab;
      fab.counts =
          h5_.read_f64(sp + "/counts", "a 1-D dataset fabric/" + std::string(set) + "/counts");
      if (h5_.has_attr(g + "/fabric", "bins")) {
        size_t bins = static_cast<size_t>(h5_.attr_f64(g + "/fabric", "bins"));
        if (fab.counts.size() != bins)
          h5_.fail(sp + "/counts", std::to_string(bins) + " values (as fabric@bins)",
                   std::to_string(fab.counts.size()));
      }
      auto t =
          h5_.read_f64(sp + "/tensor", "a 2 x 2 dataset fabric/" + std::string(set) + "/tensor");
      if (t.size() != 4) h5_.fail(sp + "/tensor", "4 values (2 x 2)", std::to_string(t.size()));
      std::copy(t.begin(), t.end(), fab.tensor.begin());
      fab.anisotropy = h5_.read_f64(sp + "/anisotropy", "a scalar dataset").at(0);
      fab.direction = h5_.read_f64(sp + "/principal_direction", "a scalar dataset").at(0);
      f.fabric[set] = std::move(fab);
    }
  }
  return f;
}

std::optional<double> Result::summary(const std::string& key) const {
  auto it = summary_.find(key);
  if (it == summary_.end() || std::isnan(it->second)) return std::nullopt;
  return it->second;
}

std::string Result::scene_name() const {
  std::istringstream in(config_);
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("name:", 0) == 0) {
      std::string v = line.substr(5);
      v.erase(0, v.find_first_not_of(" \t\"'"));
      while (!v.empty() &&
             (v.back() == ' ' || v.back() == '"' || v.back() == '\'' || v.back() == '\r'))
        v.pop_back();
      return v;
    }
  }
  return {};
}

std::optional<double> Result::config_number(const std::string& key) const {
  std::regex re("(^|[\\s{,])" + key + ":\\s*([-+0-9.eE]+)");
  std::smatch m;
  if (std::regex_search(config_, m, re)) {
    try {
      return std::stod(m[2].str());
    } catch (...) {
      return std::nullopt;
    }
  }
  return std::nullopt;
}

double Result::thickness() const {
  auto t = config_number("thickness");
  return t && *t > 0 ? *t : 1.0;
}

bool Result::has_bond_breaks() const {
  return h5_.exists("/bond_breaks");
}

std::vector<BondBreak> Result::bond_breaks() const {
  if (!has_bond_breaks())
    h5_.fail("/bond_breaks", "a table bond_breaks (a run with the bonds effect writes it)", "none");
  auto col = [&](const char* name) {
    return h5_.read_f64(std::string("/bond_breaks/") + name,
                        std::string("a column bond_breaks/") + name);
  };
  auto i = col("id_i"), j = col("id_j"), type = col("type"), x = col("x"), y = col("y"),
       t = col("time");
  std::vector<BondBreak> out(i.size());
  for (size_t k = 0; k < i.size(); ++k) {
    if (j.size() != i.size() || type.size() != i.size() || x.size() != i.size() ||
        y.size() != i.size() || t.size() != i.size())
      h5_.fail("/bond_breaks", "columns of equal length", "unequal lengths");
    out[k] = BondBreak{static_cast<std::int64_t>(i[k]),
                       static_cast<std::int64_t>(j[k]),
                       static_cast<int>(type[k]),
                       x[k],
                       y[k],
                       t[k]};
  }
  return out;
}

std::string Result::conditions() const {
  std::vector<std::string> parts;
  auto temp = summary("temperature_K");
  if (!temp) temp = config_number("temperature");
  if (temp) parts.push_back("T = " + format_number(*temp) + " K");
  auto smh = summary("saturation_mh_target");
  if (!smh) smh = summary("saturation_mh_achieved");
  if (smh) parts.push_back("S_MH = " + format_number(*smh * 100.0) + " %");
  if (auto sc = summary("confining_stress")) parts.push_back("sigma'_c = " + format_stress(*sc));
  if (auto qc = summary("q_cyc")) parts.push_back("q_cyc = " + format_stress(*qc));
  std::string s;
  for (size_t k = 0; k < parts.size(); ++k) s += (k ? ",  " : "") + parts[k];
  return s;
}

std::string Result::moment_text(const Frame& f) {
  std::string s = (f.label.size() <= 2 || f.label.find('@') == 1 ? "moment " : "") + f.label;
  return s + " (" + moment_details(f) + ")";
}

std::string Result::moment_details(const Frame& f) {
  std::vector<std::string> parts;
  parts.push_back("t = " + format_number(f.time) + " s");
  if (!std::isnan(f.axial_strain))
    parts.push_back("eps_a = " + format_number(f.axial_strain * 100.0) + " %");
  if (!std::isnan(f.q)) parts.push_back("q = " + format_stress(f.q));
  std::string s;
  for (size_t k = 0; k < parts.size(); ++k) s += (k ? ", " : "") + parts[k];
  return s;
}

} // namespace mhdem::render
