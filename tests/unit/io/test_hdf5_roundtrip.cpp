// HDF5 results: Hdf5Writer -> reader round trip (bitwise), tables and summary values, atomic
// .partial/rename behaviour, error reporting of writer and reader, describe_result.

#include <H5Cpp.h>
#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <atomic>
#include <bit>
#include <cerrno>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <limits>
#include <optional>
#include <random>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "io/hdf5_reader.hpp"
#include "io/hdf5_writer.hpp"
#include "io/result_info.hpp"
#include "mhdem/errors.hpp"

namespace fs = std::filesystem;
using namespace mhdem;

namespace {

// Simulated full disk: while active, every pwrite() and fallocate() on one file (identified by
// device and inode) fails with ENOSPC, as on a full file system. Other files, including the
// anonymous memory file the writer redirects to after a failure, are unaffected.
std::atomic<bool> g_disk_full{false};
dev_t g_full_dev = 0;
ino_t g_full_ino = 0;

struct DiskFull {
  explicit DiskFull(const std::string& path) {
    struct stat st {};
    if (::stat(path.c_str(), &st) != 0) ADD_FAILURE() << "cannot stat " << path;
    g_full_dev = st.st_dev;
    g_full_ino = st.st_ino;
    g_disk_full = true;
  }
  ~DiskFull() { g_disk_full = false; }
  DiskFull(const DiskFull&) = delete;
  DiskFull& operator=(const DiskFull&) = delete;
};

bool is_full(int fd) {
  struct stat st {};
  return g_disk_full && ::fstat(fd, &st) == 0 && st.st_dev == g_full_dev && st.st_ino == g_full_ino;
}

} // namespace

// Override libc for the whole test binary: HDF5's sec2 driver writes with pwrite, and the writer
// reserves space with fallocate.
extern "C" ssize_t pwrite(int fd, const void* buf, size_t count, off_t offset) {
  if (is_full(fd)) {
    errno = ENOSPC;
    return -1;
  }
  return ::syscall(SYS_pwrite64, fd, buf, count, offset);
}
extern "C" int fallocate(int fd, int mode, off_t offset, off_t len) {
  if (is_full(fd)) {
    errno = ENOSPC;
    return -1;
  }
  return static_cast<int>(::syscall(SYS_fallocate, fd, mode, offset, len));
}

namespace {

class Hdf5Io : public ::testing::Test {
protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() / ("mhdem_test_io_hdf5_" + std::to_string(::getpid()) + "_" +
                                        info->test_suite_name() + "_" + info->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }
  std::string file(const std::string& name) const { return (dir_ / name).string(); }

  fs::path dir_;
};

const std::string kConfig =
    "name: round-trip\nseed: 7\n# UTF-8: \xc3\xa9\xe2\x9c\x93\nstages: []\n";

Provenance provenance() {
  Provenance p;
  p.code_version = "v1.2.3-4-gdeadbee-dirty";
  p.seed = std::numeric_limits<std::uint64_t>::max() - 12;
  p.threads = 3;
  p.start_time = "2025-06-07T08:09:10Z";
  p.host = "testhost";
  p.scene_file = "/some/scene.yaml";
  p.command_line = "mhdem run /some/scene.yaml --set seed=7";
  p.min_disks_per_thread = 700;
  return p;
}

const std::vector<SeriesChannel> kChannels = {
    {"time", "s", "simulated time"},
    {"porosity", "1", "void fraction"},
    {"force_top", "N", "top wall force"},
};

// Awkward doubles first (signed zero, NaN, infinities, subnormal, extremes), then random bits.
std::vector<double> values(std::size_t n, std::uint64_t seed) {
  std::vector<double> v = {-0.0,
                           std::numeric_limits<double>::quiet_NaN(),
                           std::numeric_limits<double>::infinity(),
                           -std::numeric_limits<double>::infinity(),
                           std::numeric_limits<double>::denorm_min(),
                           std::numeric_limits<double>::max(),
                           std::numeric_limits<double>::lowest(),
                           1e-300};
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  while (v.size() < n) v.push_back(u(rng));
  v.resize(n);
  return v;
}

std::vector<std::uint64_t> bits(const std::vector<double>& v) {
  std::vector<std::uint64_t> b;
  for (double x : v) b.push_back(std::bit_cast<std::uint64_t>(x));
  return b;
}
std::vector<std::uint64_t> bits(const std::array<double, kWallCount>& v) {
  return bits(std::vector<double>(v.begin(), v.end()));
}

// `np` particles, `nc` contacts (the last one with a wall), `nb` intact bonds (on contacts 0, 2, 4,
// ... as the bonded flags say) and an nx x ny fluid grid (none when 0 x 0).
Snapshot make_snapshot(std::size_t np, std::size_t nc, std::uint64_t seed, const std::string& label,
                       const std::string& stage, std::size_t nb = 0, int nx = 0, int ny = 0) {
  Snapshot s;
  s.label = label;
  s.stage = stage;
  s.time = 0.125 * static_cast<double>(seed);
  s.step = static_cast<std::int64_t>(seed) * 1000 + 7;
  auto& p = s.particles;
  for (std::size_t k = 0; k < np; ++k) p.id.push_back(static_cast<std::int64_t>(k * 3 + seed));
  std::uint64_t stream = seed * 100;
  for (auto* v : {&p.x, &p.y, &p.r, &p.vx, &p.vy, &p.omega, &p.fx, &p.fy, &p.torque})
    *v = values(np, ++stream);
  auto& c = s.contacts;
  for (std::size_t k = 0; k < nc; ++k) {
    c.i.push_back(static_cast<std::int64_t>(k));
    // the last contact is a disk-wall contact with the top wall
    c.j.push_back(k + 1 == nc ? -1 - kTop : static_cast<std::int64_t>(k + 1));
  }
  for (auto* v : {&c.fn, &c.fs, &c.moment, &c.overlap, &c.nx, &c.ny}) *v = values(nc, ++stream);
  for (std::size_t k = 0; k < nc; ++k)
    c.bonded.push_back(k % 2 == 0 && k / 2 < nb && k + 1 < nc ? 1 : 0);
  auto& b = s.bonds;
  for (std::size_t k = 0; k < nb; ++k) {
    b.i.push_back(static_cast<std::int64_t>(2 * k));
    b.j.push_back(static_cast<std::int64_t>(2 * k + 1));
  }
  for (auto* v : {&b.fn, &b.fs, &b.moment, &b.width, &b.thickness, &b.normal_strain_rate,
                  &b.shear_strain_rate})
    *v = values(nb, ++stream);
  s.fluid.nx = nx;
  s.fluid.ny = ny;
  const auto cells = static_cast<std::size_t>(nx) * static_cast<std::size_t>(ny);
  s.fluid.pressure = values(cells, ++stream);
  s.fluid.porosity = values(cells, ++stream);
  for (int w = 0; w < kWallCount; ++w) {
    s.walls.position[w] = 0.1 * w + 0.01 * static_cast<double>(seed);
    s.walls.velocity[w] = -0.5 * w;
    s.walls.force[w] = 1000.0 + w;
  }
  return s;
}

void expect_same(const Snapshot& a, const Snapshot& b) {
  EXPECT_EQ(a.label, b.label);
  EXPECT_EQ(a.stage, b.stage);
  EXPECT_EQ(std::bit_cast<std::uint64_t>(a.time), std::bit_cast<std::uint64_t>(b.time));
  EXPECT_EQ(a.step, b.step);
  EXPECT_EQ(a.particles.id, b.particles.id);
  EXPECT_EQ(bits(a.particles.x), bits(b.particles.x));
  EXPECT_EQ(bits(a.particles.y), bits(b.particles.y));
  EXPECT_EQ(bits(a.particles.r), bits(b.particles.r));
  EXPECT_EQ(bits(a.particles.vx), bits(b.particles.vx));
  EXPECT_EQ(bits(a.particles.vy), bits(b.particles.vy));
  EXPECT_EQ(bits(a.particles.omega), bits(b.particles.omega));
  EXPECT_EQ(bits(a.particles.fx), bits(b.particles.fx));
  EXPECT_EQ(bits(a.particles.fy), bits(b.particles.fy));
  EXPECT_EQ(bits(a.particles.torque), bits(b.particles.torque));
  EXPECT_EQ(a.contacts.i, b.contacts.i);
  EXPECT_EQ(a.contacts.j, b.contacts.j);
  EXPECT_EQ(bits(a.contacts.fn), bits(b.contacts.fn));
  EXPECT_EQ(bits(a.contacts.fs), bits(b.contacts.fs));
  EXPECT_EQ(bits(a.contacts.moment), bits(b.contacts.moment));
  EXPECT_EQ(bits(a.contacts.overlap), bits(b.contacts.overlap));
  EXPECT_EQ(bits(a.contacts.nx), bits(b.contacts.nx));
  EXPECT_EQ(bits(a.contacts.ny), bits(b.contacts.ny));
  EXPECT_EQ(a.contacts.bonded, b.contacts.bonded);
  EXPECT_EQ(a.bonds.i, b.bonds.i);
  EXPECT_EQ(a.bonds.j, b.bonds.j);
  EXPECT_EQ(bits(a.bonds.fn), bits(b.bonds.fn));
  EXPECT_EQ(bits(a.bonds.fs), bits(b.bonds.fs));
  EXPECT_EQ(bits(a.bonds.moment), bits(b.bonds.moment));
  EXPECT_EQ(bits(a.bonds.width), bits(b.bonds.width));
  EXPECT_EQ(bits(a.bonds.thickness), bits(b.bonds.thickness));
  EXPECT_EQ(bits(a.bonds.normal_strain_rate), bits(b.bonds.normal_strain_rate));
  EXPECT_EQ(bits(a.bonds.shear_strain_rate), bits(b.bonds.shear_strain_rate));
  EXPECT_EQ(a.fluid.nx, b.fluid.nx);
  EXPECT_EQ(a.fluid.ny, b.fluid.ny);
  EXPECT_EQ(bits(a.fluid.pressure), bits(b.fluid.pressure));
  EXPECT_EQ(bits(a.fluid.porosity), bits(b.fluid.porosity));
  EXPECT_EQ(bits(a.walls.position), bits(b.walls.position));
  EXPECT_EQ(bits(a.walls.velocity), bits(b.walls.velocity));
  EXPECT_EQ(bits(a.walls.force), bits(b.walls.force));
}

std::string string_attribute(const H5::H5Object& obj, const std::string& name) {
  const H5::Attribute a = obj.openAttribute(name);
  std::string v;
  a.read(a.getStrType(), v);
  return v;
}

// Writes a minimal valid result (no series rows, one snapshot) to `path`.
void write_small(const std::string& path, const std::string& config = kConfig) {
  io::Hdf5Writer w(path);
  w.begin(config, provenance(), kChannels);
  w.append_series({1.0, 2.0, 3.0});
  w.write_snapshot(make_snapshot(2, 1, 1, "start", ""));
  w.finish();
}

template <class F> std::string config_error_message(F&& f) {
  try {
    f();
  } catch (const ConfigError& e) {
    return e.what();
  } catch (const std::exception& e) {
    return std::string("wrong exception type: ") + e.what();
  }
  return "no exception";
}

template <class F> std::string run_error_message(F&& f) {
  try {
    f();
  } catch (const RunError& e) {
    return e.what();
  } catch (const std::exception& e) {
    return std::string("wrong exception type: ") + e.what();
  }
  return "no exception";
}

// The /cycles table of a cyclic stage (docs/output-schema.md), `rows` rows of awkward doubles.
std::vector<TableColumn> cycles_table(std::size_t rows) {
  const std::vector<std::pair<const char*, const char*>> names = {
      {"cycle", "1"}, {"q_max", "Pa"}, {"q_min", "Pa"},   {"eps_max", "1"},    {"eps_min", "1"},
      {"E_d", "Pa"},  {"A_L", "Pa"},   {"lambda_d", "1"}, {"start_time", "s"}, {"end_time", "s"}};
  std::vector<TableColumn> columns;
  std::uint64_t seed = 50;
  for (const auto& [name, unit] : names)
    columns.push_back(
        {name, unit, std::string("the ") + name + " of each cycle", values(rows, ++seed)});
  return columns;
}

void expect_same(const std::vector<TableColumn>& a, const std::vector<TableColumn>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t k = 0; k < a.size(); ++k) {
    EXPECT_EQ(a[k].name, b[k].name) << k;
    EXPECT_EQ(a[k].unit, b[k].unit) << k;
    EXPECT_EQ(a[k].description, b[k].description) << k;
    EXPECT_EQ(bits(a[k].values), bits(b[k].values)) << a[k].name;
  }
}

