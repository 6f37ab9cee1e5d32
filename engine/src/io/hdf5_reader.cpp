// Reading mhdem result files (docs/output-schema.md) with the HDF5 C++ API. Every problem is a
// one-line ConfigError "FILE: /hdf5/path: expected ..., got ..."; HDF5's own error stack is never
// printed.

#include "io/hdf5_reader.hpp"
#include "io/hdf5_error.hpp"
#include "io/hdf5_writer.hpp" // kReservedTopLevelNames

#include <H5Cpp.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <filesystem>
#include <limits>
#include <string>
#include <system_error>
#include <type_traits>
#include <utility>
#include <vector>

#include "mhdem/errors.hpp"

namespace mhdem::io {
namespace {

constexpr int kFormatVersion = 1;

std::string hdf5_detail(const H5::Exception& e) {
  return hdf5_error_detail(e.getDetailMsg());
}

std::string type_class_name(H5T_class_t c) {
  switch (c) {
  case H5T_INTEGER:
    return "an integer";
  case H5T_FLOAT:
    return "a floating-point";
  case H5T_STRING:
    return "a string";
  default:
    return "a non-numeric";
  }
}

std::string join(const std::vector<std::string>& items) {
  std::string out;
  for (const std::string& s : items) out += (out.empty() ? "" : ", ") + s;
  return out;
}

// Concatenation by append: avoids GCC 12's false -Wrestrict on `"literal" + s` at -O3 (PR 105329).
template <class... Parts> std::string cat(const Parts&... parts) {
  std::string out;
  (out.append(parts), ...);
  return out;
}

bool is_reserved(const std::string& name) {
  return std::find(kReservedTopLevelNames.begin(), kReservedTopLevelNames.end(), name) !=
         kReservedTopLevelNames.end();
}

// What a missing table or summary key would have come from, for the error message; "" if unknown.
std::string known_writer(const std::string& name) {
  if (name == "cycles") return "a run with a cyclic stage writes it";
  if (name == "q_f" || name == "q_f_strain") return "a run with a monotonic stage writes it";
  if (name == "bond_breaks" || name == "bond_count" || name == "bond_width_ratio" ||
      name == "bond_mean_width" || name == "bond_mean_thickness" ||
      name == "saturation_mh_target" || name == "saturation_mh_achieved" ||
      name == "bond_width_ratio_clamped")
    return "a run whose scene declares the bonds effect writes it";
  return "";
}

// "(a run with a cyclic stage writes it)" or "(the file has a, b)" or "(the file has none)".
std::string missing_hint(const std::string& name, const std::vector<std::string>& present) {
  std::string hint = known_writer(name);
  if (hint.empty())
    hint = present.empty() ? std::string("the file has none") : cat("the file has ", join(present));
  return cat("(", hint, ")");
}

std::vector<std::string> split_commas(const std::string& text) {
  std::vector<std::string> out;
  if (text.empty()) return out;
  std::size_t begin = 0;
  while (true) {
    const std::size_t comma = text.find(',', begin);
    out.push_back(
        text.substr(begin, comma == std::string::npos ? std::string::npos : comma - begin));
    if (comma == std::string::npos) return out;
    begin = comma + 1;
  }
}

template <class T> const H5::PredType& memory_type() {
  if constexpr (std::is_same_v<T, double>)
    return H5::PredType::NATIVE_DOUBLE;
  else if constexpr (std::is_same_v<T, std::int64_t>)
    return H5::PredType::NATIVE_INT64;
  else
    return H5::PredType::NATIVE_INT8;
}

// An open, validated result file. Every method names the file and the HDF5 path in its errors.
class ResultFile {
public:
  explicit ResultFile(std::string path)
      : path_(std::move(path)) {
    H5::Exception::dontPrint();
    namespace fs = std::filesystem;
    std::error_code ec;
    const fs::file_status st = fs::status(path_, ec);
    if (!fs::exists(st))
      throw ConfigError(path_ + ": expected an existing mhdem result file, got no such file");
    if (fs::is_directory(st))
      throw ConfigError(path_ + ": expected an mhdem result file, got a folder");
    const htri_t is_hdf5 = H5Fis_hdf5(path_.c_str());
    if (is_hdf5 == 0)
      throw ConfigError(path_ +
                        ": expected an HDF5 file (an mhdem result), got a file that is not HDF5");
    try {
      if (is_hdf5 < 0) throw H5::FileIException("H5Fis_hdf5", "cannot read the file");
      file_.openFile(path_, H5F_ACC_RDONLY);
    } catch (const H5::Exception& e) {
      throw ConfigError(path_ + ": cannot open the file: " + hdf5_detail(e));
    }
    const std::string mhdem = "\"mhdem-result\" (an mhdem result file)";
    const std::string format = string_attribute(file_, "/", "format", mhdem);
    if (format != "mhdem-result") fail("/@format", mhdem, "\"" + format + "\"");
    const std::int64_t version = int_attribute(file_, "/", "format_version");
    if (version != kFormatVersion)
      fail("/@format_version", std::to_string(kFormatVersion),
           std::to_string(version) + " (written by a different mhdem version)");
  }

