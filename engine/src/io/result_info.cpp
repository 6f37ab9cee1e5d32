// describe_result: the text `mhdem info OUT.h5` prints. The file is validated through the reader
// (same ConfigErrors for missing / non-HDF5 / non-mhdem files); the summary itself reads only
// attributes and dataset sizes, never the per-particle arrays.

#include "io/result_info.hpp"
#include "io/hdf5_error.hpp"

#include <H5Cpp.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "io/hdf5_reader.hpp"
#include "mhdem/errors.hpp"

namespace mhdem::io {
namespace {

// 10 significant digits: readable, and exact for the round numbers a scene is made of. (The file
// holds the exact values; this is a summary.)
std::string number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.10g", v);
  return buf;
}

// Concatenation by append: avoids GCC 12's false -Wrestrict on `"[" + s + "]"` at -O3 (PR 105329).
template <class... Parts> std::string cat(const Parts&... parts) {
  std::string out;
  (out.append(parts), ...);
  return out;
}

std::string text_or_dash(const std::string& s) {
  return s.empty() ? "-" : s;
}

// The value of the first top-level `name:` line of the resolved YAML, or "" if there is none.
std::string scene_name(const std::string& config) {
  std::istringstream in(config);
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("name:", 0) != 0) continue;
    std::string v = line.substr(5);
    const auto first = v.find_first_not_of(" \t");
    if (first == std::string::npos) return "";
    v = v.substr(first);
    if (v[0] == '"' || v[0] == '\'') {
      const auto close = v.find(v[0], 1);
      return v.substr(1, close == std::string::npos ? std::string::npos : close - 1);
    }
    if (const auto comment = v.find(" #"); comment != std::string::npos) v.resize(comment);
    while (!v.empty() && (v.back() == ' ' || v.back() == '\t' || v.back() == '\r')) v.pop_back();
    return v;
  }
  return "";
}

// Rows of cells, printed with every column padded to its widest cell.
class Table {
public:
  void add(std::vector<std::string> row) { rows_.push_back(std::move(row)); }
  void print(std::ostream& out, const std::string& indent, std::size_t gap = 2) const {
    std::vector<std::size_t> width;
    for (const auto& row : rows_) {
      width.resize(std::max(width.size(), row.size()), 0);
      for (std::size_t c = 0; c < row.size(); ++c) width[c] = std::max(width[c], row[c].size());
    }
    for (const auto& row : rows_) {
      std::string line = indent;
      for (std::size_t c = 0; c < row.size(); ++c) {
        line += row[c];
        if (c + 1 < row.size()) line += std::string(width[c] - row[c].size() + gap, ' ');
      }
      while (!line.empty() && line.back() == ' ') line.pop_back();
      out << line << '\n';
    }
  }

private:
  std::vector<std::vector<std::string>> rows_;
};

// Direct reads for what the reader API does not expose; errors name the file and HDF5 path.
class Info {
public:
  explicit Info(std::string path)
      : path_(std::move(path)) {
    H5::Exception::dontPrint();
    try {
      file_.openFile(path_, H5F_ACC_RDONLY);
    } catch (const H5::Exception& e) {
      fail_hdf5("/", e);
    }
  }

  [[noreturn]] void fail(const std::string& where, const std::string& expected,
                         const std::string& got) const {
    throw ConfigError(path_ + ": " + where + ": expected " + expected + ", got " + got);
  }
  [[noreturn]] void fail_hdf5(const std::string& where, const H5::Exception& e) const {
    H5Eclear2(H5E_DEFAULT);
    throw ConfigError(path_ + ": " + where +
                      ": cannot read: " + hdf5_error_detail(e.getDetailMsg()));
  }

  bool has(const std::string& where) const {
    try {
      return file_.nameExists(where);
    } catch (const H5::Exception& e) {
      fail_hdf5(where, e);
    }
  }

  H5::Group group(const std::string& where) const {
    try {
      if (!file_.nameExists(where)) fail(where, "a group", "none");
      return file_.openGroup(where);
    } catch (const H5::Exception& e) {
      fail_hdf5(where, e);
    }
  }