#define EXPECT_ONE_LINE_NAMING(message, path)                                                      \
  do {                                                                                             \
    const std::string m_ = (message);                                                              \
    EXPECT_NE(m_.find(path), std::string::npos) << m_;                                             \
    EXPECT_EQ(m_.find('\n'), std::string::npos) << m_;                                             \
    EXPECT_EQ(m_.find("wrong exception type"), std::string::npos) << m_;                           \
    EXPECT_NE(m_, "no exception");                                                                 \
  } while (0)

// ---------------------------------------------------------------------------------------------
// Round trip

TEST_F(Hdf5Io, RoundTripIsBitwiseExact) {
  const std::string path = file("run.h5");
  constexpr std::size_t kRows = 1500;
  const std::vector<std::vector<double>> columns = {values(kRows, 1), values(kRows, 2),
                                                    values(kRows, 3)};
  const Snapshot s0 = make_snapshot(5, 3, 1, "start", "");
  const Snapshot s1 = make_snapshot(7, 4, 2, "end:compress", "compress");
  {
    io::Hdf5Writer w(path);
    w.begin(kConfig, provenance(), kChannels);
    for (std::size_t k = 0; k < kRows; ++k)
      w.append_series({columns[0][k], columns[1][k], columns[2][k]});
    w.write_snapshot(s0);
    w.write_snapshot(s1);
    w.set_summary("porosity", 0.1875);
    w.set_summary("overwritten", 1.0);
    w.set_summary("unbalanced_force_ratio", std::numeric_limits<double>::denorm_min());
    w.set_summary("overwritten", -2.5);
    w.finish();
  }

  EXPECT_EQ(io::read_config_text(path), kConfig);
  for (std::size_t c = 0; c < kChannels.size(); ++c)
    EXPECT_EQ(bits(io::read_series(path, kChannels[c].name)), bits(columns[c])) << c;

  ASSERT_EQ(io::snapshot_count(path), 2);
  expect_same(io::read_snapshot(path, 0), s0);
  expect_same(io::read_snapshot(path, 1), s1);
  expect_same(io::read_snapshot(path, -1), s1);

  const InitialParticles p = io::read_snapshot_particles(path, 0);
  EXPECT_EQ(bits(p.x), bits(s0.particles.x));
  EXPECT_EQ(bits(p.y), bits(s0.particles.y));
  EXPECT_EQ(bits(p.r), bits(s0.particles.r));
  EXPECT_EQ(bits(p.vx), bits(s0.particles.vx));
  EXPECT_EQ(bits(p.vy), bits(s0.particles.vy));
  EXPECT_EQ(bits(p.omega), bits(s0.particles.omega));
  EXPECT_EQ(io::read_snapshot_particles(path, -1).size(), 7u);

  // Provenance, root and summary attributes (not exposed by the reader API): read directly.
  const H5::H5File f(path, H5F_ACC_RDONLY);
  EXPECT_EQ(string_attribute(f, "format"), "mhdem-result");
  int version = 0;
  f.openAttribute("format_version").read(H5::PredType::NATIVE_INT, &version);
  EXPECT_EQ(version, 1);
  const H5::Group prov = f.openGroup("provenance");
  const Provenance expected = provenance();
  EXPECT_EQ(string_attribute(prov, "code_version"), expected.code_version);
  EXPECT_EQ(string_attribute(prov, "start_time"), expected.start_time);
  EXPECT_EQ(string_attribute(prov, "host"), expected.host);
  EXPECT_EQ(string_attribute(prov, "scene_file"), expected.scene_file);
  EXPECT_EQ(string_attribute(prov, "command_line"), expected.command_line);
  std::uint64_t seed = 0;
  prov.openAttribute("seed").read(H5::PredType::NATIVE_UINT64, &seed);
  EXPECT_EQ(seed, expected.seed);
  int threads = 0;
  prov.openAttribute("threads").read(H5::PredType::NATIVE_INT, &threads);
  EXPECT_EQ(threads, expected.threads);
  std::int64_t min_disks = 0;
  prov.openAttribute("min_disks_per_thread").read(H5::PredType::NATIVE_INT64, &min_disks);
  EXPECT_EQ(min_disks, 700);

  const H5::Group summary = f.openGroup("summary");
  EXPECT_EQ(summary.getNumAttrs(), 3);
  const auto summary_value = [&](const char* key) {
    double v = 0.0;
    summary.openAttribute(key).read(H5::PredType::NATIVE_DOUBLE, &v);
    return std::bit_cast<std::uint64_t>(v);
  };
  EXPECT_EQ(summary_value("porosity"), std::bit_cast<std::uint64_t>(0.1875));
  EXPECT_EQ(summary_value("overwritten"), std::bit_cast<std::uint64_t>(-2.5));
  EXPECT_EQ(summary_value("unbalanced_force_ratio"),
            std::bit_cast<std::uint64_t>(std::numeric_limits<double>::denorm_min()));

  // Units and compression of a series dataset.
  const H5::DataSet time = f.openDataSet("series/time");
  EXPECT_EQ(string_attribute(time, "unit"), "s");
  EXPECT_EQ(string_attribute(time, "description"), "simulated time");
  const H5::DSetCreatPropList dcpl = time.getCreatePlist();
  hsize_t chunk = 0;
  ASSERT_EQ(dcpl.getLayout(), H5D_CHUNKED);
  dcpl.getChunk(1, &chunk);
  EXPECT_EQ(chunk, 1024u);
  EXPECT_TRUE(dcpl.allFiltersAvail());
  EXPECT_EQ(dcpl.getNfilters(), 2);
  hsize_t dims = 0, maxdims = 0;
  time.getSpace().getSimpleExtentDims(&dims, &maxdims);
  EXPECT_EQ(dims, kRows);
  EXPECT_EQ(maxdims, H5S_UNLIMITED);
}