  const std::string& path() const { return path_; }

  [[noreturn]] void fail(const std::string& where, const std::string& expected,
                         const std::string& got) const {
    throw ConfigError(path_ + ": " + where + ": expected " + expected + ", got " + got);
  }
  [[noreturn]] void hdf5_failure(const std::string& where, const H5::Exception& e) const {
    throw ConfigError(path_ + ": " + where + ": cannot read: " + hdf5_detail(e));
  }

  bool has(const std::string& where) const {
    try {
      // Check component by component: H5Lexists fails on a missing intermediate group.
      std::string prefix;
      for (std::size_t at = 1; at <= where.size(); ++at) {
        if (at == where.size() || where[at] == '/') {
          prefix = where.substr(0, at);
          if (!file_.nameExists(prefix)) return false;
        }
      }
      return true;
    } catch (const H5::Exception& e) {
      hdf5_failure(where, e);
    }
  }

  H5::Group group(const std::string& where, const std::string& expected = "a group") const {
    if (!has(where)) fail(where, expected, "none");
    try {
      if (file_.childObjType(where) != H5O_TYPE_GROUP) fail(where, expected, "another object");
      return file_.openGroup(where);
    } catch (const H5::Exception& e) {
      hdf5_failure(where, e);
    }
  }

  H5::DataSet dataset(const std::string& where) const {
    if (!has(where)) fail(where, "a dataset", "none");
    try {
      if (file_.childObjType(where) != H5O_TYPE_DATASET) fail(where, "a dataset", "a group");
      return file_.openDataSet(where);
    } catch (const H5::Exception& e) {
      hdf5_failure(where, e);
    }
  }

  H5::Attribute attribute(const H5::H5Object& object, const std::string& where,
                          const std::string& name, H5T_class_t type_class,
                          const std::string& expected) const {
    const std::string at = where == "/" ? "/@" + name : where + "@" + name;
    try {
      if (!object.attrExists(name)) fail(at, expected, "none");
      H5::Attribute attr = object.openAttribute(name);
      if (attr.getTypeClass() != type_class)
        fail(at, expected, type_class_name(attr.getTypeClass()) + " attribute");
      if (attr.getSpace().getSimpleExtentNpoints() != 1)
        fail(at, expected, std::to_string(attr.getSpace().getSimpleExtentNpoints()) + " values");
      return attr;
    } catch (const H5::Exception& e) {
      hdf5_failure(at, e);
    }
  }

  std::string string_attribute(const H5::H5Object& object, const std::string& where,
                               const std::string& name,
                               const std::string& expected = "a string attribute") const {
    try {
      H5::Attribute attr = attribute(object, where, name, H5T_STRING, expected);
      std::string value;
      attr.read(attr.getStrType(), value);
      return value;
    } catch (const H5::Exception& e) {
      hdf5_failure(where + "@" + name, e);
    }
  }

  std::int64_t int_attribute(const H5::H5Object& object, const std::string& where,
                             const std::string& name) const {
    try {
      H5::Attribute attr = attribute(object, where, name, H5T_INTEGER, "an integer attribute");
      std::int64_t value = 0;
      attr.read(H5::PredType::NATIVE_INT64, &value);
      return value;
    } catch (const H5::Exception& e) {
      hdf5_failure(where + "@" + name, e);
    }
  }

