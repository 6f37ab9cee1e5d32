#include "h5read.hpp"

#include <cmath>
#include <filesystem>

namespace mhdem::render {

Hid& Hid::operator=(Hid&& o) noexcept {
  if (this != &o) {
    if (id_ >= 0 && close_) close_(id_);
    id_ = o.id_;
    close_ = o.close_;
    o.id_ = -1;
  }
  return *this;
}

Hid::~Hid() {
  if (id_ >= 0 && close_) close_(id_);
}

namespace {

struct Silence {
  Silence() { H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr); }
};

std::string quote_str(const std::string& s) {
  return "\"" + s + "\"";
}

herr_t collect_name(hid_t, const char* name, const H5L_info_t*, void* data) {
  static_cast<std::vector<std::string>*>(data)->emplace_back(name);
  return 0;
}

herr_t collect_attr(hid_t, const char* name, const H5A_info_t*, void* data) {
  static_cast<std::vector<std::string>*>(data)->emplace_back(name);
  return 0;
}

std::string read_string_from(hid_t obj, hid_t type, bool attribute) {
  Hid mem(H5Tcopy(H5T_C_S1), H5Tclose);
  if (H5Tis_variable_str(type) > 0) {
    H5Tset_size(mem.get(), H5T_VARIABLE);
    H5Tset_cset(mem.get(), H5T_CSET_UTF8);
    char* s = nullptr;
    herr_t rc = attribute ? H5Aread(obj, mem.get(), &s)
                          : H5Dread(obj, mem.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, &s);
    if (rc < 0) return {};
    std::string out = s ? s : "";
    if (s) H5free_memory(s);
    return out;
  }
  size_t n = H5Tget_size(type);
  H5Tset_size(mem.get(), n + 1);
  std::string buf(n + 1, '\0');
  herr_t rc = attribute ? H5Aread(obj, mem.get(), buf.data())
                        : H5Dread(obj, mem.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, buf.data());
  if (rc < 0) return {};
  buf.resize(std::char_traits<char>::length(buf.c_str()));
  return buf;
}

} // namespace

H5Reader::H5Reader(const std::string& path)
    : path_(path) {
  static Silence silence;
  if (!std::filesystem::exists(path)) fail("", "an existing mhdem result file", "no such file");
  if (H5Fis_hdf5(path.c_str()) <= 0)
    fail("", "an HDF5 file (an mhdem result)", "a file that is not HDF5");
  file_ = Hid(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose);
  if (!file_.valid()) fail("", "a readable HDF5 file (an mhdem result)", "an unreadable file");
  if (!has_attr("/", "format")) fail("/@format", "\"mhdem-result\" (an mhdem result file)", "none");
  std::string format = attr_string("/", "format");
  if (format != "mhdem-result")
    fail("/@format", "\"mhdem-result\" (an mhdem result file)", quote_str(format));
  if (!has_attr("/", "format_version"))
    fail("/@format_version", "1 (the format this renderer reads)", "none");
  double version = attr_f64("/", "format_version");
  if (version != 1.0)
    fail("/@format_version", "1 (the format this renderer reads)",
         std::to_string(static_cast<long long>(version)));
}

void H5Reader::fail(const std::string& obj, const std::string& expected,
                    const std::string& got) const {
  std::string where = obj.empty() ? "" : obj + ": ";
  throw RenderError(path_ + ": " + where + "expected " + expected + ", got " + got);
}

bool H5Reader::exists(const std::string& obj) const {
  if (obj == "/" || obj.empty()) return true;
  std::string partial;
  size_t pos = 0;
  while (pos != std::string::npos) {
    size_t next = obj.find('/', pos + 1);
    partial = obj.substr(0, next);
    if (!partial.empty() && partial != "/") {
      if (H5Lexists(file_.get(), partial.c_str(), H5P_DEFAULT) <= 0) return false;
    }
    pos = next;
  }
  return H5Oexists_by_name(file_.get(), obj.c_str(), H5P_DEFAULT) > 0;
}

bool H5Reader::has_attr(const std::string& obj, const std::string& name) const {
  if (!exists(obj)) return false;
  return H5Aexists_by_name(file_.get(), obj.c_str(), name.c_str(), H5P_DEFAULT) > 0;
}

Hid H5Reader::open_object(const std::string& obj, const std::string& expected) const {
  if (!exists(obj)) fail(obj, expected, "none");
  Hid h(H5Oopen(file_.get(), obj.c_str(), H5P_DEFAULT), H5Oclose);
  if (!h.valid()) fail(obj, expected, "an object that cannot be opened");
  return h;
}

Hid H5Reader::open_attr(const std::string& obj, const std::string& name) const {
  if (!has_attr(obj, name)) fail(obj + "@" + name, "an attribute " + name, "none");
  Hid a(H5Aopen_by_name(file_.get(), obj.c_str(), name.c_str(), H5P_DEFAULT, H5P_DEFAULT),
        H5Aclose);
  if (!a.valid()) fail(obj + "@" + name, "a readable attribute", "an unreadable one");
  return a;
}