TEST_F(Hdf5Io, TableRoundTripIsBitwiseExact) {
  const std::string path = file("run.h5");
  const std::vector<TableColumn> cycles = cycles_table(70000); // > one 65536-value chunk
  const std::vector<TableColumn> other = {{"b", "m", "", {1.0, 2.0}}, {"a", "N", "x", {3.0, 4.0}}};
  {
    io::Hdf5Writer w(path);
    w.begin(kConfig, provenance(), kChannels);
    w.write_snapshot(make_snapshot(2, 1, 1, "start", ""));
    w.write_table("cycles", cycles);
    w.write_table("other", other);
    w.finish();
  }
  expect_same(io::read_table(path, "cycles"), cycles);
  expect_same(io::read_table(path, "other"), other); // stored order, not alphabetical
  EXPECT_EQ(io::table_names(path), (std::vector<std::string>{"cycles", "other"}));
  EXPECT_EQ(io::snapshot_count(path), 1);

  const H5::H5File f(path, H5F_ACC_RDONLY);
  const H5::Group g = f.openGroup("cycles");
  EXPECT_EQ(string_attribute(g, "columns"),
            "cycle,q_max,q_min,eps_max,eps_min,E_d,A_L,lambda_d,start_time,end_time");
  std::int64_t rows = 0;
  const H5::Attribute rows_attr = g.openAttribute("rows");
  EXPECT_EQ(rows_attr.getTypeClass(), H5T_INTEGER);
  rows_attr.read(H5::PredType::NATIVE_INT64, &rows);
  EXPECT_EQ(rows, 70000);
  const H5::DataSet q_max = f.openDataSet("cycles/q_max");
  EXPECT_EQ(string_attribute(q_max, "unit"), "Pa");
  EXPECT_EQ(string_attribute(q_max, "description"), "the q_max of each cycle");
  EXPECT_EQ(q_max.getDataType(), H5::PredType::IEEE_F64LE);
  const H5::DSetCreatPropList dcpl = q_max.getCreatePlist();
  ASSERT_EQ(dcpl.getLayout(), H5D_CHUNKED);
  hsize_t chunk = 0;
  dcpl.getChunk(1, &chunk);
  EXPECT_EQ(chunk, 65536u);
  EXPECT_EQ(dcpl.getNfilters(), 2);
  // Columns in creation order (h5py iterates them in the table's order).
  ASSERT_EQ(g.getNumObjs(), 10u);
  for (hsize_t k = 0; k < 10; ++k) {
    char name[32] = {};
    H5Lget_name_by_idx(g.getId(), ".", H5_INDEX_CRT_ORDER, H5_ITER_INC, k, name, sizeof name,
                       H5P_DEFAULT);
    EXPECT_EQ(name, cycles[k].name) << k;
  }
}

TEST_F(Hdf5Io, EmptyTableIsWrittenAsZeroLengthDatasets) {
  const std::string path = file("run.h5");
  const std::vector<TableColumn> cycles = cycles_table(0);
  {
    io::Hdf5Writer w(path);
    w.begin(kConfig, provenance(), kChannels);
    w.write_table("cycles", cycles);
    w.finish();
  }
  const std::vector<TableColumn> back = io::read_table(path, "cycles");
  expect_same(back, cycles);
  ASSERT_EQ(back.size(), 10u);
  const H5::H5File f(path, H5F_ACC_RDONLY);
  const H5::DataSet ds = f.openDataSet("cycles/cycle");
  EXPECT_EQ(ds.getSpace().getSimpleExtentNpoints(), 0);
  EXPECT_EQ(string_attribute(ds, "unit"), "1");
  std::int64_t rows = -1;
  f.openGroup("cycles").openAttribute("rows").read(H5::PredType::NATIVE_INT64, &rows);
  EXPECT_EQ(rows, 0);
}

TEST_F(Hdf5Io, SummaryValuesAreReadBack) {
  const std::string path = file("run.h5");
  {
    io::Hdf5Writer w(path);
    w.begin(kConfig, provenance(), kChannels);
    w.set_summary("q_f", 123456.789);
    w.set_summary("q_f_strain", std::numeric_limits<double>::denorm_min());
    w.set_summary("q_f", -0.0); // overwritten
    w.finish();
  }
  EXPECT_EQ(std::bit_cast<std::uint64_t>(io::read_summary(path, "q_f")),
            std::bit_cast<std::uint64_t>(-0.0));
  EXPECT_EQ(std::bit_cast<std::uint64_t>(io::read_summary(path, "q_f_strain")),
            std::bit_cast<std::uint64_t>(std::numeric_limits<double>::denorm_min()));
  EXPECT_TRUE(io::has_summary(path, "q_f"));
  EXPECT_TRUE(io::has_summary(path, "q_f_strain"));
  EXPECT_FALSE(io::has_summary(path, "steps"));
  EXPECT_FALSE(io::has_summary(path, ""));
}

TEST_F(Hdf5Io, SeriesRowsAreWrittenInBlocksOf512) {
  const std::string path = file("run.h5");
  const std::string partial = path + ".partial";
  io::Hdf5Writer w(path);
  w.begin(kConfig, provenance(), kChannels);
  const auto rows_in_file = [&] { return io::read_series(partial, "porosity").size(); };
  for (int k = 0; k < 511; ++k) w.append_series({1.0 * k, 2.0 * k, 3.0 * k});
  EXPECT_EQ(rows_in_file(), 0u);
  w.append_series({511.0, 1022.0, 1533.0});
  EXPECT_EQ(rows_in_file(), 512u);
  for (int k = 512; k < 1500; ++k) w.append_series({1.0 * k, 2.0 * k, 3.0 * k});
  EXPECT_EQ(rows_in_file(), 1024u);
  w.finish();
  const std::vector<double> porosity = io::read_series(path, "porosity");
  ASSERT_EQ(porosity.size(), 1500u);
  for (int k = 0; k < 1500; ++k) EXPECT_EQ(porosity[k], 2.0 * k);
}

