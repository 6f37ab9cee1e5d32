// Hdf5Writer: the result file schema of docs/output-schema.md.
//
// Written with the HDF5 C API behind a small RAII handle (not the C++ API) because the writer must
// control exactly when and how the file is closed: a failed write (disk full) has to become a
// RunError before the rename, and nothing may be printed or crash afterwards.
//
// HDF5 1.10 does not survive some write failures: a failed H5Fflush leaves the metadata cache in a
// state where every later flush and close fails too, and a failed H5Fclose frees the file but keeps
// its ID, so library shutdown at exit dereferences the freed file (segfault; see HDF5 PR #2291 and
// h5py issue #914). The writer therefore
//  - writes raw data without a chunk cache, so data reaches the disk inside H5Dwrite, where a
//    failure is an ordinary error;
//  - reserves disk blocks for the whole allocated file (fallocate) before flushing, so a full disk
//    is detected before H5Fflush rather than inside it;
//  - after any failure, points the file's descriptor at an anonymous memory file (memfd) and only
//    then closes: the close's remaining writes succeed (into memory), HDF5 stays consistent, and
//    PATH.partial keeps what had reached the disk.

#include "io/hdf5_writer.hpp"
#include "io/hdf5_error.hpp"

#include <fcntl.h>
#include <hdf5.h>
#include <sys/mman.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <set>
#include <string>
#include <string_view>
#include <system_error>
#include <utility>
#include <vector>

#include "mhdem/errors.hpp"

namespace mhdem::io {
namespace {

constexpr int kFormatVersion = 1;
constexpr hsize_t kSeriesChunk = 1024;        // values per chunk of a /series dataset
constexpr std::size_t kSeriesFlushRows = 512; // rows buffered in memory between writes
constexpr hsize_t kMaxItemChunk = 65536;      // chunk limit for per-particle/per-contact data
constexpr unsigned kDeflateLevel = 4;
constexpr const char* kWallOrder = "left,right,bottom,top";

// Owns one HDF5 identifier (file, group, dataset, dataspace, datatype, property list, attribute).
class Handle {
public:
  using Closer = herr_t (*)(hid_t);
  Handle() = default;
  Handle(hid_t id, Closer closer)
      : id_(id)
      , closer_(closer) {}
  Handle(Handle&& other) noexcept
      : id_(std::exchange(other.id_, H5I_INVALID_HID))
      , closer_(other.closer_) {}
  Handle& operator=(Handle&& other) noexcept {
    if (this != &other) {
      reset();
      id_ = std::exchange(other.id_, H5I_INVALID_HID);
      closer_ = other.closer_;
    }
    return *this;
  }
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  ~Handle() { reset(); }

  hid_t get() const { return id_; }
  bool valid() const { return id_ >= 0; }
  // Closes quietly; errors are ignored (used on the failure path and in destructors).
  void reset() {
    if (id_ >= 0 && closer_ != nullptr) closer_(id_);
    id_ = H5I_INVALID_HID;
  }
  // Closes and reports whether the close succeeded. The handle is released either way.
  bool close() {
    const bool ok = id_ < 0 || closer_ == nullptr || closer_(id_) >= 0;
    id_ = H5I_INVALID_HID;
    return ok;
  }

private:
  hid_t id_ = H5I_INVALID_HID;
  Closer closer_ = nullptr;
};

std::string hdf5_detail() {
  return hdf5_error_detail("HDF5 error");
}

} // namespace

struct Hdf5Writer::Impl {
  enum class State { created, open, finished, failed };

  std::string path;    // final file
  std::string partial; // path + ".partial" while writing
  State state = State::created;

  // Declaration order = reverse close order: datasets before groups before the file.
  Handle file;
  Handle snapshots; // /snapshots
  Handle summary;   // /summary
  Handle string_type;
  std::vector<std::string> channel_names;
  std::vector<Handle> series;              // /series/<name>, one per channel
  std::vector<std::vector<double>> buffer; // per channel, rows not yet written
  std::size_t buffered_rows = 0;
  hsize_t written_rows = 0;
  std::int64_t snapshot_count = 0;
  std::set<std::string> summary_keys;
  std::set<std::string> table_names;

  explicit Impl(std::string p)
      : path(std::move(p))
      , partial(path + ".partial") {}

  // An HDF5 call failed: the file can no longer be trusted. Close it without touching the disk
  // again and report.
  [[noreturn]] void fail(const std::string& what) {
    const std::string detail = hdf5_detail();
    abandon();
    throw RunError(path + ": " + what + ": " + detail);
  }
  [[noreturn]] void misuse(const std::string& what) const { throw RunError(path + ": " + what); }

  void require_open(const char* call) const {
    switch (state) {
    case State::open:
      return;
    case State::created:
      misuse(std::string(call) + " called before begin()");
    case State::finished:
      misuse(std::string(call) + " called after finish()");
    case State::failed:
      misuse(std::string(call) + " called after an earlier write failure");
    }
  }

  hid_t check(hid_t id, const std::string& what) {
    if (id < 0) fail(what);
    return id;
  }
  void check(herr_t status, const std::string& what) {
    if (status < 0) fail(what);
  }

