#pragma once
// A ResultSink that keeps everything in memory, for tests of the stage runner.

#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "mhdem/results.hpp"

namespace mhdem::test {

struct MemorySink : ResultSink {
  std::vector<SeriesChannel> channels;
  std::vector<std::vector<double>> rows;
  std::vector<Snapshot> snapshots;
  std::map<std::string, double> summary;
  std::map<std::string, std::vector<TableColumn>> tables;

  void begin(const std::string&, const Provenance&, const std::vector<SeriesChannel>& c) override {
    channels = c;
  }
  void append_series(const std::vector<double>& r) override { rows.push_back(r); }
  void write_snapshot(const Snapshot& s) override { snapshots.push_back(s); }
  void set_summary(const std::string& k, double v) override { summary[k] = v; }
  void write_table(const std::string& name, const std::vector<TableColumn>& c) override {
    tables[name] = c;
  }
  void finish() override {}

  std::size_t index(const std::string& name) const {
    for (std::size_t c = 0; c < channels.size(); ++c)
      if (channels[c].name == name) return c;
    throw std::out_of_range(name);
  }
  double column(std::size_t row, const std::string& name) const {
    return rows.at(row).at(index(name));
  }
  std::vector<double> series(const std::string& name) const {
    std::vector<double> out;
    for (const auto& r : rows) out.push_back(r.at(index(name)));
    return out;
  }
  const std::vector<double>& table(const std::string& name, const std::string& column) const {
    for (const auto& c : tables.at(name))
      if (c.name == column) return c.values;
    throw std::out_of_range(column);
  }
};

} // namespace mhdem::test