TEST_F(Hdf5Io, EmptySnapshotAndNoSeriesRoundTrip) {
  const std::string path = file("empty.h5");
  Snapshot empty;
  empty.label = "start";
  {
    io::Hdf5Writer w(path);
    w.begin("", Provenance{}, {});
    w.append_series({});
    w.write_snapshot(empty);
    w.finish();
  }
  EXPECT_EQ(io::read_config_text(path), "");
  EXPECT_EQ(io::snapshot_count(path), 1);
  expect_same(io::read_snapshot(path, -1), empty);
  EXPECT_EQ(io::read_snapshot_particles(path, 0).size(), 0u);
  // Empty arrays exist as empty datasets, with their unit.
  const H5::H5File f(path, H5F_ACC_RDONLY);
  for (const char* name :
       {"snapshots/0/particles/x", "snapshots/0/contacts/j", "snapshots/0/contacts/bonded",
        "snapshots/0/bonds/i", "snapshots/0/bonds/shear_strain_rate"}) {
    const H5::DataSet ds = f.openDataSet(name);
    EXPECT_EQ(ds.getSpace().getSimpleExtentNpoints(), 0) << name;
    EXPECT_TRUE(ds.attrExists("unit")) << name;
  }
  EXPECT_FALSE(f.nameExists("snapshots/0/fluid"));
}

// ---------------------------------------------------------------------------------------------
// MH bonds and the pore-fluid grid

TEST_F(Hdf5Io, BondsBondedFlagsAndFluidGridRoundTripExactly) {
  const std::string path = file("run.h5");
  const Snapshot s0 = make_snapshot(8, 6, 1, "start", "", 3, 3, 4); // 3 bonds, nx = 3, ny = 4
  const Snapshot s1 = make_snapshot(8, 5, 2, "end", "cyclic", 2, 3, 4);
  {
    io::Hdf5Writer w(path);
    w.begin(kConfig, provenance(), kChannels);
    w.write_snapshot(s0);
    w.write_snapshot(s1);
    w.finish();
  }
  ASSERT_EQ(io::snapshot_count(path), 2);
  const Snapshot r0 = io::read_snapshot(path, 0);
  expect_same(r0, s0);
  expect_same(io::read_snapshot(path, -1), s1);
  EXPECT_EQ(r0.contacts.bonded, (std::vector<std::int8_t>{1, 0, 1, 0, 1, 0}));
  EXPECT_EQ(r0.bonds.i, (std::vector<std::int64_t>{0, 2, 4}));
  EXPECT_EQ(r0.bonds.j, (std::vector<std::int64_t>{1, 3, 5}));
  EXPECT_EQ(r0.fluid.nx, 3);
  EXPECT_EQ(r0.fluid.ny, 4);
  EXPECT_EQ(r0.fluid.pressure.size(), 12u);
  EXPECT_EQ(r0.fluid.porosity.size(), 12u);

  const H5::H5File f(path, H5F_ACC_RDONLY);
  const H5::DataSet bonded = f.openDataSet("snapshots/0/contacts/bonded");
  EXPECT_EQ(bonded.getDataType(), H5::PredType::STD_I8LE);
  EXPECT_EQ(string_attribute(bonded, "unit"), "1");

  const std::vector<std::pair<const char*, const char*>> bond_units = {
      {"i", "1"},
      {"j", "1"},
      {"fn", "N"},
      {"fs", "N"},
      {"moment", "N*m"},
      {"width", "m"},
      {"thickness", "m"},
      {"normal_strain_rate", "1/s"},
      {"shear_strain_rate", "1/s"}};
  const H5::Group bonds = f.openGroup("snapshots/0/bonds");
  EXPECT_EQ(bonds.getNumObjs(), bond_units.size());
  for (const auto& [name, unit] : bond_units) {
    const H5::DataSet ds = bonds.openDataSet(name);
    EXPECT_EQ(string_attribute(ds, "unit"), unit) << name;
    EXPECT_EQ(ds.getSpace().getSimpleExtentNpoints(), 3) << name;
    const bool integer = std::string(name) == "i" || std::string(name) == "j";
    EXPECT_EQ(ds.getDataType(), integer ? H5::PredType::STD_I64LE : H5::PredType::IEEE_F64LE)
        << name;
    EXPECT_EQ(ds.getCreatePlist().getNfilters(), 2) << name;
  }

  // Grid: attributes nx, ny; datasets of shape (ny, nx), element [iy][ix] = cell iy * nx + ix.
  const H5::Group fluid = f.openGroup("snapshots/0/fluid");
  for (const auto& [name, expected] : {std::pair{"nx", 3}, {"ny", 4}}) {
    const H5::Attribute a = fluid.openAttribute(name);
    EXPECT_EQ(a.getTypeClass(), H5T_INTEGER) << name;
    std::int64_t v = 0;
    a.read(H5::PredType::NATIVE_INT64, &v);
    EXPECT_EQ(v, expected) << name;
  }
  for (const auto& [name, unit, cells] :
       {std::tuple{"pressure", "Pa", &s0.fluid.pressure}, {"porosity", "1", &s0.fluid.porosity}}) {
    const H5::DataSet ds = fluid.openDataSet(name);
    EXPECT_EQ(string_attribute(ds, "unit"), unit) << name;
    EXPECT_EQ(ds.getDataType(), H5::PredType::IEEE_F64LE) << name;
    const H5::DataSpace space = ds.getSpace();
    ASSERT_EQ(space.getSimpleExtentNdims(), 2) << name;
    hsize_t dims[2] = {};
    space.getSimpleExtentDims(dims);
    EXPECT_EQ(dims[0], 4u) << name;
    EXPECT_EQ(dims[1], 3u) << name;
    const H5::DSetCreatPropList dcpl = ds.getCreatePlist();
    ASSERT_EQ(dcpl.getLayout(), H5D_CHUNKED) << name;
    hsize_t chunk[2] = {};
    dcpl.getChunk(2, chunk);
    EXPECT_EQ(chunk[0], 4u) << name;
    EXPECT_EQ(chunk[1], 3u) << name;
    EXPECT_EQ(dcpl.getNfilters(), 2) << name;
    double grid[4][3] = {};
    ds.read(&grid[0][0], H5::PredType::NATIVE_DOUBLE);
    for (int iy = 0; iy < 4; ++iy)
      for (int ix = 0; ix < 3; ++ix)
        EXPECT_EQ(std::bit_cast<std::uint64_t>(grid[iy][ix]),
                  std::bit_cast<std::uint64_t>((*cells)[static_cast<std::size_t>(iy * 3 + ix)]))
            << name << " [" << iy << "][" << ix << "]";
  }

  const std::string text = io::describe_result(path);
  for (const char* expected : {"8 particles  6 contacts  3 bonds  fluid 3 x 4 cells\n",
                               "8 particles  5 contacts  2 bonds  fluid 3 x 4 cells\n"})
    EXPECT_NE(text.find(expected), std::string::npos) << "missing: " << expected << "\n" << text;
}

