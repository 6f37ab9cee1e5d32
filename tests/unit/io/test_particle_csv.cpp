// io::read_particle_csv: column order, comments, and a ConfigError "FILE:LINE: column: ..." for
// every bad input. Values are compared exactly: decimal text is converted with correct rounding,
// so the loaded double equals the same literal in C++.

#include <gtest/gtest.h>

#include "support/scratch_files.hpp"

#include <cctype>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>

#include <unistd.h>

#include "io/particle_csv.hpp"
#include "mhdem/errors.hpp"

namespace fs = std::filesystem;
using mhdem::ConfigError;
using mhdem::io::read_particle_csv;

namespace {

using mhdem::test::config_error;
using mhdem::test::write_file;
fs::path scratch_dir() {
  return mhdem::test::scratch_dir("mhdem_test_io_csv_");
}

const std::string kDataDir = std::string(MHDEM_IO_TEST_DIR) + "/data_yaml/";

std::string csv_error(const std::string& path) {
  return config_error([&] { read_particle_csv(path); });
}

} // namespace

TEST(ParticleCsv, ColumnsInAnyOrderWithCommentsAndBlankLines) {
  const auto p = read_particle_csv(kDataDir + "packing.csv");
  ASSERT_EQ(p.size(), 3u);
  EXPECT_EQ(p.x, (std::vector<double>{0.02, 0.05, 0.08}));
  EXPECT_EQ(p.y, (std::vector<double>{0.01, 0.03, 0.05}));
  EXPECT_EQ(p.r, (std::vector<double>{0.004, 0.0035, 4.5e-3}));
  EXPECT_EQ(p.vx, (std::vector<double>{0.1, -0.2, 0.0}));
  EXPECT_EQ(p.omega, (std::vector<double>{1.5, -2.0, 0.0}));
  // vy is not in the header: zero, because other velocity columns are present.
  EXPECT_EQ(p.vy, (std::vector<double>{0.0, 0.0, 0.0}));
}

TEST(ParticleCsv, PositionsOnlyLeaveVelocitiesEmpty) {
  const fs::path dir = scratch_dir();
  const auto p = read_particle_csv(
      write_file(dir / "p.csv", "\xEF\xBB\xBFy , r,x\r\n1,2,3\r\n+4.5,.5,-6e-1\r\n"));
  ASSERT_EQ(p.size(), 2u);
  EXPECT_EQ(p.x, (std::vector<double>{3.0, -0.6}));
  EXPECT_EQ(p.y, (std::vector<double>{1.0, 4.5}));
  EXPECT_EQ(p.r, (std::vector<double>{2.0, 0.5}));
  EXPECT_TRUE(p.vx.empty());
  EXPECT_TRUE(p.vy.empty());
  EXPECT_TRUE(p.omega.empty());
  fs::remove_all(dir);
}

TEST(ParticleCsv, MissingColumn) {
  const std::string f = kDataDir + "bad_missing_column.csv";
  EXPECT_EQ(csv_error(f), f + ":1: r: expected a header column named r, got columns x, y, vx");
}

TEST(ParticleCsv, NotANumber) {
  const std::string f = kDataDir + "bad_not_a_number.csv";
  EXPECT_EQ(csv_error(f), f + ":3: y: expected a number, got 'abc'");
}

TEST(ParticleCsv, NegativeRadius) {
  const std::string f = kDataDir + "bad_negative_radius.csv";
  EXPECT_EQ(csv_error(f), f + ":4: r: expected a radius > 0 [m], got -0.004");
}

TEST(ParticleCsv, NaN) {
  const std::string f = kDataDir + "bad_nan.csv";
  EXPECT_EQ(csv_error(f), f + ":2: x: expected a finite number, got 'nan'");
}

TEST(ParticleCsv, EmptyFile) {
  const std::string f = kDataDir + "bad_empty.csv";
  EXPECT_EQ(csv_error(f), f + ":1: header: expected a header line naming the columns (x, y, r), "
                              "got an empty file");
}

TEST(ParticleCsv, HeaderWithoutRows) {
  const std::string f = kDataDir + "bad_no_rows.csv";
  EXPECT_EQ(csv_error(f), f + ":1: row: expected at least one data row after the header, got none");
}

