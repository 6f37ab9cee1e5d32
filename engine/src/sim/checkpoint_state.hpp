#pragma once
// Checkpoints (docs/output-schema.md "Checkpoints and --resume"): the complete state of a run as
// bytes, restored bit for bit, and the output recorded so far as a journal of ResultSink calls.
// Knows no files: io/checkpoint.hpp writes and reads the checkpoint file.

#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include "mhdem/results.hpp"

namespace mhdem {

class Simulation;
class PoreFluidCoupling;
namespace fluid {
class GridSolver;
class LumpedUndrained;
class BoundaryPressure;
} // namespace fluid

// One archive type for both directions: io(archive, x) saves x or restores it in place, so the
// saved and the restored fields cannot drift apart. Raw bytes in host order (a checkpoint is
// resumed by the same build on the same machine: the code version is checked).
class Archive {
public:
  static Archive saver() { return Archive(); }
  static Archive loader(std::string_view bytes) { return Archive(bytes); }
  bool loading() const { return loading_; }
  std::string take() { return std::move(out_); }
  bool exhausted() const { return pos_ == in_.size(); }

  void bytes(void* p, std::size_t n) {
    if (!loading_) {
      out_.append(static_cast<const char*>(p), n);
      return;
    }
    if (n > in_.size() - pos_) throw std::runtime_error("checkpoint state is truncated");
    if (n) std::memcpy(p, in_.data() + pos_, n);
    pos_ += n;
  }

  template <class T> void operator()(T& v) {
    if constexpr (is_vector<T>::value) {
      using E = typename T::value_type;
      std::uint64_t n = v.size();
      bytes(&n, sizeof n);
      if (loading_) {
        if (n > in_.size() - pos_) throw std::runtime_error("checkpoint state is truncated");
        v.resize(static_cast<std::size_t>(n));
      }
      if constexpr (std::is_same_v<E, bool>) {
        for (std::size_t k = 0; k < v.size(); ++k) {
          std::uint8_t b = v[k] ? 1 : 0;
          bytes(&b, 1);
          v[k] = b != 0;
        }
      } else if constexpr (std::is_trivially_copyable_v<E>) {
        bytes(v.data(), v.size() * sizeof(E));
      } else {
        for (E& e : v) (*this)(e);
      }
    } else if constexpr (std::is_same_v<T, std::string>) {
      std::uint64_t n = v.size();
      bytes(&n, sizeof n);
      if (loading_) {
        if (n > in_.size() - pos_) throw std::runtime_error("checkpoint state is truncated");
        v.resize(static_cast<std::size_t>(n));
      }
      bytes(v.data(), v.size());
    } else {
      static_assert(std::is_trivially_copyable_v<T>, "no archive rule for this type");
      bytes(&v, sizeof v);
    }
  }

private:
  template <class T> struct is_vector : std::false_type {};
  template <class E, class A> struct is_vector<std::vector<E, A>> : std::true_type {};

  Archive() = default;
  explicit Archive(std::string_view in)
      : loading_(true)
      , in_(in) {}
  bool loading_ = false;
  std::string out_;
  std::string_view in_;
  std::size_t pos_ = 0;
};

// Friend of Simulation and of the fluid classes: every member that carries state from one step
// to the next (configuration-only members are rebuilt by constructing from the same scene).
struct CheckpointAccess {
  static void io(Archive& a, Simulation& s);
  static void io(Archive& a, PoreFluidCoupling& f);
  static void io(Archive& a, fluid::GridSolver& g);
  static void io(Archive& a, fluid::LumpedUndrained& l);
  static void io(Archive& a, fluid::BoundaryPressure& b);
};

void snapshot_state(Archive& a, Snapshot& s);

// A ResultSink in front of another: forwards every call and, when recording, appends it to a
// journal (begin() and finish() are forwarded, not journalled). replay() sends a journal to the
// inner sink and makes it this sink's journal, so later checkpoints hold the whole output.
class JournalSink final : public ResultSink {
public:
  JournalSink(ResultSink& inner, bool record)
      : inner_(inner)
      , record_(record) {}

  void begin(const std::string& resolved_config, const Provenance& provenance,
             const std::vector<SeriesChannel>& channels) override {
    inner_.begin(resolved_config, provenance, channels);
  }
  void append_series(const std::vector<double>& row) override;
  void write_snapshot(const Snapshot& snapshot) override;
  void set_summary(const std::string& key, double value) override;
  void write_table(const std::string& name, const std::vector<TableColumn>& columns) override;
  void finish() override { inner_.finish(); }

  const std::string& journal() const { return journal_; }
  void replay(const std::string& journal);

private:
  void append(Archive& a) { journal_ += a.take(); }
  ResultSink& inner_;
  bool record_;
  std::string journal_;
};

} // namespace mhdem