TEST_F(Hdf5Io, SnapshotWithoutFluidWritesNoFluidGroup) {
  const std::string path = file("run.h5");
  const Snapshot s0 = make_snapshot(4, 3, 1, "start", "", 1); // no grid (0 x 0)
  Snapshot s1 = make_snapshot(4, 3, 2, "end", "hold");
  s1.fluid.nx = 5; // 5 x 0: no cells either
  {
    io::Hdf5Writer w(path);
    w.begin(kConfig, provenance(), kChannels);
    w.write_snapshot(s0);
    w.write_snapshot(s1);
    w.finish();
  }
  expect_same(io::read_snapshot(path, 0), s0);
  const Snapshot r1 = io::read_snapshot(path, 1);
  EXPECT_EQ(r1.fluid.nx, 0); // read back as 0 x 0
  EXPECT_EQ(r1.fluid.ny, 0);
  EXPECT_TRUE(r1.fluid.pressure.empty());
  EXPECT_TRUE(r1.fluid.porosity.empty());
  EXPECT_TRUE(r1.bonds.i.empty());
  EXPECT_EQ(r1.contacts.bonded, (std::vector<std::int8_t>{0, 0, 0}));

  const H5::H5File f(path, H5F_ACC_RDONLY);
  EXPECT_FALSE(f.nameExists("snapshots/0/fluid"));
  EXPECT_FALSE(f.nameExists("snapshots/1/fluid"));
  // Bonds are always written: no intact bonds is a group of empty datasets with their units.
  const H5::DataSet width = f.openDataSet("snapshots/1/bonds/width");
  EXPECT_EQ(width.getSpace().getSimpleExtentNpoints(), 0);
  EXPECT_EQ(string_attribute(width, "unit"), "m");
  EXPECT_EQ(width.getCreatePlist().getLayout(), H5D_CONTIGUOUS);

  const std::string text = io::describe_result(path);
  EXPECT_NE(text.find("4 particles  3 contacts  1 bonds\n"), std::string::npos) << text;
  EXPECT_NE(text.find("4 particles  3 contacts  0 bonds\n"), std::string::npos) << text;
}

TEST_F(Hdf5Io, MismatchedBondAndFluidArraysAreRunErrorsAndWriteNothing) {
  const std::string path = file("run.h5");
  const std::string partial = path + ".partial";
  io::Hdf5Writer w(path);
  w.begin(kConfig, provenance(), kChannels);
  const Snapshot good = make_snapshot(6, 4, 1, "start", "", 2, 3, 4);
  const auto error = [&](auto spoil) {
    Snapshot bad = good;
    spoil(bad);
    const std::string m = run_error_message([&] { w.write_snapshot(bad); });
    EXPECT_ONE_LINE_NAMING(m, path);
    // Nothing was written: no (half-written) snapshot group, the count unchanged.
    const H5::H5File f(partial, H5F_ACC_RDONLY);
    EXPECT_FALSE(f.nameExists("snapshots/0")) << m;
    EXPECT_EQ(io::snapshot_count(partial), 0) << m;
    return m;
  };
  const std::string prefix = path + ": /snapshots/0 (start): ";
  EXPECT_EQ(error([](Snapshot& s) { s.bonds.width.pop_back(); }),
            prefix + "bonds.width: expected 2 values (as bonds.i), got 1");
  EXPECT_EQ(error([](Snapshot& s) { s.bonds.j.push_back(9); }),
            prefix + "bonds.j: expected 2 values (as bonds.i), got 3");
  EXPECT_EQ(error([](Snapshot& s) { s.bonds.shear_strain_rate.clear(); }),
            prefix + "bonds.shear_strain_rate: expected 2 values (as bonds.i), got 0");
  EXPECT_EQ(error([](Snapshot& s) { s.bonds.i.pop_back(); }),
            prefix + "bonds.j: expected 1 values (as bonds.i), got 2");
  EXPECT_EQ(error([](Snapshot& s) { s.contacts.bonded.pop_back(); }),
            prefix + "contacts.bonded: expected 4 values (as contacts.i), got 3");
  EXPECT_EQ(error([](Snapshot& s) { s.contacts.bonded[1] = 2; }),
            prefix + "contacts.bonded[1]: expected 0 or 1, got 2");
  EXPECT_EQ(error([](Snapshot& s) { s.fluid.pressure.pop_back(); }),
            prefix + "fluid.pressure: expected 12 values (as fluid.nx x fluid.ny = 3 x 4), got 11");
  EXPECT_EQ(error([](Snapshot& s) { s.fluid.porosity.push_back(0.5); }),
            prefix + "fluid.porosity: expected 12 values (as fluid.nx x fluid.ny = 3 x 4), got 13");
  EXPECT_EQ(error([](Snapshot& s) { s.fluid.nx = 4; }),
            prefix + "fluid.pressure: expected 16 values (as fluid.nx x fluid.ny = 4 x 4), got 12");
  EXPECT_EQ(error([](Snapshot& s) { s.fluid.nx = 0; }),
            prefix + "fluid.pressure: expected 0 values (as fluid.nx x fluid.ny = 0 x 4), got 12");
  EXPECT_EQ(error([](Snapshot& s) { s.fluid.ny = -4; }),
            prefix + "fluid.ny: expected a cell count >= 0, got -4");

  // The writer carries on.
  w.write_snapshot(good);
  w.finish();
  EXPECT_EQ(io::snapshot_count(path), 1);
  expect_same(io::read_snapshot(path, 0), good);
}

// A file of the schema before bonds and the fluid grid: no contacts/bonded, no bonds group.
TEST_F(Hdf5Io, FileWithoutBondsOrBondedFlagsReads) {
  const std::string path = file("old.h5");
  const Snapshot s = make_snapshot(5, 3, 1, "start", "", 1);
  {
    io::Hdf5Writer w(path);
    w.begin(kConfig, provenance(), kChannels);
    w.write_snapshot(s);
    w.finish();
  }
  {
    H5::H5File f(path, H5F_ACC_RDWR);
    f.unlink("snapshots/0/bonds");
    f.unlink("snapshots/0/contacts/bonded");
  }
  const Snapshot r = io::read_snapshot(path, 0);
  Snapshot expected = s;
  expected.contacts.bonded.clear();
  expected.bonds = BondSnapshot{};
  expect_same(r, expected);
  EXPECT_TRUE(r.contacts.bonded.empty());
  EXPECT_TRUE(r.bonds.i.empty()); // zero bonds
  EXPECT_EQ(r.fluid.nx, 0);
  EXPECT_EQ(io::read_snapshot_particles(path, -1).size(), 5u);
  const std::string text = io::describe_result(path);
  EXPECT_NE(text.find("5 particles  3 contacts\n"), std::string::npos) << text;
  EXPECT_EQ(text.find("bonds"), std::string::npos) << text;
}

TEST_F(Hdf5Io, DamagedFluidGridIsAConfigError) {
  const std::string path = file("run.h5");
  {
    io::Hdf5Writer w(path);
    w.begin(kConfig, provenance(), kChannels);
    w.write_snapshot(make_snapshot(4, 3, 1, "start", "", 1, 3, 4));
    w.finish();
  }
  const auto set_nx = [&](std::int64_t nx) {
    H5::H5File f(path, H5F_ACC_RDWR);
    f.openGroup("snapshots/0/fluid").openAttribute("nx").write(H5::PredType::NATIVE_INT64, &nx);
  };
  set_nx(4);
  EXPECT_EQ(config_error_message([&] { io::read_snapshot(path, 0); }),
            path + ": /snapshots/0/fluid/pressure: expected a 2-D float64 dataset of shape (4, 4) "
                   "(as /snapshots/0/fluid@ny, @nx), got shape (4, 3)");
  set_nx(0);
  EXPECT_EQ(config_error_message([&] { io::read_snapshot(path, 0); }),
            path + ": /snapshots/0/fluid@nx: expected a cell count >= 1 (a grid with cells), "
                   "got 0");
  {
    H5::H5File f(path, H5F_ACC_RDWR);
    f.unlink("snapshots/0/bonds/fs");
  }
  set_nx(3);
  EXPECT_EQ(config_error_message([&] { io::read_snapshot(path, 0); }),
            path + ": /snapshots/0/bonds/fs: expected a dataset, got none");
}

