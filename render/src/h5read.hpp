#pragma once
// A small read-only RAII wrapper over the HDF5 C API for mhdem result files. Every problem is a
// RenderError with one line "file: /hdf5/path: expected ..., got ...".

#include <hdf5.h>

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace mhdem::render {

struct RenderError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// An owned hid_t closed with the matching H5?close.
class Hid {
public:
  Hid() = default;
  Hid(hid_t id, herr_t (*close)(hid_t))
      : id_(id)
      , close_(close) {}
  Hid(const Hid&) = delete;
  Hid& operator=(const Hid&) = delete;
  Hid(Hid&& o) noexcept
      : id_(o.id_)
      , close_(o.close_) {
    o.id_ = -1;
  }
  Hid& operator=(Hid&& o) noexcept;
  ~Hid();
  hid_t get() const { return id_; }
  bool valid() const { return id_ >= 0; }

private:
  hid_t id_ = -1;
  herr_t (*close_)(hid_t) = nullptr;
};

class H5Reader {
public:
  // Opens `path` read-only and checks it is an mhdem result (/@format, /@format_version = 1).
  explicit H5Reader(const std::string& path);
  const std::string& path() const { return path_; }

  // "file: obj: expected what, got got"
  [[noreturn]] void fail(const std::string& obj, const std::string& expected,
                         const std::string& got) const;

  bool exists(const std::string& obj) const; // every link along the path exists
  bool has_attr(const std::string& obj, const std::string& name) const;
  std::vector<std::string> children(const std::string& group) const; // creation order if tracked

  // Shape of a dataset (empty for a scalar dataset).
  std::vector<hsize_t> shape(const std::string& dset) const;
  // Any numeric dataset read as float64 (ids and flags are exact), flattened row-major.
  // `expected` names the dataset in the error when it is missing.
  std::vector<double> read_f64(const std::string& dset, const std::string& expected) const;
  std::string read_string(const std::string& dset) const;

  double attr_f64(const std::string& obj, const std::string& name) const;
  std::string attr_string(const std::string& obj, const std::string& name) const;
  std::vector<std::string> attr_names(const std::string& obj) const;

private:
  Hid open_object(const std::string& obj, const std::string& expected) const;
  Hid open_attr(const std::string& obj, const std::string& name) const;
  std::string path_;
  Hid file_;
};

} // namespace mhdem::render