  H5::Attribute attribute(const H5::H5Object& obj, const std::string& where,
                          const std::string& name) const {
    try {
      if (!obj.attrExists(name)) fail(where + "@" + name, "an attribute", "none");
      return obj.openAttribute(name);
    } catch (const H5::Exception& e) {
      fail_hdf5(where + "@" + name, e);
    }
  }

  std::string text(const H5::H5Object& obj, const std::string& where,
                   const std::string& name) const {
    try {
      H5::Attribute a = attribute(obj, where, name);
      if (a.getTypeClass() != H5T_STRING) fail(where + "@" + name, "a string", "another type");
      std::string v;
      a.read(a.getStrType(), v);
      return v;
    } catch (const H5::Exception& e) {
      fail_hdf5(where + "@" + name, e);
    }
  }

  // A numeric attribute, printed without loss ("?" if it is not numeric).
  std::string value(const H5::H5Object& obj, const std::string& where,
                    const std::string& name) const {
    try {
      H5::Attribute a = attribute(obj, where, name);
      if (a.getTypeClass() == H5T_STRING) return text(obj, where, name);
      if (a.getSpace().getSimpleExtentNpoints() != 1) return "?";
      if (a.getTypeClass() == H5T_INTEGER) {
        if (a.getIntType().getSign() == H5T_SGN_NONE) {
          std::uint64_t v = 0;
          a.read(H5::PredType::NATIVE_UINT64, &v);
          return std::to_string(v);
        }
        std::int64_t v = 0;
        a.read(H5::PredType::NATIVE_INT64, &v);
        return std::to_string(v);
      }
      if (a.getTypeClass() == H5T_FLOAT) {
        double v = 0.0;
        a.read(H5::PredType::NATIVE_DOUBLE, &v);
        return number(v);
      }
      return "?";
    } catch (const H5::Exception& e) {
      fail_hdf5(where + "@" + name, e);
    }
  }

  H5::DataSet dataset(const std::string& where) const {
    try {
      if (!file_.nameExists(where)) fail(where, "a dataset", "none");
      if (file_.childObjType(where) != H5O_TYPE_DATASET) fail(where, "a dataset", "a group");
      return file_.openDataSet(where);
    } catch (const H5::Exception& e) {
      fail_hdf5(where, e);
    }
  }

  hsize_t length(const std::string& where) const {
    try {
      const H5::DataSpace space = dataset(where).getSpace();
      return static_cast<hsize_t>(space.getSimpleExtentNpoints());
    } catch (const H5::Exception& e) {
      fail_hdf5(where, e);
    }
  }

  double element(const std::string& where, hsize_t index) const {
    try {
      const H5::DataSet ds = dataset(where);
      H5::DataSpace file_space = ds.getSpace();
      const hsize_t one = 1;
      file_space.selectHyperslab(H5S_SELECT_SET, &one, &index);
      const H5::DataSpace mem_space(1, &one);
      double v = 0.0;
      ds.read(&v, H5::PredType::NATIVE_DOUBLE, mem_space, file_space);
      return v;
    } catch (const H5::Exception& e) {
      fail_hdf5(where, e);
    }
  }

  // Link names (H5Lget_name_by_idx) or attribute names (H5Aget_name_by_idx) of a group, in
  // creation order when tracked (mhdem tracks it), else by name.
  using NameByIndex = ssize_t (*)(hid_t, const char*, H5_index_t, H5_iter_order_t, hsize_t, char*,
                                  size_t, hid_t);
  std::vector<std::string> names(const H5::Group& g, const std::string& where, hsize_t count,
                                 NameByIndex get) const {
    for (H5_index_t index : {H5_INDEX_CRT_ORDER, H5_INDEX_NAME}) {
      std::vector<std::string> out;
      for (hsize_t k = 0; k < count; ++k) {
        const ssize_t len = get(g.getId(), ".", index, H5_ITER_INC, k, nullptr, 0, H5P_DEFAULT);
        if (len < 0) break;
        std::string name(static_cast<std::size_t>(len) + 1, '\0');
        get(g.getId(), ".", index, H5_ITER_INC, k, name.data(), name.size(), H5P_DEFAULT);
        name.resize(static_cast<std::size_t>(len));
        out.push_back(std::move(name));
      }
      H5Eclear2(H5E_DEFAULT);
      if (out.size() == count) return out;
    }
    fail(where, "a listable group", "an HDF5 error");
  }