// /bond_breaks of a run in which no bond broke: a table of zero rows.
TEST_F(Hdf5Io, BondBreaksTableWithoutRowsRoundTrips) {
  const std::string path = file("run.h5");
  const std::vector<TableColumn> breaks = {
      {"id_i", "1", "particle id i", {}},
      {"id_j", "1", "particle id j", {}},
      {"type", "1", "1 tension, 2 compression, 3 shear_rolling", {}},
      {"x", "m", "bond centre x", {}},
      {"y", "m", "bond centre y", {}},
      {"time", "s", "simulated time", {}},
      {"step", "1", "step", {}},
      {"normal_force", "N", "F_n^b", {}},
      {"shear_force", "N", "F_s^b", {}},
      {"moment", "N*m", "M^b", {}}};
  {
    io::Hdf5Writer w(path);
    w.begin(kConfig, provenance(), kChannels);
    w.write_snapshot(make_snapshot(2, 1, 1, "start", ""));
    w.write_table("bond_breaks", breaks);
    w.finish();
  }
  expect_same(io::read_table(path, "bond_breaks"), breaks);
  EXPECT_EQ(io::table_names(path), std::vector<std::string>{"bond_breaks"});
  const H5::H5File f(path, H5F_ACC_RDONLY);
  const H5::Group g = f.openGroup("bond_breaks");
  std::int64_t rows = -1;
  g.openAttribute("rows").read(H5::PredType::NATIVE_INT64, &rows);
  EXPECT_EQ(rows, 0);
  EXPECT_EQ(string_attribute(g, "columns"),
            "id_i,id_j,type,x,y,time,step,normal_force,shear_force,moment");
  EXPECT_EQ(g.getNumObjs(), 10u);
  EXPECT_NE(io::describe_result(path).find("bond_breaks: 0 rows, 10 columns"), std::string::npos);

  const std::string without = file("without.h5");
  write_small(without);
  EXPECT_EQ(config_error_message([&] { io::read_table(without, "bond_breaks"); }),
            without + ": /bond_breaks: expected a table bond_breaks (a run whose scene declares "
                      "the bonds effect writes it), got none");
}

TEST_F(Hdf5Io, DescribeResultSummarisesTheFile) {
  const std::string path = file("run.h5");
  {
    io::Hdf5Writer w(path);
    w.begin(kConfig, provenance(), kChannels);
    for (int k = 0; k < 10; ++k) w.append_series({0.5 * k, 0.25, -1.0 * k});
    w.write_snapshot(make_snapshot(5, 3, 1, "start", ""));
    w.write_snapshot(make_snapshot(7, 4, 2, "end:compress", "compress"));
    w.set_summary("porosity", 0.1875);
    w.write_table("cycles", {{"cycle", "1", "cycle number", {1.0, 2.0, 3.0}},
                             {"q_max", "Pa", "peak deviator stress", {5.0, 6.0, 7.0}}});
    w.finish();
  }
  const std::string text = io::describe_result(path);
  for (const char* expected :
       {"name:         round-trip", "code version: v1.2.3-4-gdeadbee-dirty",
        "seed:         18446744073709551603", "threads:      3",
        "start time:   2025-06-07T08:09:10Z", "host:         testhost",
        "series: 3 channels, 10 rows",
        "  time       [s]  10 rows  first 0     last 4.5   simulated time\n",
        "  porosity   [1]  10 rows  first 0.25  last 0.25  void fraction\n",
        "  force_top  [N]  10 rows  first -0    last -9    top wall force\n", "snapshots: 2",
        "0  label start         stage -         time 0.125 s  step 1007  5 particles  3 contacts",
        "1  label end:compress  stage compress  time 0.25 s   step 2007  7 particles  4 contacts",
        "tables: 1\n  cycles: 3 rows, 2 columns\n    cycle  [1]   cycle number\n"
        "    q_max  [Pa]  peak deviator stress\n",
        "summary: 1 value", "  porosity  0.1875"})
    EXPECT_NE(text.find(expected), std::string::npos) << "missing: " << expected << "\n" << text;
  // Series in the order given to begin(), not alphabetical.
  EXPECT_LT(text.find("time "), text.find("porosity "));
  EXPECT_LT(text.find("porosity "), text.find("force_top "));
}

TEST_F(Hdf5Io, DescribeResultOfAFileWithoutTables) {
  const std::string path = file("run.h5");
  write_small(path);
  const std::string text = io::describe_result(path);
  EXPECT_NE(text.find("\ntables: 0\n\nsummary: 0 values"), std::string::npos) << text;
}

// ---------------------------------------------------------------------------------------------
// Atomicity

TEST_F(Hdf5Io, OnlyPartialExistsUntilFinish) {
  const std::string path = file("run.h5");
  io::Hdf5Writer w(path);
  w.begin(kConfig, provenance(), kChannels);
  w.append_series({1.0, 2.0, 3.0});
  w.write_snapshot(make_snapshot(3, 1, 1, "start", ""));
  EXPECT_TRUE(fs::exists(path + ".partial"));
  EXPECT_FALSE(fs::exists(path));
  w.finish();
  EXPECT_TRUE(fs::exists(path));
  EXPECT_FALSE(fs::exists(path + ".partial"));
  EXPECT_EQ(io::snapshot_count(path), 1);
}

TEST_F(Hdf5Io, WriterDestroyedWithoutFinishLeavesNoResult) {
  const std::string path = file("run.h5");
  {
    io::Hdf5Writer w(path);
    w.begin(kConfig, provenance(), kChannels);
    for (int k = 0; k < 600; ++k) w.append_series({1.0, 2.0, 3.0});
    w.write_snapshot(make_snapshot(3, 1, 1, "start", ""));
  }
  EXPECT_FALSE(fs::exists(path));
  ASSERT_TRUE(fs::exists(path + ".partial"));
  // The partial file was closed properly and holds what was written so far.
  EXPECT_EQ(io::snapshot_count(path + ".partial"), 1);
  // The destructor also wrote the rows still buffered in memory.
  EXPECT_EQ(io::read_series(path + ".partial", "time").size(), 600u);
}

TEST_F(Hdf5Io, FinishReplacesAnOlderResultAndBeginTruncatesAStalePartial) {
  const std::string path = file("run.h5");
  write_small(path, "name: old\n");
  { std::ofstream(path + ".partial") << "left over from a crashed run"; }
  {
    io::Hdf5Writer w(path);
    w.begin("name: new\n", provenance(), kChannels);
    EXPECT_EQ(io::read_config_text(path), "name: old\n"); // the old result stays until finish()
    w.finish();
  }
  EXPECT_EQ(io::read_config_text(path), "name: new\n");
  EXPECT_FALSE(fs::exists(path + ".partial"));
}

TEST_F(Hdf5Io, NonexistentFolderIsARunErrorNamingThePath) {
  const std::string path = file("no/such/folder/run.h5");
  io::Hdf5Writer w(path);
  const std::string m = run_error_message([&] { w.begin(kConfig, provenance(), kChannels); });
  EXPECT_ONE_LINE_NAMING(m, path);
  EXPECT_FALSE(fs::exists(file("no")));
}

TEST_F(Hdf5Io, UnwritablePathIsARunErrorNamingThePath) {
  // A path under a regular file cannot be created by anyone, root included (CI runs as root,
  // which ignores folder permissions).
  const fs::path not_a_folder = dir_ / "plain.txt";
  std::ofstream(not_a_folder) << "not a folder";
  const std::string path = (not_a_folder / "run.h5").string();
  io::Hdf5Writer w(path);
  const std::string m = run_error_message([&] { w.begin(kConfig, provenance(), kChannels); });
  EXPECT_ONE_LINE_NAMING(m, path);
  EXPECT_NE(m.find("cannot create"), std::string::npos) << m;
  EXPECT_FALSE(fs::exists(path));
}

// A full disk: writes to one file fail with ENOSPC (see the pwrite() override at the top).
TEST_F(Hdf5Io, DiskFullWhileWritingIsARunErrorAndLeavesNoResult) {
  const std::string path = file("run.h5");
  const Snapshot big = make_snapshot(200000, 1000, 3, "big", "");
  std::string m;
  {
    io::Hdf5Writer w(path);
    w.begin(kConfig, provenance(), kChannels);
    w.write_snapshot(make_snapshot(3, 1, 1, "start", ""));
    const DiskFull full(path + ".partial");
    m = run_error_message([&] {
      w.write_snapshot(big);
      w.finish();
    });
    // Later calls fail cleanly; the destructor closes quietly (and nothing crashes at exit).
    EXPECT_THROW(w.write_snapshot(big), RunError);
    EXPECT_THROW(w.finish(), RunError);
  }
  EXPECT_ONE_LINE_NAMING(m, path);
  EXPECT_NE(m.find("No space left on device"), std::string::npos) << m;
  EXPECT_FALSE(fs::exists(path));
  EXPECT_TRUE(fs::exists(path + ".partial"));
}