  Handle scalar_space(const std::string& what) {
    return Handle(check(H5Screate(H5S_SCALAR), what), H5Sclose);
  }

  void write_string_attribute(hid_t object, const char* name, const std::string& value,
                              const std::string& where) {
    const std::string what = "writing attribute " + where + "@" + name;
    Handle space = scalar_space(what);
    Handle attr(
        check(H5Acreate2(object, name, string_type.get(), space.get(), H5P_DEFAULT, H5P_DEFAULT),
              what),
        H5Aclose);
    const char* text = value.c_str();
    check(H5Awrite(attr.get(), string_type.get(), &text), what);
  }

  void write_scalar_attribute(hid_t object, const char* name, hid_t file_type, hid_t mem_type,
                              const void* value, const std::string& where) {
    const std::string what = "writing attribute " + where + "@" + name;
    Handle space = scalar_space(what);
    Handle attr(
        check(H5Acreate2(object, name, file_type, space.get(), H5P_DEFAULT, H5P_DEFAULT), what),
        H5Aclose);
    check(H5Awrite(attr.get(), mem_type, value), what);
  }

  Handle create_group(hid_t parent, const char* name, const std::string& where,
                      bool track_link_order = false, bool track_attribute_order = false) {
    const std::string what = "creating group " + where;
    Handle gcpl(check(H5Pcreate(H5P_GROUP_CREATE), what), H5Pclose);
    if (track_link_order)
      check(H5Pset_link_creation_order(gcpl.get(), H5P_CRT_ORDER_TRACKED | H5P_CRT_ORDER_INDEXED),
            what);
    if (track_attribute_order)
      check(H5Pset_attr_creation_order(gcpl.get(), H5P_CRT_ORDER_TRACKED | H5P_CRT_ORDER_INDEXED),
            what);
    return Handle(check(H5Gcreate2(parent, name, H5P_DEFAULT, gcpl.get(), H5P_DEFAULT), what),
                  H5Gclose);
  }

  // Dataset access without a chunk cache: chunks are written inside H5Dwrite (see the top).
  Handle uncached_dapl(const std::string& what) {
    Handle dapl(check(H5Pcreate(H5P_DATASET_ACCESS), what), H5Pclose);
    check(H5Pset_chunk_cache(dapl.get(), H5D_CHUNK_CACHE_NSLOTS_DEFAULT, 0,
                             H5D_CHUNK_CACHE_W0_DEFAULT),
          what);
    return dapl;
  }

  // A compressed (shuffle + deflate) dataset creation property list with the given chunk shape
  // (`rank` dimensions; 1-D by default).
  Handle compressed_dcpl(hsize_t chunk, const std::string& what) {
    return compressed_dcpl(1, &chunk, what);
  }
  Handle compressed_dcpl(int rank, const hsize_t* chunk, const std::string& what) {
    Handle dcpl(check(H5Pcreate(H5P_DATASET_CREATE), what), H5Pclose);
    check(H5Pset_chunk(dcpl.get(), rank, chunk), what);
    check(H5Pset_shuffle(dcpl.get()), what);
    check(H5Pset_deflate(dcpl.get(), kDeflateLevel), what);
    return dcpl;
  }

  // A fixed-size 1-D dataset holding `n` values with its unit; chunked and compressed unless empty
  // or `compress` is false. Returns the open dataset.
  Handle write_array(hid_t group, const char* name, hid_t file_type, hid_t mem_type,
                     const void* data, std::size_t n, const char* unit, const std::string& where,
                     bool compress = true) {
    const std::string dataset = where + "/" + name;
    const std::string what = "writing " + dataset;
    const hsize_t size = n;
    Handle space(check(H5Screate_simple(1, &size, nullptr), what), H5Sclose);
    Handle dcpl = (compress && size > 0)
                      ? compressed_dcpl(std::min(size, kMaxItemChunk), what)
                      : Handle(check(H5Pcreate(H5P_DATASET_CREATE), what), H5Pclose);
    Handle dapl = uncached_dapl(what);
    Handle ds(
        check(H5Dcreate2(group, name, file_type, space.get(), H5P_DEFAULT, dcpl.get(), dapl.get()),
              what),
        H5Dclose);
    if (size > 0) check(H5Dwrite(ds.get(), mem_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data), what);
    write_string_attribute(ds.get(), "unit", unit, dataset);
    return ds;
  }

