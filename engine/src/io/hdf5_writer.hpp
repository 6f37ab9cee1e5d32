#pragma once
// ResultSink writing the documented HDF5 schema (docs/output-schema.md). Writes PATH.partial and
// renames it to PATH in finish(), so an interrupted run never leaves a file that looks complete.

#include <memory>
#include <string>

#include "mhdem/results.hpp"

namespace mhdem::io {

class Hdf5Writer final : public ResultSink {
public:
  explicit Hdf5Writer(std::string path);
  ~Hdf5Writer() override;
  Hdf5Writer(const Hdf5Writer&) = delete;
  Hdf5Writer& operator=(const Hdf5Writer&) = delete;

  void begin(const std::string& resolved_config, const Provenance& provenance,
             const std::vector<SeriesChannel>& channels) override;
  void append_series(const std::vector<double>& row) override;
  void write_snapshot(const Snapshot& snapshot) override;
  void set_summary(const std::string& key, double value) override;
  void finish() override;

private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

} // namespace mhdem::io