// Metadata only in HDF5's cache: the failure shows when space is reserved before the flush.
TEST_F(Hdf5Io, DiskFullAtFinishIsARunErrorAndLeavesNoResult) {
  const std::string path = file("run.h5");
  io::Hdf5Writer w(path);
  w.begin(kConfig, provenance(), kChannels);
  w.write_snapshot(make_snapshot(3, 1, 1, "start", ""));
  const DiskFull full(path + ".partial");
  const std::string m = run_error_message([&] { w.finish(); });
  EXPECT_ONE_LINE_NAMING(m, path);
  EXPECT_NE(m.find("No space left on device"), std::string::npos) << m;
  EXPECT_FALSE(fs::exists(path));
}

// Rows still buffered: the failure shows when they are written.
TEST_F(Hdf5Io, DiskFullWritingBufferedRowsAtFinishIsARunError) {
  const std::string path = file("run.h5");
  io::Hdf5Writer w(path);
  w.begin(kConfig, provenance(), kChannels);
  for (int k = 0; k < 100; ++k) w.append_series({1.0, 2.0, 3.0});
  const DiskFull full(path + ".partial");
  const std::string m = run_error_message([&] { w.finish(); });
  EXPECT_ONE_LINE_NAMING(m, path);
  EXPECT_NE(m.find("/series/time"), std::string::npos) << m;
  EXPECT_FALSE(fs::exists(path));
}

TEST_F(Hdf5Io, DiskFullWritingATableIsARunErrorAndLeavesNoResult) {
  const std::string path = file("run.h5");
  std::string m;
  {
    io::Hdf5Writer w(path);
    w.begin(kConfig, provenance(), kChannels);
    const DiskFull full(path + ".partial");
    m = run_error_message([&] { w.write_table("cycles", cycles_table(100000)); });
    EXPECT_THROW(w.write_table("more", cycles_table(1)), RunError);
    EXPECT_THROW(w.finish(), RunError);
  }
  EXPECT_ONE_LINE_NAMING(m, path);
  EXPECT_NE(m.find("/cycles/"), std::string::npos) << m;
  EXPECT_NE(m.find("No space left on device"), std::string::npos) << m;
  EXPECT_FALSE(fs::exists(path));
}

TEST_F(Hdf5Io, DiskFullWhenTheWriterIsDestroyedIsSilent) {
  const std::string path = file("run.h5");
  for (const int rows : {0, 100}) {
    std::optional<DiskFull> full; // outlives the writer
    io::Hdf5Writer w(path);
    w.begin(kConfig, provenance(), kChannels);
    for (int k = 0; k < rows; ++k) w.append_series({1.0, 2.0, 3.0});
    w.write_snapshot(make_snapshot(3, 1, 1, "start", ""));
    full.emplace(path + ".partial");
    // the destructor's close fails: it must neither throw nor crash (now or at exit)
  }
  EXPECT_FALSE(fs::exists(path));
}

// ---------------------------------------------------------------------------------------------
// Writer misuse

TEST_F(Hdf5Io, RowOfTheWrongLengthIsARunError) {
  const std::string path = file("run.h5");
  io::Hdf5Writer w(path);
  w.begin(kConfig, provenance(), kChannels);
  w.append_series({1.0, 2.0, 3.0});
  const std::string m = run_error_message([&] { w.append_series({1.0, 2.0}); });
  EXPECT_ONE_LINE_NAMING(m, path);
  EXPECT_NE(m.find("expected 3 values (time, porosity, force_top), got 2"), std::string::npos) << m;
  // The bad row was not recorded; the writer carries on.
  w.append_series({4.0, 5.0, 6.0});
  w.finish();
  EXPECT_EQ(io::read_series(path, "force_top"), (std::vector<double>{3.0, 6.0}));
}

TEST_F(Hdf5Io, MismatchedSnapshotArraysAreARunErrorAndWriteNothing) {
  const std::string path = file("run.h5");
  io::Hdf5Writer w(path);
  w.begin(kConfig, provenance(), kChannels);
  Snapshot bad = make_snapshot(4, 2, 1, "start", "");
  bad.particles.vy.pop_back();
  const std::string m = run_error_message([&] { w.write_snapshot(bad); });
  EXPECT_NE(m.find("particles.vy: expected 4 values (as particles.id), got 3"), std::string::npos)
      << m;
  const Snapshot good = make_snapshot(4, 2, 1, "start", "");
  w.write_snapshot(good);
  w.finish();
  EXPECT_EQ(io::snapshot_count(path), 1);
  expect_same(io::read_snapshot(path, 0), good);
}

TEST_F(Hdf5Io, CallsOutOfOrderAreRunErrors) {
  const std::string path = file("run.h5");
  io::Hdf5Writer w(path);
  EXPECT_THROW(w.append_series({}), RunError);
  EXPECT_THROW(w.finish(), RunError);
  w.begin(kConfig, provenance(), kChannels);
  EXPECT_THROW(w.begin(kConfig, provenance(), kChannels), RunError);
  w.finish();
  EXPECT_THROW(w.finish(), RunError);
  EXPECT_THROW(w.set_summary("x", 1.0), RunError);
  EXPECT_THROW(w.write_table("cycles", cycles_table(1)), RunError);
  io::Hdf5Writer before(file("before.h5"));
  EXPECT_THROW(before.write_table("cycles", cycles_table(1)), RunError);
}

TEST_F(Hdf5Io, BadTablesAreRunErrorsAndWriteNothing) {
  const std::string path = file("run.h5");
  io::Hdf5Writer w(path);
  w.begin(kConfig, provenance(), kChannels);
  const auto error = [&](const std::string& name, const std::vector<TableColumn>& columns) {
    const std::string m = run_error_message([&] { w.write_table(name, columns); });
    EXPECT_ONE_LINE_NAMING(m, path);
    return m;
  };

  std::vector<TableColumn> uneven = cycles_table(4);
  uneven[2].values.pop_back();
  EXPECT_EQ(error("cycles", uneven),
            path + ": /cycles/q_min: expected 4 values (as /cycles/cycle), got 3");
  EXPECT_EQ(error("", cycles_table(1)),
            path + ": table name: expected a non-empty name without '/', got \"\"");
  EXPECT_NE(error("a/b", cycles_table(1)).find("without '/'"), std::string::npos);
  for (const char* reserved : {"config", "provenance", "series", "snapshots", "summary"})
    EXPECT_EQ(error(reserved, cycles_table(1)),
              path +
                  ": table name: expected a name other than config, provenance, series, "
                  "snapshots, summary (reserved), got \"" +
                  reserved + "\"");
  EXPECT_EQ(error("cycles", {}), path + ": /cycles: expected at least one column, got none");
  EXPECT_NE(error("cycles", {{"a,b", "1", "", {}}}).find("without '/' or ','"), std::string::npos);
  EXPECT_NE(error("cycles", {{"", "1", "", {}}}).find("column 0"), std::string::npos);
  EXPECT_NE(error("cycles", {{"a", "1", "", {}}, {"a", "1", "", {}}})
                .find("/cycles column 1: expected unique column names, got \"a\" twice"),
            std::string::npos);

  // None of these wrote anything; the writer carries on.
  const std::vector<TableColumn> good = cycles_table(4);
  w.write_table("cycles", good);
  EXPECT_EQ(error("cycles", good),
            path + ": /cycles: expected each table to be written once, got a second write_table()");
  w.write_snapshot(make_snapshot(2, 1, 1, "start", ""));
  w.finish();
  expect_same(io::read_table(path, "cycles"), good);
  EXPECT_EQ(io::table_names(path), std::vector<std::string>{"cycles"});
}