std::vector<std::string> H5Reader::children(const std::string& group) const {
  std::vector<std::string> names;
  Hid g(H5Gopen2(file_.get(), group.c_str(), H5P_DEFAULT), H5Gclose);
  if (!g.valid()) fail(group, "a group", "none");
  hsize_t idx = 0;
  unsigned flags = 0;
  Hid gcpl(H5Gget_create_plist(g.get()), H5Pclose);
  H5Pget_link_creation_order(gcpl.get(), &flags);
  H5_index_t index = (flags & H5P_CRT_ORDER_TRACKED) ? H5_INDEX_CRT_ORDER : H5_INDEX_NAME;
  H5Literate(g.get(), index, H5_ITER_INC, &idx, collect_name, &names);
  return names;
}

std::vector<hsize_t> H5Reader::shape(const std::string& dset) const {
  Hid d(H5Dopen2(file_.get(), dset.c_str(), H5P_DEFAULT), H5Dclose);
  if (!d.valid()) fail(dset, "a dataset", "none");
  Hid s(H5Dget_space(d.get()), H5Sclose);
  int rank = H5Sget_simple_extent_ndims(s.get());
  std::vector<hsize_t> dims(static_cast<size_t>(std::max(rank, 0)));
  if (rank > 0) H5Sget_simple_extent_dims(s.get(), dims.data(), nullptr);
  return dims;
}

std::vector<double> H5Reader::read_f64(const std::string& dset, const std::string& expected) const {
  if (!exists(dset)) fail(dset, expected, "none");
  Hid d(H5Dopen2(file_.get(), dset.c_str(), H5P_DEFAULT), H5Dclose);
  if (!d.valid()) fail(dset, expected, "an object that is not a dataset");
  Hid t(H5Dget_type(d.get()), H5Tclose);
  H5T_class_t cls = H5Tget_class(t.get());
  if (cls != H5T_INTEGER && cls != H5T_FLOAT) fail(dset, expected, "a non-numeric dataset");
  Hid s(H5Dget_space(d.get()), H5Sclose);
  hssize_t n = H5Sget_simple_extent_npoints(s.get());
  std::vector<double> out(static_cast<size_t>(std::max<hssize_t>(n, 0)));
  if (!out.empty() &&
      H5Dread(d.get(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data()) < 0)
    fail(dset, expected, "a dataset that cannot be read");
  return out;
}

std::string H5Reader::read_string(const std::string& dset) const {
  if (!exists(dset)) fail(dset, "a string dataset", "none");
  Hid d(H5Dopen2(file_.get(), dset.c_str(), H5P_DEFAULT), H5Dclose);
  Hid t(H5Dget_type(d.get()), H5Tclose);
  if (H5Tget_class(t.get()) != H5T_STRING) fail(dset, "a string dataset", "a non-string dataset");
  return read_string_from(d.get(), t.get(), false);
}

double H5Reader::attr_f64(const std::string& obj, const std::string& name) const {
  Hid a = open_attr(obj, name);
  Hid t(H5Aget_type(a.get()), H5Tclose);
  H5T_class_t cls = H5Tget_class(t.get());
  if (cls != H5T_INTEGER && cls != H5T_FLOAT)
    fail(obj + "@" + name, "a numeric attribute", "a non-numeric one");
  double v = std::nan("");
  H5Aread(a.get(), H5T_NATIVE_DOUBLE, &v);
  return v;
}

std::string H5Reader::attr_string(const std::string& obj, const std::string& name) const {
  Hid a = open_attr(obj, name);
  Hid t(H5Aget_type(a.get()), H5Tclose);
  if (H5Tget_class(t.get()) != H5T_STRING)
    fail(obj + "@" + name, "a string attribute", "a non-string one");
  return read_string_from(a.get(), t.get(), true);
}

std::vector<std::string> H5Reader::attr_names(const std::string& obj) const {
  std::vector<std::string> names;
  if (!exists(obj)) return names;
  Hid o(H5Gopen2(file_.get(), obj.c_str(), H5P_DEFAULT), H5Gclose);
  if (!o.valid()) return names;
  hsize_t idx = 0;
  Hid cpl(H5Gget_create_plist(o.get()), H5Pclose);
  unsigned flags = 0;
  H5Pget_attr_creation_order(cpl.get(), &flags);
  H5_index_t index = (flags & H5P_CRT_ORDER_TRACKED) ? H5_INDEX_CRT_ORDER : H5_INDEX_NAME;
  H5Aiterate2(o.get(), index, H5_ITER_INC, &idx, collect_attr, &names);
  return names;
}

} // namespace mhdem::render