  void write_doubles(hid_t group, const char* name, const std::vector<double>& v, const char* unit,
                     const std::string& where) {
    write_array(group, name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, v.data(), v.size(), unit, where);
  }
  void write_int64s(hid_t group, const char* name, const std::vector<std::int64_t>& v,
                    const char* unit, const std::string& where) {
    write_array(group, name, H5T_STD_I64LE, H5T_NATIVE_INT64, v.data(), v.size(), unit, where);
  }
  void write_int8s(hid_t group, const char* name, const std::vector<std::int8_t>& v,
                   const char* unit, const std::string& where) {
    write_array(group, name, H5T_STD_I8LE, H5T_NATIVE_INT8, v.data(), v.size(), unit, where);
  }
  // A 2-D float64 dataset of shape (ny, nx) from `v` in row-major order (x index fastest), with
  // its unit; chunked (at most kMaxItemChunk values per chunk) and compressed. ny, nx > 0.
  void write_grid(hid_t group, const char* name, const std::vector<double>& v, hsize_t ny,
                  hsize_t nx, const char* unit, const std::string& where) {
    const std::string dataset = where + "/" + name;
    const std::string what = "writing " + dataset;
    const std::array<hsize_t, 2> dims = {ny, nx};
    const hsize_t chunk_x = std::min(nx, kMaxItemChunk);
    const std::array<hsize_t, 2> chunk = {std::clamp<hsize_t>(kMaxItemChunk / chunk_x, 1, ny),
                                          chunk_x};
    Handle space(check(H5Screate_simple(2, dims.data(), nullptr), what), H5Sclose);
    Handle dcpl = compressed_dcpl(2, chunk.data(), what);
    Handle dapl = uncached_dapl(what);
    Handle ds(check(H5Dcreate2(group, name, H5T_IEEE_F64LE, space.get(), H5P_DEFAULT, dcpl.get(),
                               dapl.get()),
                    what),
              H5Dclose);
    check(H5Dwrite(ds.get(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()), what);
    write_string_attribute(ds.get(), "unit", unit, dataset);
  }
  // A scalar float64 dataset with its unit.
  void write_scalar(hid_t group, const char* name, double v, const char* unit,
                    const std::string& where) {
    const std::string dataset = where + "/" + name;
    const std::string what = "writing " + dataset;
    Handle space = scalar_space(what);
    Handle ds(check(H5Dcreate2(group, name, H5T_IEEE_F64LE, space.get(), H5P_DEFAULT, H5P_DEFAULT,
                               H5P_DEFAULT),
                    what),
              H5Dclose);
    check(H5Dwrite(ds.get(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, &v), what);
    write_string_attribute(ds.get(), "unit", unit, dataset);
  }
  // A small contiguous 2-D float64 dataset (rows x columns) with its unit.
  void write_small_matrix(hid_t group, const char* name, const double* v, hsize_t rows,
                          hsize_t columns, const char* unit, const std::string& where) {
    const std::string dataset = where + "/" + name;
    const std::string what = "writing " + dataset;
    const std::array<hsize_t, 2> dims = {rows, columns};
    Handle space(check(H5Screate_simple(2, dims.data(), nullptr), what), H5Sclose);
    Handle ds(check(H5Dcreate2(group, name, H5T_IEEE_F64LE, space.get(), H5P_DEFAULT, H5P_DEFAULT,
                               H5P_DEFAULT),
                    what),
              H5Dclose);
    check(H5Dwrite(ds.get(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v), what);
    write_string_attribute(ds.get(), "unit", unit, dataset);
  }
  void write_fabric_set(hid_t parent, const char* name, const FabricSet& f,
                        const std::string& where) {
    const std::string w = where + "/" + name;
    Handle g = create_group(parent, name, w);
    write_doubles(g.get(), "counts", f.counts, "1", w);
    write_small_matrix(g.get(), "tensor", f.tensor.data(), 2, 2, "1", w);
    write_scalar(g.get(), "anisotropy", f.anisotropy, "1", w);
    write_scalar(g.get(), "principal_direction", f.principal_direction, "rad", w);
  }

  void write_walls(hid_t group, const char* name, const std::array<double, kWallCount>& v,
                   const char* unit, const std::string& where) {
    Handle ds = write_array(group, name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, v.data(), v.size(),
                            unit, where, false);
    write_string_attribute(ds.get(), "order", kWallOrder, where + "/" + name);
  }

  void flush_series() {
    if (buffered_rows == 0) return;
    const hsize_t start = written_rows;
    const hsize_t count = buffered_rows;
    const hsize_t new_size = written_rows + count;
    for (std::size_t c = 0; c < series.size(); ++c) {
      const std::string what = "writing /series/" + channel_names[c];
      const hid_t ds = series[c].get();
      check(H5Dset_extent(ds, &new_size), what);
      Handle file_space(check(H5Dget_space(ds), what), H5Sclose);
      check(H5Sselect_hyperslab(file_space.get(), H5S_SELECT_SET, &start, nullptr, &count, nullptr),
            what);
      Handle mem_space(check(H5Screate_simple(1, &count, nullptr), what), H5Sclose);
      check(H5Dwrite(ds, H5T_NATIVE_DOUBLE, mem_space.get(), file_space.get(), H5P_DEFAULT,
                     buffer[c].data()),
            what);
      buffer[c].clear();
    }
    written_rows = new_size;
    buffered_rows = 0;
  }

  void write_snapshot_count() {
    const std::string what = "writing attribute /snapshots@count";
    const hid_t attr = check(H5Aopen(snapshots.get(), "count", H5P_DEFAULT), what);
    Handle owner(attr, H5Aclose);
    check(H5Awrite(attr, H5T_NATIVE_INT64, &snapshot_count), what);
  }

  // Closes everything and reports the first failure. Called after a successful H5Fflush, so the
  // closes have (almost) nothing left to write.
  void close_all() {
    for (std::size_t c = 0; c < series.size(); ++c)
      if (!series[c].close()) fail("closing /series/" + channel_names[c]);
    series.clear();
    if (!snapshots.close()) fail("closing /snapshots");
    if (!summary.close()) fail("closing /summary");
    string_type.reset();
    if (!file.close()) fail("closing " + partial);
  }

  void close_quietly() {
    series.clear();
    snapshots.reset();
    summary.reset();
    string_type.reset();
    file.reset();
    H5Eclear2(H5E_DEFAULT);
  }

  // The file's POSIX descriptor (sec2 driver), or -1.
  int descriptor() const {
    void* handle = nullptr;
    if (!file.valid() || H5Fget_vfd_handle(file.get(), H5P_DEFAULT, &handle) < 0 || !handle)
      return -1;
    return *static_cast<int*>(handle);
  }

  // Writes buffered rows, reserves disk blocks for everything below the end of allocated space
  // (where all of the flush's writes go), then flushes. Throws RunError (file abandoned) on
  // failure.
  void flush_all() {
    flush_series();
    const std::string what = "flushing " + partial;
    hsize_t size = 0;
    check(H5Fget_filesize(file.get(), &size), what);
    const int fd = descriptor();
    if (fd >= 0 && size > 0) {
      int rc = 0;
      do {
        rc = ::fallocate(fd, FALLOC_FL_KEEP_SIZE, 0, static_cast<off_t>(size));
      } while (rc != 0 && errno == EINTR);
      if (rc != 0 && errno != EOPNOTSUPP && errno != ENOSYS) {
        const int err = errno;
        abandon();
        throw RunError(path + ": " + what + ": " + std::strerror(err));
      }
    }
    check(H5Fflush(file.get(), H5F_SCOPE_GLOBAL), what);
  }

  // After a write failure: point the file's descriptor at an anonymous memory file, then close.
  // Whatever HDF5 still writes while closing goes to memory and succeeds (see the top of the file).
  void abandon() {
    state = State::failed;
    if (const int fd = descriptor(); fd >= 0) {
      const int sink = ::memfd_create("mhdem-discarded-writes", MFD_CLOEXEC);
      if (sink >= 0) {
        ::dup2(sink, fd);
        ::close(sink);
      }
    }
    close_quietly();
  }

  // Normal close without rename (destructor): write what is buffered, flush, close.
  void close_without_rename() noexcept {
    if (state != State::open) return;
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
    try {
      flush_all();
      close_all();
      state = State::finished;
    } catch (...) {
      // fail() has already abandoned the file; a destructor cannot report anything.
    }
    close_quietly();
  }
};

Hdf5Writer::Hdf5Writer(std::string path)
    : impl_(std::make_unique<Impl>(std::move(path))) {}

Hdf5Writer::~Hdf5Writer() {
  // Never renames: without finish() only PATH.partial exists (complete up to the last call).
  if (impl_) impl_->close_without_rename();
}

void Hdf5Writer::begin(const std::string& resolved_config, const Provenance& provenance,
                       const std::vector<SeriesChannel>& channels) {
  Impl& w = *impl_;
  if (w.state != Impl::State::created) w.misuse("begin() called twice");
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);

  std::set<std::string> names;
  for (const SeriesChannel& ch : channels) {
    if (ch.name.empty() || ch.name == "." || ch.name.find('/') != std::string::npos)
      w.misuse("series channel name: expected a non-empty name without '/', got \"" + ch.name +
               "\"");
    if (!names.insert(ch.name).second)
      w.misuse("series channel name: expected unique names, got \"" + ch.name + "\" twice");
  }

  namespace fs = std::filesystem;
  std::error_code ec;
  if (fs::is_directory(w.path, ec))
    w.misuse("cannot write the result: expected a file path, got an existing folder");
  const fs::path folder = fs::path(w.partial).parent_path();
  if (!folder.empty() && !fs::is_directory(folder, ec))
    w.misuse("cannot create " + w.partial + ": folder " + folder.string() + " does not exist");

  try {
    const std::string create = "cannot create " + w.partial;
    w.file = Handle(
        w.check(H5Fcreate(w.partial.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT), create),
        H5Fclose);
    w.state = Impl::State::open;

    const std::string type_what = "creating the UTF-8 string type";
    w.string_type = Handle(w.check(H5Tcopy(H5T_C_S1), type_what), H5Tclose);
    w.check(H5Tset_size(w.string_type.get(), H5T_VARIABLE), type_what);
    w.check(H5Tset_cset(w.string_type.get(), H5T_CSET_UTF8), type_what);

    const hid_t root = w.file.get();
    w.write_string_attribute(root, "format", "mhdem-result", "/");
    const int version = kFormatVersion;
    w.write_scalar_attribute(root, "format_version", H5T_STD_I32LE, H5T_NATIVE_INT, &version, "/");

    {
      const std::string what = "writing /config";
      Handle space = w.scalar_space(what);
      Handle ds(w.check(H5Dcreate2(root, "config", w.string_type.get(), space.get(), H5P_DEFAULT,
                                   H5P_DEFAULT, H5P_DEFAULT),
                        what),
                H5Dclose);
      const char* text = resolved_config.c_str();
      w.check(H5Dwrite(ds.get(), w.string_type.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, &text), what);
      w.write_string_attribute(ds.get(), "unit", "1", "/config");
    }

    {
      Handle g = w.create_group(root, "provenance", "/provenance");
      const std::string where = "/provenance";
      w.write_string_attribute(g.get(), "code_version", provenance.code_version, where);
      w.write_string_attribute(g.get(), "start_time", provenance.start_time, where);
      w.write_string_attribute(g.get(), "host", provenance.host, where);
      w.write_string_attribute(g.get(), "scene_file", provenance.scene_file, where);
      w.write_string_attribute(g.get(), "command_line", provenance.command_line, where);
      w.write_scalar_attribute(g.get(), "seed", H5T_STD_U64LE, H5T_NATIVE_UINT64, &provenance.seed,
                               where);
      w.write_scalar_attribute(g.get(), "threads", H5T_STD_I32LE, H5T_NATIVE_INT,
                               &provenance.threads, where);
      w.write_scalar_attribute(g.get(), "min_disks_per_thread", H5T_STD_I64LE, H5T_NATIVE_INT64,
                               &provenance.min_disks_per_thread, where);
    }

    {
      Handle g = w.create_group(root, "series", "/series", true);
      for (const SeriesChannel& ch : channels) {
        const std::string dataset = "/series/" + ch.name;
        const std::string what = "creating " + dataset;
        const hsize_t initial = 0;
        const hsize_t unlimited = H5S_UNLIMITED;
        Handle space(w.check(H5Screate_simple(1, &initial, &unlimited), what), H5Sclose);
        Handle dcpl = w.compressed_dcpl(kSeriesChunk, what);
        Handle dapl = w.uncached_dapl(what);
        w.series.emplace_back(w.check(H5Dcreate2(g.get(), ch.name.c_str(), H5T_IEEE_F64LE,
                                                 space.get(), H5P_DEFAULT, dcpl.get(), dapl.get()),
                                      what),
                              H5Dclose);
        w.write_string_attribute(w.series.back().get(), "unit", ch.unit, dataset);
        w.write_string_attribute(w.series.back().get(), "description", ch.description, dataset);
        w.channel_names.push_back(ch.name);
        w.buffer.emplace_back().reserve(kSeriesFlushRows);
      }
    }

    w.snapshots = w.create_group(root, "snapshots", "/snapshots", true);
    const std::int64_t zero = 0;
    w.write_scalar_attribute(w.snapshots.get(), "count", H5T_STD_I64LE, H5T_NATIVE_INT64, &zero,
                             "/snapshots");
    w.summary = w.create_group(root, "summary", "/summary", false, true);
  } catch (...) {
    w.abandon();
    throw;
  }
}

void Hdf5Writer::append_series(const std::vector<double>& row) {
  Impl& w = *impl_;
  w.require_open("append_series()");
  if (row.size() != w.channel_names.size()) {
    std::string names;
    for (const std::string& n : w.channel_names) names += (names.empty() ? "" : ", ") + n;
    w.misuse("series row " + std::to_string(w.written_rows + w.buffered_rows) + ": expected " +
             std::to_string(w.channel_names.size()) + " values (" + names + "), got " +
             std::to_string(row.size()));
  }
  for (std::size_t c = 0; c < row.size(); ++c) w.buffer[c].push_back(row[c]);
  ++w.buffered_rows;
  if (w.buffered_rows >= kSeriesFlushRows) {
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
    try {
      w.flush_series();
    } catch (...) {
      w.abandon();
      throw;
    }
  }
}

void Hdf5Writer::write_snapshot(const Snapshot& s) {
  Impl& w = *impl_;
  w.require_open("write_snapshot()");
  const std::string group = "/snapshots/" + std::to_string(w.snapshot_count);

  // Validate everything before writing anything, so a bad snapshot leaves no half-written group.
  const auto expect_size = [&](std::size_t got, std::size_t expected, const char* what,
                               const std::string& reference) {
    if (got != expected)
      w.misuse(group + " (" + s.label + "): " + what + ": expected " + std::to_string(expected) +
               " values (as " + reference + "), got " + std::to_string(got));
  };
  const ParticleSnapshot& p = s.particles;
  const std::size_t np = p.id.size();
  expect_size(p.x.size(), np, "particles.x", "particles.id");
  expect_size(p.y.size(), np, "particles.y", "particles.id");
  expect_size(p.r.size(), np, "particles.r", "particles.id");
  expect_size(p.vx.size(), np, "particles.vx", "particles.id");
  expect_size(p.vy.size(), np, "particles.vy", "particles.id");
  expect_size(p.omega.size(), np, "particles.omega", "particles.id");
  expect_size(p.fx.size(), np, "particles.fx", "particles.id");
  expect_size(p.fy.size(), np, "particles.fy", "particles.id");
  expect_size(p.torque.size(), np, "particles.torque", "particles.id");
  const ContactSnapshot& c = s.contacts;
  const std::size_t nc = c.i.size();
  expect_size(c.j.size(), nc, "contacts.j", "contacts.i");
  expect_size(c.fn.size(), nc, "contacts.fn", "contacts.i");
  expect_size(c.fs.size(), nc, "contacts.fs", "contacts.i");
  expect_size(c.moment.size(), nc, "contacts.moment", "contacts.i");
  expect_size(c.overlap.size(), nc, "contacts.overlap", "contacts.i");
  expect_size(c.nx.size(), nc, "contacts.nx", "contacts.i");
  expect_size(c.ny.size(), nc, "contacts.ny", "contacts.i");
  expect_size(c.bonded.size(), nc, "contacts.bonded", "contacts.i");
  for (std::size_t k = 0; k < nc; ++k)
    if (c.bonded[k] != 0 && c.bonded[k] != 1)
      w.misuse(group + " (" + s.label + "): contacts.bonded[" + std::to_string(k) +
               "]: expected 0 or 1, got " + std::to_string(c.bonded[k]));
  const BondSnapshot& b = s.bonds;
  const std::size_t nb = b.i.size();
  expect_size(b.j.size(), nb, "bonds.j", "bonds.i");
  expect_size(b.fn.size(), nb, "bonds.fn", "bonds.i");
  expect_size(b.fs.size(), nb, "bonds.fs", "bonds.i");
  expect_size(b.moment.size(), nb, "bonds.moment", "bonds.i");
  expect_size(b.width.size(), nb, "bonds.width", "bonds.i");
  expect_size(b.thickness.size(), nb, "bonds.thickness", "bonds.i");
  expect_size(b.normal_strain_rate.size(), nb, "bonds.normal_strain_rate", "bonds.i");
  expect_size(b.shear_strain_rate.size(), nb, "bonds.shear_strain_rate", "bonds.i");
  const FluidSnapshot& fl = s.fluid;
  for (const auto& [what, n] : {std::pair{"fluid.nx", fl.nx}, {"fluid.ny", fl.ny}})
    if (n < 0)
      w.misuse(group + " (" + s.label + "): " + what + ": expected a cell count >= 0, got " +
               std::to_string(n));
  // No fluid group unless the grid has cells: then both arrays must be empty.
  const std::size_t cells = static_cast<std::size_t>(fl.nx) * static_cast<std::size_t>(fl.ny);
  const std::string grid =
      "fluid.nx x fluid.ny = " + std::to_string(fl.nx) + " x " + std::to_string(fl.ny);
  expect_size(fl.pressure.size(), cells, "fluid.pressure", grid);
  expect_size(fl.porosity.size(), cells, "fluid.porosity", grid);
  if (s.force_chains) {
    const ForceChainSnapshot& f = *s.force_chains;
    const std::size_t n = f.i.size();
    expect_size(f.j.size(), n, "force_chains.j", "force_chains.i");
    expect_size(f.xi.size(), n, "force_chains.xi", "force_chains.i");
    expect_size(f.yi.size(), n, "force_chains.yi", "force_chains.i");
    expect_size(f.xj.size(), n, "force_chains.xj", "force_chains.i");
    expect_size(f.yj.size(), n, "force_chains.yj", "force_chains.i");
    expect_size(f.fn.size(), n, "force_chains.fn", "force_chains.i");
    expect_size(f.fs.size(), n, "force_chains.fs", "force_chains.i");
    expect_size(f.bonded.size(), n, "force_chains.bonded", "force_chains.i");
  }
  if (s.fabric) {
    const FabricSnapshot& f = *s.fabric;
    if (f.bins < 1)
      w.misuse(group + " (" + s.label + "): fabric.bins: expected a bin count >= 1, got " +
               std::to_string(f.bins));
    const auto bins = static_cast<std::size_t>(f.bins);
    expect_size(f.all.counts.size(), bins, "fabric.all.counts", "fabric.bins");
    expect_size(f.force.counts.size(), bins, "fabric.force.counts", "fabric.bins");
    expect_size(f.bonded.counts.size(), bins, "fabric.bonded.counts", "fabric.bins");
  }
  if (s.apr) {
    const AprSnapshot& a = *s.apr;
    if (a.nx < 1 || a.ny < 1)
      w.misuse(group + " (" + s.label + "): apr.nx, apr.ny: expected cell counts >= 1, got " +
               std::to_string(a.nx) + " x " + std::to_string(a.ny));
    const std::size_t n = static_cast<std::size_t>(a.nx) * static_cast<std::size_t>(a.ny);
    const std::string ref =
        "apr.nx x apr.ny = " + std::to_string(a.nx) + " x " + std::to_string(a.ny);
    expect_size(a.rate.size(), n, "apr.rate", ref);
    expect_size(a.count.size(), n, "apr.count", ref);
    expect_size(a.spin.size(), n, "apr.spin", ref);
  }

  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  try {
    const std::string name = std::to_string(w.snapshot_count);
    Handle g = w.create_group(w.snapshots.get(), name.c_str(), group);
    w.write_string_attribute(g.get(), "label", s.label, group);
    w.write_string_attribute(g.get(), "stage", s.stage, group);
    w.write_scalar_attribute(g.get(), "time", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, &s.time, group);
    w.write_scalar_attribute(g.get(), "step", H5T_STD_I64LE, H5T_NATIVE_INT64, &s.step, group);
    w.write_scalar_attribute(g.get(), "axial_strain", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE,
                             &s.axial_strain, group);
    w.write_scalar_attribute(g.get(), "q", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, &s.q, group);

    {
      const std::string where = group + "/particles";
      Handle pg = w.create_group(g.get(), "particles", where);
      const hid_t id = pg.get();
      w.write_int64s(id, "id", p.id, "1", where);
      w.write_doubles(id, "x", p.x, "m", where);
      w.write_doubles(id, "y", p.y, "m", where);
      w.write_doubles(id, "r", p.r, "m", where);
      w.write_doubles(id, "vx", p.vx, "m/s", where);
      w.write_doubles(id, "vy", p.vy, "m/s", where);
      w.write_doubles(id, "omega", p.omega, "rad/s", where);
      w.write_doubles(id, "fx", p.fx, "N", where);
      w.write_doubles(id, "fy", p.fy, "N", where);
      w.write_doubles(id, "torque", p.torque, "N*m", where);
    }
    {
      const std::string where = group + "/contacts";
      Handle cg = w.create_group(g.get(), "contacts", where);
      const hid_t id = cg.get();
      w.write_int64s(id, "i", c.i, "1", where);
      w.write_int64s(id, "j", c.j, "1", where);
      w.write_doubles(id, "fn", c.fn, "N", where);
      w.write_doubles(id, "fs", c.fs, "N", where);
      w.write_doubles(id, "moment", c.moment, "N*m", where);
      w.write_doubles(id, "overlap", c.overlap, "m", where);
      w.write_doubles(id, "nx", c.nx, "1", where);
      w.write_doubles(id, "ny", c.ny, "1", where);
      w.write_int8s(id, "bonded", c.bonded, "1", where);
    }
    {
      // Always written (empty without intact bonds), so a reader can tell "no bonds" from a file
      // of a version without bonds.
      const std::string where = group + "/bonds";
      Handle bg = w.create_group(g.get(), "bonds", where);
      const hid_t id = bg.get();
      w.write_int64s(id, "i", b.i, "1", where);
      w.write_int64s(id, "j", b.j, "1", where);
      w.write_doubles(id, "fn", b.fn, "N", where);
      w.write_doubles(id, "fs", b.fs, "N", where);
      w.write_doubles(id, "moment", b.moment, "N*m", where);
      w.write_doubles(id, "width", b.width, "m", where);
      w.write_doubles(id, "thickness", b.thickness, "m", where);
      w.write_doubles(id, "normal_strain_rate", b.normal_strain_rate, "1/s", where);
      w.write_doubles(id, "shear_strain_rate", b.shear_strain_rate, "1/s", where);
    }
    if (cells > 0) {
      const std::string where = group + "/fluid";
      Handle fg = w.create_group(g.get(), "fluid", where);
      const std::int64_t nx = fl.nx, ny = fl.ny;
      w.write_scalar_attribute(fg.get(), "nx", H5T_STD_I64LE, H5T_NATIVE_INT64, &nx, where);
      w.write_scalar_attribute(fg.get(), "ny", H5T_STD_I64LE, H5T_NATIVE_INT64, &ny, where);
      const auto rows = static_cast<hsize_t>(fl.ny), columns = static_cast<hsize_t>(fl.nx);
      w.write_grid(fg.get(), "pressure", fl.pressure, rows, columns, "Pa", where);
      w.write_grid(fg.get(), "porosity", fl.porosity, rows, columns, "1", where);
    }
    if (s.force_chains) {
      const ForceChainSnapshot& f = *s.force_chains;
      const std::string where = group + "/force_chains";
      Handle fg = w.create_group(g.get(), "force_chains", where);
      const hid_t id = fg.get();
      w.write_int64s(id, "i", f.i, "1", where);
      w.write_int64s(id, "j", f.j, "1", where);
      w.write_doubles(id, "xi", f.xi, "m", where);
      w.write_doubles(id, "yi", f.yi, "m", where);
      w.write_doubles(id, "xj", f.xj, "m", where);
      w.write_doubles(id, "yj", f.yj, "m", where);
      w.write_doubles(id, "fn", f.fn, "N", where);
      w.write_doubles(id, "fs", f.fs, "N", where);
      w.write_int8s(id, "bonded", f.bonded, "1", where);
    }
    if (s.fabric) {
      const FabricSnapshot& f = *s.fabric;
      const std::string where = group + "/fabric";
      Handle fg = w.create_group(g.get(), "fabric", where);
      const std::int64_t bins = f.bins;
      w.write_scalar_attribute(fg.get(), "bins", H5T_STD_I64LE, H5T_NATIVE_INT64, &bins, where);
      w.write_fabric_set(fg.get(), "all", f.all, where);
      w.write_fabric_set(fg.get(), "force", f.force, where);
      w.write_fabric_set(fg.get(), "bonded", f.bonded, where);
    }
    if (s.apr) {
      const AprSnapshot& a = *s.apr;
      const std::string where = group + "/apr";
      Handle ag = w.create_group(g.get(), "apr", where);
      const std::int64_t nx = a.nx, ny = a.ny;
      w.write_scalar_attribute(ag.get(), "nx", H5T_STD_I64LE, H5T_NATIVE_INT64, &nx, where);
      w.write_scalar_attribute(ag.get(), "ny", H5T_STD_I64LE, H5T_NATIVE_INT64, &ny, where);
      const auto rows = static_cast<hsize_t>(a.ny), columns = static_cast<hsize_t>(a.nx);
      w.write_grid(ag.get(), "rate", a.rate, rows, columns, "rad/s", where);
      w.write_grid(ag.get(), "count", a.count, rows, columns, "1", where);
      w.write_grid(ag.get(), "spin", a.spin, rows, columns, "rad/s", where);
    }
    {
      const std::string where = group + "/walls";
      Handle wg = w.create_group(g.get(), "walls", where);
      w.write_walls(wg.get(), "position", s.walls.position, "m", where);
      w.write_walls(wg.get(), "velocity", s.walls.velocity, "m/s", where);
      w.write_walls(wg.get(), "force", s.walls.force, "N", where);
    }

    // Counted only once complete, so /snapshots@count never names a half-written group.
    ++w.snapshot_count;
    w.write_snapshot_count();
  } catch (...) {
    w.abandon();
    throw;
  }
}

void Hdf5Writer::set_summary(const std::string& key, double value) {
  Impl& w = *impl_;
  w.require_open("set_summary()");
  if (key.empty()) w.misuse("summary key: expected a non-empty name, got \"\"");
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  try {
    if (w.summary_keys.count(key) != 0) {
      // Overwrite in place (keeps the attribute's position in creation order).
      const std::string what = "writing attribute /summary@" + key;
      Handle attr(w.check(H5Aopen(w.summary.get(), key.c_str(), H5P_DEFAULT), what), H5Aclose);
      w.check(H5Awrite(attr.get(), H5T_NATIVE_DOUBLE, &value), what);
    } else {
      w.write_scalar_attribute(w.summary.get(), key.c_str(), H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE,
                               &value, "/summary");
      w.summary_keys.insert(key);
    }
  } catch (...) {
    w.abandon();
    throw;
  }
}

void Hdf5Writer::write_table(const std::string& name, const std::vector<TableColumn>& columns) {
  Impl& w = *impl_;
  w.require_open("write_table()");

  // Validate everything before writing anything, so a bad table leaves no half-written group.
  if (name.empty() || name == "." || name.find('/') != std::string::npos)
    w.misuse("table name: expected a non-empty name without '/', got \"" + name + "\"");
  if (std::find(kReservedTopLevelNames.begin(), kReservedTopLevelNames.end(), name) !=
      kReservedTopLevelNames.end()) {
    std::string reserved;
    for (std::string_view r : kReservedTopLevelNames) {
      if (!reserved.empty()) reserved += ", ";
      reserved += r;
    }
    w.misuse("table name: expected a name other than " + reserved + " (reserved), got \"" + name +
             "\"");
  }
  const std::string group = std::string("/") + name;
  if (w.table_names.count(name) != 0)
    w.misuse(group + ": expected each table to be written once, got a second write_table()");
  if (columns.empty()) w.misuse(group + ": expected at least one column, got none");
  std::set<std::string> names;
  std::string joined; // the @columns attribute
  for (std::size_t k = 0; k < columns.size(); ++k) {
    const std::string& c = columns[k].name;
    const std::string where = group + " column " + std::to_string(k);
    if (c.empty() || c == "." || c.find_first_of("/,") != std::string::npos)
      w.misuse(where + ": expected a non-empty name without '/' or ',', got \"" + c + "\"");
    if (!names.insert(c).second)
      w.misuse(where + ": expected unique column names, got \"" + c + "\" twice");
    if (!joined.empty()) joined += ',';
    joined += c;
  }
  const std::size_t rows = columns.front().values.size();
  for (const TableColumn& c : columns)
    if (c.values.size() != rows)
      w.misuse(group + "/" + c.name + ": expected " + std::to_string(rows) + " values (as " +
               group + "/" + columns.front().name + "), got " + std::to_string(c.values.size()));

  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  try {
    Handle g = w.create_group(w.file.get(), name.c_str(), group, true);
    for (const TableColumn& c : columns) {
      Handle ds = w.write_array(g.get(), c.name.c_str(), H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE,
                                c.values.data(), rows, c.unit.c_str(), group);
      w.write_string_attribute(ds.get(), "description", c.description, group + "/" + c.name);
    }
    // Written last: a table with both attributes is complete.
    w.write_string_attribute(g.get(), "columns", joined, group);
    const auto row_count = static_cast<std::int64_t>(rows);
    w.write_scalar_attribute(g.get(), "rows", H5T_STD_I64LE, H5T_NATIVE_INT64, &row_count, group);
    w.table_names.insert(name);
  } catch (...) {
    w.abandon();
    throw;
  }
}

void Hdf5Writer::finish() {
  Impl& w = *impl_;
  w.require_open("finish()");
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  try {
    w.flush_all();
    w.close_all();
  } catch (...) {
    w.abandon();
    throw;
  }
  std::error_code ec;
  std::filesystem::rename(w.partial, w.path, ec);
  if (ec) {
    w.state = Impl::State::failed;
    throw RunError(w.path + ": cannot rename " + w.partial + " to " + w.path + ": " + ec.message());
  }
  w.state = Impl::State::finished;
}

} // namespace mhdem::io