TEST_F(Hdf5Io, BadChannelNamesAreRunErrors) {
  const std::string path = file("run.h5");
  io::Hdf5Writer a(path);
  EXPECT_THROW(a.begin(kConfig, provenance(), {{"a/b", "1", ""}}), RunError);
  io::Hdf5Writer b(path);
  EXPECT_THROW(b.begin(kConfig, provenance(), {{"t", "s", ""}, {"t", "s", ""}}), RunError);
  EXPECT_FALSE(fs::exists(path + ".partial"));
}

// ---------------------------------------------------------------------------------------------
// Reader errors: one-line ConfigErrors naming the file

TEST_F(Hdf5Io, MissingFileIsAConfigError) {
  const std::string path = file("missing.h5");
  EXPECT_ONE_LINE_NAMING(config_error_message([&] { io::read_snapshot(path, -1); }), path);
  EXPECT_ONE_LINE_NAMING(config_error_message([&] { io::snapshot_count(path); }), path);
  EXPECT_ONE_LINE_NAMING(config_error_message([&] { io::read_config_text(path); }), path);
  EXPECT_ONE_LINE_NAMING(config_error_message([&] { io::describe_result(path); }), path);
}

TEST_F(Hdf5Io, TextFileIsAConfigError) {
  const std::string path = file("notes.h5");
  { std::ofstream(path) << "x,y,r\n0,0,1\n"; }
  const std::string m = config_error_message([&] { io::read_snapshot_particles(path, 0); });
  EXPECT_ONE_LINE_NAMING(m, path);
  EXPECT_NE(m.find("not HDF5"), std::string::npos) << m;
  EXPECT_ONE_LINE_NAMING(config_error_message([&] { io::describe_result(path); }), path);
}

TEST_F(Hdf5Io, OtherHdf5FileIsAConfigError) {
  const std::string path = file("other.h5");
  {
    H5::H5File f(path, H5F_ACC_TRUNC);
    f.createGroup("snapshots");
  }
  const std::string m = config_error_message([&] { io::snapshot_count(path); });
  EXPECT_EQ(m, path + ": /@format: expected \"mhdem-result\" (an mhdem result file), got none");
}

TEST_F(Hdf5Io, SnapshotIndexOutOfRangeIsAConfigError) {
  const std::string path = file("run.h5");
  write_small(path);
  EXPECT_EQ(config_error_message([&] { io::read_snapshot(path, 7); }),
            path + ": /snapshots/7: expected an existing snapshot (0..0), got 7");
  EXPECT_ONE_LINE_NAMING(config_error_message([&] { io::read_snapshot_particles(path, -2); }),
                         path);
}

TEST_F(Hdf5Io, LastSnapshotOfAFileWithoutSnapshotsIsAConfigError) {
  const std::string path = file("run.h5");
  {
    io::Hdf5Writer w(path);
    w.begin(kConfig, provenance(), kChannels);
    w.finish();
  }
  EXPECT_EQ(io::snapshot_count(path), 0);
  EXPECT_EQ(config_error_message([&] { io::read_snapshot(path, -1); }),
            path + ": /snapshots: expected at least one snapshot (for index -1 = last), got none");
}

TEST_F(Hdf5Io, MissingSeriesIsAConfigErrorListingTheSeries) {
  const std::string path = file("run.h5");
  write_small(path);
  EXPECT_EQ(config_error_message([&] { io::read_series(path, "pressure"); }),
            path + ": /series/pressure: expected an existing series (time, porosity, force_top), "
                   "got \"pressure\"");
}

TEST_F(Hdf5Io, MissingTableIsAConfigError) {
  const std::string path = file("run.h5");
  write_small(path);
  EXPECT_EQ(config_error_message([&] { io::read_table(path, "cycles"); }),
            path + ": /cycles: expected a table cycles (a run with a cyclic stage writes it), got "
                   "none");
  EXPECT_EQ(config_error_message([&] { io::read_table(path, "loops"); }),
            path + ": /loops: expected a table loops (the file has none), got none");
  EXPECT_EQ(config_error_message([&] { io::read_table(path, "series"); }),
            path + ": /series: expected a table, got the schema's /series (not a table)");
  EXPECT_ONE_LINE_NAMING(config_error_message([&] { io::read_table(path, ""); }), path);
  EXPECT_ONE_LINE_NAMING(config_error_message([&] { io::read_table(path, "a/b"); }), path);
  EXPECT_TRUE(io::table_names(path).empty());

  const std::string with = file("with.h5");
  {
    io::Hdf5Writer w(with);
    w.begin(kConfig, provenance(), kChannels);
    w.write_table("cycles", cycles_table(2));
    w.write_table("alpha", {{"x", "1", "", {}}});
    w.finish();
  }
  EXPECT_EQ(config_error_message([&] { io::read_table(with, "loops"); }),
            with + ": /loops: expected a table loops (the file has alpha, cycles), got none");

  const std::string missing = file("missing.h5");
  EXPECT_EQ(config_error_message([&] { io::read_table(missing, "cycles"); }),
            missing + ": expected an existing mhdem result file, got no such file");
}

TEST_F(Hdf5Io, DamagedTableIsAConfigError) {
  const std::string path = file("run.h5");
  {
    io::Hdf5Writer w(path);
    w.begin(kConfig, provenance(), kChannels);
    w.write_table("cycles", cycles_table(3));
    w.write_table("short", {{"a", "1", "", {1.0, 2.0}}});
    w.finish();
  }
  {
    // An h5py user edits the file: @rows no longer matches, a column dataset disappears.
    H5::H5File f(path, H5F_ACC_RDWR);
    const std::int64_t rows = 5;
    f.openGroup("short").openAttribute("rows").write(H5::PredType::NATIVE_INT64, &rows);
    f.unlink("cycles/q_min");
  }
  EXPECT_EQ(config_error_message([&] { io::read_table(path, "short"); }),
            path + ": /short/a: expected 5 values (as /short@rows), got 2");
  EXPECT_EQ(config_error_message([&] { io::read_table(path, "cycles"); }),
            path + ": /cycles/q_min: expected a dataset, got none");
}

TEST_F(Hdf5Io, MissingSummaryValueIsAConfigError) {
  const std::string path = file("run.h5");
  write_small(path);
  EXPECT_EQ(config_error_message([&] { io::read_summary(path, "q_f"); }),
            path + ": /summary@q_f: expected a summary value q_f (a run with a monotonic stage "
                   "writes it), got none");
  EXPECT_EQ(config_error_message([&] { io::read_summary(path, "q_f_strain"); }),
            path + ": /summary@q_f_strain: expected a summary value q_f_strain (a run with a "
                   "monotonic stage writes it), got none");
  EXPECT_EQ(config_error_message([&] { io::read_summary(path, "steps"); }),
            path +
                ": /summary@steps: expected a summary value steps (the file has none), got none");
  EXPECT_ONE_LINE_NAMING(config_error_message([&] { io::read_summary(path, ""); }), path);

  const std::string with = file("with.h5");
  {
    io::Hdf5Writer w(with);
    w.begin(kConfig, provenance(), kChannels);
    w.set_summary("steps", 10.0);
    w.set_summary("porosity", 0.2);
    w.finish();
  }
  EXPECT_EQ(config_error_message([&] { io::read_summary(with, "time"); }),
            with + ": /summary@time: expected a summary value time (the file has steps, "
                   "porosity), got none");

  const std::string missing = file("missing.h5");
  for (const auto& m : {config_error_message([&] { io::read_summary(missing, "q_f"); }),
                        config_error_message([&] { io::has_summary(missing, "q_f"); })})
    EXPECT_EQ(m, missing + ": expected an existing mhdem result file, got no such file");
  const std::string text = file("notes.h5");
  { std::ofstream(text) << "q_f = 3\n"; }
  EXPECT_NE(config_error_message([&] { io::has_summary(text, "q_f"); }).find("not HDF5"),
            std::string::npos);
}

} // namespace