  double double_attribute(const H5::H5Object& object, const std::string& where,
                          const std::string& name) const {
    try {
      H5::Attribute attr = attribute(object, where, name, H5T_FLOAT, "a float64 attribute");
      double value = 0.0;
      attr.read(H5::PredType::NATIVE_DOUBLE, &value);
      return value;
    } catch (const H5::Exception& e) {
      hdf5_failure(where + "@" + name, e);
    }
  }

  // A 1-D numeric dataset. T is double (float64 datasets), std::int64_t or std::int8_t (integer
  // datasets).
  template <class T> std::vector<T> array(const std::string& where) const {
    static_assert(std::is_same_v<T, double> || std::is_same_v<T, std::int64_t> ||
                  std::is_same_v<T, std::int8_t>);
    constexpr bool is_double = std::is_same_v<T, double>;
    const std::string expected = is_double                         ? "a 1-D float64 dataset"
                                 : std::is_same_v<T, std::int64_t> ? "a 1-D int64 dataset"
                                                                   : "a 1-D int8 dataset";
    H5::DataSet ds = dataset(where);
    try {
      const H5T_class_t c = ds.getTypeClass();
      if (c != (is_double ? H5T_FLOAT : H5T_INTEGER))
        fail(where, expected, type_class_name(c) + " dataset");
      const H5::DataSpace space = ds.getSpace();
      if (space.getSimpleExtentNdims() != 1)
        fail(where, expected, std::to_string(space.getSimpleExtentNdims()) + " dimensions");
      hsize_t n = 0;
      space.getSimpleExtentDims(&n);
      std::vector<T> values(n);
      if (n > 0) ds.read(values.data(), memory_type<T>());
      return values;
    } catch (const H5::Exception& e) {
      hdf5_failure(where, e);
    }
  }

  // A scalar float64 dataset.
  double scalar(const std::string& where) const {
    const std::string expected = "a scalar float64 dataset";
    H5::DataSet ds = dataset(where);
    try {
      const H5T_class_t c = ds.getTypeClass();
      if (c != H5T_FLOAT) fail(where, expected, type_class_name(c) + " dataset");
      const H5::DataSpace space = ds.getSpace();
      if (space.getSimpleExtentNpoints() != 1)
        fail(where, expected, std::to_string(space.getSimpleExtentNpoints()) + " values");
      double v = 0.0;
      ds.read(&v, H5::PredType::NATIVE_DOUBLE);
      return v;
    } catch (const H5::Exception& e) {
      hdf5_failure(where, e);
    }
  }

  // A 2-D float64 dataset of shape (ny, nx), returned row-major (x index fastest).
  std::vector<double> grid(const std::string& where, hsize_t ny, hsize_t nx,
                           const std::string& reference) const {
    const std::string expected = cat("a 2-D float64 dataset of shape (", std::to_string(ny), ", ",
                                     std::to_string(nx), ") (as ", reference, ")");
    H5::DataSet ds = dataset(where);
    try {
      const H5T_class_t c = ds.getTypeClass();
      if (c != H5T_FLOAT) fail(where, expected, type_class_name(c) + " dataset");
      const H5::DataSpace space = ds.getSpace();
      if (space.getSimpleExtentNdims() != 2)
        fail(where, expected, std::to_string(space.getSimpleExtentNdims()) + " dimensions");
      std::array<hsize_t, 2> dims{};
      space.getSimpleExtentDims(dims.data());
      if (dims[0] != ny || dims[1] != nx)
        fail(where, expected,
             cat("shape (", std::to_string(dims[0]), ", ", std::to_string(dims[1]), ")"));
      std::vector<double> values(ny * nx);
      if (!values.empty()) ds.read(values.data(), H5::PredType::NATIVE_DOUBLE);
      return values;
    } catch (const H5::Exception& e) {
      hdf5_failure(where, e);
    }
  }

  // Names of the members of a group, in creation order when the file tracks it (mhdem does).
  std::vector<std::string> members(const std::string& where) const {
    const H5::Group g = group(where);
    H5G_info_t info;
    if (H5Gget_info(g.getId(), &info) < 0)
      hdf5_failure(where, H5::GroupIException("H5Gget_info", ""));
    return names_by_index(g.getId(), where, info.nlinks, H5Lget_name_by_idx);
  }