  const H5::H5File& file() const { return file_; }

private:
  std::string path_;
  H5::H5File file_;
};

} // namespace

std::string describe_result(const std::string& path) {
  // The reader validates the file (exists, HDF5, mhdem-result, format version, /snapshots@count).
  const int snapshots = snapshot_count(path);
  const std::string config = read_config_text(path);
  const Info f(path);
  std::ostringstream out;

  out << path << ": mhdem result, format version " << f.value(f.file(), "/", "format_version")
      << '\n';
  {
    const H5::Group g = f.group("/provenance");
    const std::string w = "/provenance";
    Table t;
    const std::string name = scene_name(config);
    if (!name.empty()) t.add({"name:", name});
    t.add({"code version:", text_or_dash(f.text(g, w, "code_version"))});
    t.add({"seed:", f.value(g, w, "seed")});
    t.add({"threads:", f.value(g, w, "threads")});
    t.add({"start time:", text_or_dash(f.text(g, w, "start_time"))});
    t.add({"host:", text_or_dash(f.text(g, w, "host"))});
    t.add({"scene file:", text_or_dash(f.text(g, w, "scene_file"))});
    t.add({"command line:", text_or_dash(f.text(g, w, "command_line"))});
    t.print(out, "", 1);
  }
  std::vector<std::string> channels;
  {
    const H5::Group g = f.group("/series");
    channels = f.names(g, "/series", g.getNumObjs(), H5Lget_name_by_idx);
    Table t;
    std::vector<hsize_t> lengths;
    for (const std::string& ch : channels) {
      const std::string w = "/series/" + ch;
      const H5::DataSet ds = f.dataset(w);
      const hsize_t n = f.length(w);
      lengths.push_back(n);
      t.add({ch, cat("[", f.text(ds, w, "unit"), "]"), cat(std::to_string(n), " rows"),
             cat("first ", n > 0 ? number(f.element(w, 0)) : std::string("-")),
             cat("last ", n > 0 ? number(f.element(w, n - 1)) : std::string("-")),
             ds.attrExists("description") ? f.text(ds, w, "description") : std::string()});
    }
    out << "\nseries: " << channels.size() << (channels.size() == 1 ? " channel" : " channels");
    if (!lengths.empty()) {
      const bool same = std::all_of(lengths.begin(), lengths.end(),
                                    [&](hsize_t n) { return n == lengths.front(); });
      if (same)
        out << ", " << lengths.front() << " rows";
      else
        out << " (of different lengths)";
    }
    out << '\n';
    t.print(out, "  ");
  }
  // Recorder groups per snapshot (outputs.record), counted for the recorders summary.
  int with_chains = 0, with_fabric = 0, with_apr = 0;
  std::vector<std::string> moments;
  {
    out << "\nsnapshots: " << snapshots << '\n';
    Table t;
    for (int k = 0; k < snapshots; ++k) {
      const std::string w = "/snapshots/" + std::to_string(k);
      const H5::Group g = f.group(w);
      std::vector<std::string> row = {std::to_string(k),
                                      "label " + text_or_dash(f.text(g, w, "label")),
                                      "stage " + text_or_dash(f.text(g, w, "stage")),
                                      "time " + f.value(g, w, "time") + " s",
                                      "step " + f.value(g, w, "step"),
                                      std::to_string(f.length(w + "/particles/id")) + " particles",
                                      std::to_string(f.length(w + "/contacts/i")) + " contacts"};
      // Older files have no bonds group; runs without gridded fluid have no fluid group.
      if (f.has(w + "/bonds")) row.push_back(std::to_string(f.length(w + "/bonds/i")) + " bonds");
      if (f.has(w + "/fluid")) {
        const std::string fw = w + "/fluid";
        const H5::Group fg = f.group(fw);
        row.push_back(cat("fluid ", f.value(fg, fw, "nx"), " x ", f.value(fg, fw, "ny"), " cells"));
      }
      if (f.has(w + "/force_chains")) {
        ++with_chains;
        row.push_back(std::to_string(f.length(w + "/force_chains/i")) + " force chains");
      }
      if (f.has(w + "/fabric")) {
        ++with_fabric;
        const H5::Group fg = f.group(w + "/fabric");
        row.push_back(cat("fabric ", f.value(fg, w + "/fabric", "bins"), " bins"));
      }
      if (f.has(w + "/apr")) {
        ++with_apr;
        const std::string aw = w + "/apr";
        const H5::Group ag = f.group(aw);
        row.push_back(cat("apr ", f.value(ag, aw, "nx"), " x ", f.value(ag, aw, "ny"), " cells"));
      }
      const std::string label = f.text(g, w, "label");
      const std::string head = label.substr(0, label.find('@'));
      if (head == "O" || head == "A" || head == "B" || head == "C" || head == "D" ||
          label.rfind("strain:", 0) == 0 || label.rfind("time:", 0) == 0)
        moments.push_back(label);
      t.add(std::move(row));
    }
    t.print(out, "  ");
  }
  {
    // Which recorders (outputs.record) the file holds: their series channels and snapshot groups.
    const auto has_channel = [&](const char* name) {
      return std::find(channels.begin(), channels.end(), name) != channels.end();
    };
    std::vector<std::string> found;
    const auto snaps = [](int n) {
      return cat(std::to_string(n), n == 1 ? " snapshot" : " snapshots");
    };
    if (with_chains > 0) found.push_back(cat("force_chains (", snaps(with_chains), ")"));
    if (with_fabric > 0 || has_channel("fabric_anisotropy"))
      found.push_back(cat("fabric (", snaps(with_fabric),
                          has_channel("fabric_anisotropy") ? ", series fabric_*)" : ")"));
    if (with_apr > 0) found.push_back(cat("apr (", snaps(with_apr), ")"));
    if (has_channel("bond_normal_strain_rate"))
      found.push_back("bond_rates (series bond_*_strain_rate)");
    if (has_channel("saturation_mh")) found.push_back("saturation (series saturation_mh, bonds*)");
    if (has_channel("energy_dashpot_normal")) found.push_back("energy (series energy_*, *_work)");
    out << "\nrecorders: " << (found.empty() ? std::string("none") : std::string());
    for (std::size_t k = 0; k < found.size(); ++k) out << (k ? ", " : "") << found[k];
    out << '\n';
    if (!moments.empty()) {
      out << "named snapshots:";
      for (const std::string& m : moments) out << ' ' << m;
      out << '\n';
    }
  }
  {
    const std::vector<std::string> tables = table_names(path);
    out << "\ntables: " << tables.size() << '\n';
    for (const std::string& name : tables) {
      const std::string w = cat("/", name);
      const H5::Group g = f.group(w);
      if (!g.attrExists("columns") || !g.attrExists("rows")) {
        out << "  " << name << ": incomplete (no @columns or @rows)\n";
        continue;
      }
      const std::string rows = f.value(g, w, "rows");
      std::vector<std::string> columns;
      std::istringstream list(f.text(g, w, "columns"));
      for (std::string c; std::getline(list, c, ',');) columns.push_back(c);
      out << "  " << name << ": " << rows << (rows == "1" ? " row, " : " rows, ") << columns.size()
          << (columns.size() == 1 ? " column" : " columns") << '\n';
      Table t;
      for (const std::string& c : columns) {
        const std::string cw = cat(w, "/", c);
        const H5::DataSet ds = f.dataset(cw);
        t.add({c, cat("[", f.text(ds, cw, "unit"), "]"),
               ds.attrExists("description") ? f.text(ds, cw, "description") : std::string()});
      }
      t.print(out, "    ");
    }
  }
  {
    const H5::Group g = f.group("/summary");
    const auto count = static_cast<hsize_t>(g.getNumAttrs());
    const std::vector<std::string> keys = f.names(g, "/summary", count, H5Aget_name_by_idx);
    out << "\nsummary: " << keys.size() << (keys.size() == 1 ? " value" : " values") << '\n';
    Table t;
    for (const std::string& key : keys) t.add({key, f.value(g, "/summary", key)});
    t.print(out, "  ");
  }
  return out.str();
}

} // namespace mhdem::io