TEST(ParticleCsv, BinaryGarbage) {
  const fs::path dir = scratch_dir();
  std::string bytes = "x,y,r\n1,2,3\n";
  std::mt19937 rng(12345);
  for (int i = 0; i < 4096; ++i) bytes += static_cast<char>(rng() & 0xff);
  const std::string f = write_file(dir / "garbage.csv", bytes);
  const std::string msg = csv_error(f);
  ASSERT_EQ(msg.rfind(f + ":3: file: expected a text CSV file, got binary data (byte ", 0), 0u)
      << msg;
  fs::remove_all(dir);
}

TEST(ParticleCsv, OtherRowAndHeaderErrors) {
  const fs::path dir = scratch_dir();
  const auto err = [&](const std::string& text) {
    return csv_error(write_file(dir / "p.csv", text)).substr((dir / "p.csv").string().size());
  };
  EXPECT_EQ(err("x,y,r\n1,2\n"),
            ":2: row: expected 3 comma-separated values (as in the header), got 2");
  EXPECT_EQ(err("x,y,r\n1,2,3,\n"),
            ":2: row: expected 3 comma-separated values (as in the header), got 4");
  EXPECT_EQ(err("x,y,r,z\n"),
            ":1: header: expected column names among x, y, r, vx, vy, omega, got 'z'");
  EXPECT_EQ(err("x,y,r,x\n"), ":1: header: expected each column once, got 'x' twice");
  EXPECT_EQ(err("x,y,r\n1,,3\n"), ":2: y: expected a number, got an empty field");
  EXPECT_EQ(err("x,y,r\n1,2,0\n"), ":2: r: expected a radius > 0 [m], got 0");
  EXPECT_EQ(err("x,y,r\n1,2,inf\n"), ":2: r: expected a finite number, got 'inf'");
  EXPECT_EQ(err("x,y,r\n1e999,2,3\n"), ":2: x: expected a finite number, got '1e999'");
  EXPECT_EQ(err("x,y,r\n0x10,2,3\n"), ":2: x: expected a number, got '0x10'");
  EXPECT_EQ(err("# only\n\n# comments\n"),
            ":3: header: expected a header line naming the columns (x, y, r), got only blank and "
            "comment lines");
}

TEST(ParticleCsv, HugeLineIsAnErrorNotAnAllocation) {
  const fs::path dir = scratch_dir();
  const std::string f = write_file(dir / "huge.csv", "x,y,r\n" + std::string(3u << 20, '1') + "\n");
  EXPECT_EQ(csv_error(f),
            f + ":2: file: expected lines of at most 1048576 bytes, got a longer line");
  fs::remove_all(dir);
}

TEST(ParticleCsv, UnreadableInputs) {
  EXPECT_EQ(csv_error("/nonexistent/p.csv"),
            "/nonexistent/p.csv: expected a readable particle CSV file, got no such file");
  EXPECT_EQ(csv_error(kDataDir),
            kDataDir + ": expected a readable particle CSV file, got a directory");
}

TEST(ParticleCsv, RandomInputsNeverCrash) {
  // Random byte soups and random mixes of CSV tokens: each either loads or throws ConfigError.
  const fs::path dir = scratch_dir();
  std::mt19937 rng(2024);
  const char* tokens[] = {"x", "y", "r",   "vx", ",",  "\n",    "#", " ", "1",   "-2.5e3",
                          ".", "e", "nan", "\r", "\t", "omega", "0", "+", "\xff"};
  int loaded = 0, rejected = 0;
  for (int i = 0; i < 300; ++i) {
    std::string text = i % 2 ? "x,y,r\n" : "";
    const int n = static_cast<int>(rng() % 200);
    for (int k = 0; k < n; ++k)
      text += i % 3 == 0 ? std::string(1, static_cast<char>(rng() & 0xff))
                         : std::string(tokens[rng() % std::size(tokens)]);
    const std::string f = write_file(dir / "fuzz.csv", text);
    try {
      const auto p = read_particle_csv(f);
      ASSERT_GT(p.size(), 0u);
      for (double r : p.r) ASSERT_GT(r, 0.0);
      ++loaded;
    } catch (const ConfigError& e) {
      ASSERT_EQ(std::string(e.what()).rfind(f + ":", 0), 0u) << e.what();
      ++rejected;
    }
  }
  EXPECT_EQ(loaded + rejected, 300);
  fs::remove_all(dir);
}