  // Names of the attributes of an object, in creation order when tracked (mhdem's /summary does).
  std::vector<std::string> attribute_names(const H5::H5Object& object,
                                           const std::string& where) const {
    int count = 0;
    try {
      count = object.getNumAttrs();
    } catch (const H5::Exception& e) {
      hdf5_failure(where, e);
    }
    return names_by_index(object.getId(), where, static_cast<hsize_t>(count), H5Aget_name_by_idx);
  }

  int snapshot_count() const {
    const H5::Group g = group("/snapshots");
    const std::int64_t count = int_attribute(g, "/snapshots", "count");
    if (count < 0 || count > 1000000000)
      fail("/snapshots@count", "a snapshot count >= 0", std::to_string(count));
    return static_cast<int>(count);
  }

  // The HDF5 path of snapshot `index` (-1 = the last one), checked to exist.
  std::string snapshot_path(int index) const {
    const int count = snapshot_count();
    const std::string range = count == 0 ? "none written" : "0.." + std::to_string(count - 1);
    if (index == -1) {
      if (count == 0) fail("/snapshots", "at least one snapshot (for index -1 = last)", "none");
      index = count - 1;
    }
    const std::string where = "/snapshots/" + std::to_string(index);
    if (index < -1)
      fail(where, "an existing snapshot (" + range + ") or -1 for the last", std::to_string(index));
    if (index >= count) fail(where, "an existing snapshot (" + range + ")", std::to_string(index));
    if (!has(where))
      fail(where, "an existing snapshot group (/snapshots@count = " + std::to_string(count) + ")",
           "none");
    return where;
  }

  const H5::H5File& file() const { return file_; }

private:
  // Link names (H5Lget_name_by_idx) or attribute names (H5Aget_name_by_idx) of an object.
  using NameByIndex = ssize_t (*)(hid_t, const char*, H5_index_t, H5_iter_order_t, hsize_t, char*,
                                  size_t, hid_t);
  std::vector<std::string> names_by_index(hid_t id, const std::string& where, hsize_t count,
                                          NameByIndex get) const {
    for (H5_index_t index : {H5_INDEX_CRT_ORDER, H5_INDEX_NAME}) {
      std::vector<std::string> names;
      for (hsize_t k = 0; k < count; ++k) {
        const ssize_t len = get(id, ".", index, H5_ITER_INC, k, nullptr, 0, H5P_DEFAULT);
        if (len < 0) break;
        std::string name(static_cast<std::size_t>(len) + 1, '\0');
        get(id, ".", index, H5_ITER_INC, k, name.data(), name.size(), H5P_DEFAULT);
        name.resize(static_cast<std::size_t>(len));
        names.push_back(std::move(name));
      }
      if (names.size() == count) {
        H5Eclear2(H5E_DEFAULT);
        return names;
      }
    }
    hdf5_failure(where, H5::GroupIException("H5Lget_name_by_idx", "cannot list the group"));
  }

  std::string path_;
  H5::H5File file_;
};

// Top-level groups other than the schema's own, by name.
std::vector<std::string> tables_of(const ResultFile& f) {
  std::vector<std::string> tables;
  for (const std::string& name : f.members("/")) {
    if (is_reserved(name)) continue;
    try {
      if (f.file().childObjType(name) == H5O_TYPE_GROUP) tables.push_back(name);
    } catch (const H5::Exception& e) {
      f.hdf5_failure(cat("/", name), e);
    }
  }
  std::sort(tables.begin(), tables.end());
  return tables;
}

template <class T>
void expect_length(const ResultFile& f, const std::string& where, const std::vector<T>& v,
                   std::size_t n, const std::string& reference) {
  if (v.size() != n)
    f.fail(where, std::to_string(n) + " values (as " + reference + ")", std::to_string(v.size()));
}

std::array<double, kWallCount> read_walls(const ResultFile& f, const std::string& where) {
  const std::vector<double> v = f.array<double>(where);
  if (v.size() != kWallCount)
    f.fail(where, std::to_string(kWallCount) + " values (left, right, bottom, top)",
           std::to_string(v.size()));
  std::array<double, kWallCount> out{};
  for (int k = 0; k < kWallCount; ++k) out[k] = v[k];
  return out;
}

} // namespace

int snapshot_count(const std::string& path) {
  return ResultFile(path).snapshot_count();
}

Snapshot read_snapshot(const std::string& path, int index) {
  const ResultFile f(path);
  const std::string where = f.snapshot_path(index);
  const H5::Group g = f.group(where);
  Snapshot s;
  s.label = f.string_attribute(g, where, "label");
  s.stage = f.string_attribute(g, where, "stage");
  s.time = f.double_attribute(g, where, "time");
  s.step = f.int_attribute(g, where, "step");

  const std::string pw = where + "/particles/";
  ParticleSnapshot& p = s.particles;
  p.id = f.array<std::int64_t>(pw + "id");
  const std::size_t np = p.id.size();
  const std::string pid = pw + "id";
  for (auto [name, v] : {std::pair{"x", &p.x},
                         {"y", &p.y},
                         {"r", &p.r},
                         {"vx", &p.vx},
                         {"vy", &p.vy},
                         {"omega", &p.omega},
                         {"fx", &p.fx},
                         {"fy", &p.fy},
                         {"torque", &p.torque}}) {
    *v = f.array<double>(pw + name);
    expect_length(f, pw + name, *v, np, pid);
  }

  const std::string cw = where + "/contacts/";
  ContactSnapshot& c = s.contacts;
  c.i = f.array<std::int64_t>(cw + "i");
  const std::size_t nc = c.i.size();
  const std::string ci = cw + "i";
  c.j = f.array<std::int64_t>(cw + "j");
  expect_length(f, cw + "j", c.j, nc, ci);
  for (auto [name, v] : {std::pair{"fn", &c.fn},
                         {"fs", &c.fs},
                         {"moment", &c.moment},
                         {"overlap", &c.overlap},
                         {"nx", &c.nx},
                         {"ny", &c.ny}}) {
    *v = f.array<double>(cw + name);
    expect_length(f, cw + name, *v, nc, ci);
  }

  // Written since the bonds/pore-fluid extension of the schema; absent in older files, whose
  // snapshots read with no bonded flags, no bonds and no fluid grid.
  if (f.has(cw + "bonded")) {
    c.bonded = f.array<std::int8_t>(cw + "bonded");
    expect_length(f, cw + "bonded", c.bonded, nc, ci);
  }

  if (f.has(where + "/bonds")) {
    const std::string bw = where + "/bonds/";
    f.group(where + "/bonds"); // a group, not some other object
    BondSnapshot& b = s.bonds;
    b.i = f.array<std::int64_t>(bw + "i");
    const std::size_t nb = b.i.size();
    const std::string bi = bw + "i";
    b.j = f.array<std::int64_t>(bw + "j");
    expect_length(f, bw + "j", b.j, nb, bi);
    for (auto [name, v] : {std::pair{"fn", &b.fn},
                           {"fs", &b.fs},
                           {"moment", &b.moment},
                           {"width", &b.width},
                           {"thickness", &b.thickness},
                           {"normal_strain_rate", &b.normal_strain_rate},
                           {"shear_strain_rate", &b.shear_strain_rate}}) {
      *v = f.array<double>(bw + name);
      expect_length(f, bw + name, *v, nb, bi);
    }
  }

  if (f.has(where + "/fluid")) {
    const std::string fw = where + "/fluid";
    const H5::Group fg = f.group(fw);
    FluidSnapshot& fl = s.fluid;
    const std::int64_t nx = f.int_attribute(fg, fw, "nx");
    const std::int64_t ny = f.int_attribute(fg, fw, "ny");
    constexpr std::int64_t kMaxSide = std::numeric_limits<int>::max();
    constexpr std::int64_t kMaxCells = std::int64_t{1} << 40;
    for (const auto& [name, n] : {std::pair{"@nx", nx}, {"@ny", ny}})
      if (n < 1 || n > kMaxSide)
        f.fail(fw + name, "a cell count >= 1 (a grid with cells)", std::to_string(n));
    if (nx * ny > kMaxCells)
      f.fail(fw, "at most 2^40 cells", cat(std::to_string(nx), " x ", std::to_string(ny)));
    fl.nx = static_cast<int>(nx);
    fl.ny = static_cast<int>(ny);
    const std::string reference = fw + "@ny, @nx";
    const auto rows = static_cast<hsize_t>(ny), columns = static_cast<hsize_t>(nx);
    fl.pressure = f.grid(fw + "/pressure", rows, columns, reference);
    fl.porosity = f.grid(fw + "/porosity", rows, columns, reference);
  }

  // Recorder groups (outputs.record) and the strain/q attributes, when present.
  if (g.attrExists("axial_strain")) s.axial_strain = f.double_attribute(g, where, "axial_strain");
  if (g.attrExists("q")) s.q = f.double_attribute(g, where, "q");
  if (f.has(where + "/force_chains")) {
    const std::string fw = where + "/force_chains/";
    f.group(where + "/force_chains");
    ForceChainSnapshot& fc = s.force_chains.emplace();
    fc.i = f.array<std::int64_t>(fw + "i");
    const std::size_t n = fc.i.size();
    fc.j = f.array<std::int64_t>(fw + "j");
    expect_length(f, fw + "j", fc.j, n, fw + "i");
    for (auto [name, v] : {std::pair{"xi", &fc.xi},
                           {"yi", &fc.yi},
                           {"xj", &fc.xj},
                           {"yj", &fc.yj},
                           {"fn", &fc.fn},
                           {"fs", &fc.fs}}) {
      *v = f.array<double>(fw + name);
      expect_length(f, fw + name, *v, n, fw + "i");
    }
    fc.bonded = f.array<std::int8_t>(fw + "bonded");
    expect_length(f, fw + "bonded", fc.bonded, n, fw + "i");
  }
  if (f.has(where + "/fabric")) {
    const std::string fw = where + "/fabric";
    const H5::Group fg = f.group(fw);
    FabricSnapshot& fab = s.fabric.emplace();
    const std::int64_t bins = f.int_attribute(fg, fw, "bins");
    if (bins < 1 || bins > 1000000) f.fail(fw + "@bins", "a bin count >= 1", std::to_string(bins));
    fab.bins = static_cast<int>(bins);
    for (auto [name, set] :
         {std::pair{"all", &fab.all}, {"force", &fab.force}, {"bonded", &fab.bonded}}) {
      const std::string sw = cat(fw, "/", name, "/");
      set->counts = f.array<double>(sw + "counts");
      expect_length(f, sw + "counts", set->counts, static_cast<std::size_t>(bins), fw + "@bins");
      const std::vector<double> t = f.grid(sw + "tensor", 2, 2, "a 2 x 2 tensor");
      std::copy(t.begin(), t.end(), set->tensor.begin());
      set->anisotropy = f.scalar(sw + "anisotropy");
      set->principal_direction = f.scalar(sw + "principal_direction");
      double total = 0.0;
      for (double c : set->counts) total += c;
      set->contacts = static_cast<std::size_t>(total);
    }
  }
  if (f.has(where + "/apr")) {
    const std::string aw = where + "/apr";
    const H5::Group ag = f.group(aw);
    AprSnapshot& a = s.apr.emplace();
    const std::int64_t nx = f.int_attribute(ag, aw, "nx"), ny = f.int_attribute(ag, aw, "ny");
    for (const auto& [name, n] : {std::pair{"@nx", nx}, {"@ny", ny}})
      if (n < 1 || n > (std::int64_t{1} << 20))
        f.fail(aw + name, "a cell count >= 1", std::to_string(n));
    a.nx = static_cast<int>(nx);
    a.ny = static_cast<int>(ny);
    const std::string reference = aw + "@ny, @nx";
    const auto rows = static_cast<hsize_t>(ny), columns = static_cast<hsize_t>(nx);
    a.rate = f.grid(aw + "/rate", rows, columns, reference);
    a.count = f.grid(aw + "/count", rows, columns, reference);
    a.spin = f.grid(aw + "/spin", rows, columns, reference);
  }

  const std::string ww = where + "/walls/";
  s.walls.position = read_walls(f, ww + "position");
  s.walls.velocity = read_walls(f, ww + "velocity");
  s.walls.force = read_walls(f, ww + "force");
  return s;
}

InitialParticles read_snapshot_particles(const std::string& path, int index) {
  const ResultFile f(path);
  const std::string pw = f.snapshot_path(index) + "/particles/";
  InitialParticles p;
  p.r = f.array<double>(pw + "r");
  const std::size_t n = p.r.size();
  const std::string pr = pw + "r";
  for (auto [name, v] :
       {std::pair{"x", &p.x}, {"y", &p.y}, {"vx", &p.vx}, {"vy", &p.vy}, {"omega", &p.omega}}) {
    *v = f.array<double>(pw + name);
    expect_length(f, pw + name, *v, n, pr);
  }
  return p;
}

std::vector<double> read_series(const std::string& path, const std::string& name) {
  const ResultFile f(path);
  const std::string where = "/series/" + name;
  if (name.empty() || name.find('/') != std::string::npos || !f.has(where)) {
    const std::vector<std::string> names = f.members("/series");
    f.fail(where,
           names.empty() ? std::string("an existing series (the file has none)")
                         : "an existing series (" + join(names) + ")",
           "\"" + name + "\"");
  }
  return f.array<double>(where);
}

std::string read_config_text(const std::string& path) {
  const ResultFile f(path);
  const std::string where = "/config";
  H5::DataSet ds = f.dataset(where);
  try {
    if (ds.getTypeClass() != H5T_STRING)
      f.fail(where, "a string dataset", type_class_name(ds.getTypeClass()) + " dataset");
    if (ds.getSpace().getSimpleExtentNpoints() != 1)
      f.fail(where, "a scalar string dataset",
             std::to_string(ds.getSpace().getSimpleExtentNpoints()) + " values");
    std::string text;
    ds.read(text, ds.getStrType());
    return text;
  } catch (const H5::Exception& e) {
    f.hdf5_failure(where, e);
  }
}

std::vector<TableColumn> read_table(const std::string& path, const std::string& name) {
  const ResultFile f(path);
  const std::string where = cat("/", name);
  if (name.empty() || name == "." || name.find('/') != std::string::npos)
    f.fail(where, "a table name (non-empty, without '/')", cat("\"", name, "\""));
  if (is_reserved(name)) f.fail(where, "a table", cat("the schema's ", where, " (not a table)"));
  if (!f.has(where))
    f.fail(where, cat("a table ", name, " ", missing_hint(name, tables_of(f))), "none");
  const H5::Group g = f.group(where, "a table (a group)");
  const std::string column_list = f.string_attribute(g, where, "columns");
  const std::int64_t rows = f.int_attribute(g, where, "rows");
  if (rows < 0) f.fail(where + "@rows", "a row count >= 0", std::to_string(rows));
  const std::vector<std::string> names = split_commas(column_list);
  if (names.empty()) f.fail(where + "@columns", "at least one column name", "\"\"");
  std::vector<TableColumn> columns;
  for (const std::string& column : names) {
    const std::string cw = where + "/" + column;
    if (column.empty())
      f.fail(where + "@columns", "non-empty column names", cat("\"", column_list, "\""));
    TableColumn c;
    c.name = column;
    c.values = f.array<double>(cw);
    expect_length(f, cw, c.values, static_cast<std::size_t>(rows), where + "@rows");
    const H5::DataSet ds = f.dataset(cw);
    c.unit = f.string_attribute(ds, cw, "unit");
    try {
      if (ds.attrExists("description")) c.description = f.string_attribute(ds, cw, "description");
    } catch (const H5::Exception& e) {
      f.hdf5_failure(cw + "@description", e);
    }
    columns.push_back(std::move(c));
  }
  return columns;
}

std::vector<std::string> table_names(const std::string& path) {
  return tables_of(ResultFile(path));
}

double read_summary(const std::string& path, const std::string& key) {
  const ResultFile f(path);
  const std::string where = "/summary";
  const H5::Group g = f.group(where);
  if (key.empty()) f.fail(where, "a summary key", "\"\"");
  bool exists = false;
  try {
    exists = g.attrExists(key);
  } catch (const H5::Exception& e) {
    f.hdf5_failure(where + "@" + key, e);
  }
  if (!exists)
    f.fail(where + "@" + key,
           cat("a summary value ", key, " ", missing_hint(key, f.attribute_names(g, where))),
           "none");
  return f.double_attribute(g, where, key);
}

bool has_summary(const std::string& path, const std::string& key) {
  const ResultFile f(path);
  const std::string where = "/summary";
  const H5::Group g = f.group(where);
  if (key.empty()) return false;
  try {
    return g.attrExists(key);
  } catch (const H5::Exception& e) {
    f.hdf5_failure(where + "@" + key, e);
  }
}

} // namespace mhdem::io
