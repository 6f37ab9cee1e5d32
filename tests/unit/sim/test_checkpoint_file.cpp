// The checkpoint file (io/checkpoint.hpp): round trip, a damaged file refused, and writes that
// fail (missing or unusable folder, full disk) as one-line errors that leave no file behind.

#include <gtest/gtest.h>
#include <sys/mount.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "io/checkpoint.hpp"
#include "mhdem/errors.hpp"
#include "support/scratch_files.hpp"

namespace mhdem {
namespace {

namespace fs = std::filesystem;

io::CheckpointFile sample(std::size_t state_bytes = 1000) {
  return {"v1.2-3-gabc", "name: x\nstages: []\n", std::string(state_bytes, '\x07'), "journal"};
}

std::string run_error(const std::function<void()>& f) {
  try {
    f();
  } catch (const RunError& e) {
    return e.what();
  }
  return "";
}

TEST(CheckpointFile, RoundTripAndReplaceAtomically) {
  const fs::path dir = test::scratch_dir("mhdem_ckpt_");
  const std::string path = (dir / "run.h5.ckpt").string();
  io::write_checkpoint(path, sample());
  io::CheckpointFile second = sample(10);
  second.journal = "more";
  io::write_checkpoint(path, second); // replaces the first
  const io::CheckpointFile back = io::read_checkpoint(path);
  EXPECT_EQ(back.code_version, second.code_version);
  EXPECT_EQ(back.config, second.config);
  EXPECT_EQ(back.state, second.state);
  EXPECT_EQ(back.journal, "more");
  EXPECT_FALSE(fs::exists(path + ".tmp"));
}

TEST(CheckpointFile, DamagedOrForeignFileIsAConfigError) {
  const fs::path dir = test::scratch_dir("mhdem_ckpt_");
  const std::string path = (dir / "run.h5.ckpt").string();
  io::write_checkpoint(path, sample());
  std::string bytes;
  {
    std::ifstream in(path, std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(in), {});
  }
  bytes[bytes.size() / 2] ^= 1;
  test::write_file(path, bytes);
  EXPECT_NE(test::config_error([&] { io::read_checkpoint(path); }).find("checksum"),
            std::string::npos);
  test::write_file(path, bytes.substr(0, bytes.size() / 2));
  EXPECT_NE(test::config_error([&] { io::read_checkpoint(path); }).find("expected a complete"),
            std::string::npos);
  test::write_file(path, "not a checkpoint");
  EXPECT_NE(test::config_error([&] { io::read_checkpoint(path); }).find(path), std::string::npos);
}

TEST(CheckpointFile, UnwritablePathIsAOneLineErrorAndLeavesNothing) {
  const fs::path dir = test::scratch_dir("mhdem_ckpt_");
  // A folder that does not exist, and a "folder" that is a file (root ignores permission bits,
  // so a read-only folder would not fail here when the tests run as root).
  const std::string missing = (dir / "no_such_folder" / "run.h5.ckpt").string();
  std::string msg = run_error([&] { io::write_checkpoint(missing, sample()); });
  EXPECT_NE(msg.find("no_such_folder/run.h5.ckpt.tmp: creating the checkpoint: No such file"),
            std::string::npos)
      << msg;
  EXPECT_EQ(msg.find('\n'), std::string::npos);
  test::write_file(dir / "file", "x");
  msg = run_error([&] { io::write_checkpoint((dir / "file" / "run.h5.ckpt").string(), sample()); });
  EXPECT_NE(msg.find("Not a directory"), std::string::npos) << msg;
  if (::geteuid() != 0) {
    fs::create_directories(dir / "ro");
    fs::permissions(dir / "ro", fs::perms::owner_read | fs::perms::owner_exec);
    msg = run_error([&] { io::write_checkpoint((dir / "ro" / "run.h5.ckpt").string(), sample()); });
    EXPECT_NE(msg.find("Permission denied"), std::string::npos) << msg;
    fs::permissions(dir / "ro", fs::perms::owner_all);
  }
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 1); // "file"
}

// A full disk: a 64 KiB tmpfs (needs root and a mount-capable container; skipped otherwise).
TEST(CheckpointFile, FullDiskKeepsTheOldCheckpointAndLeavesNoTemporary) {
  const fs::path dir = test::scratch_dir("mhdem_ckpt_");
  const fs::path mnt = dir / "small";
  fs::create_directories(mnt);
  if (::mount("tmpfs", mnt.c_str(), "tmpfs", 0, "size=64k") != 0)
    GTEST_SKIP() << "cannot mount a small tmpfs here (not root?)";
  const std::string path = (mnt / "run.h5.ckpt").string();
  io::write_checkpoint(path, sample(1000));
  const std::string msg =
      run_error([&] { io::write_checkpoint(path, sample(std::size_t{1} << 20)); });
  EXPECT_NE(msg.find("run.h5.ckpt.tmp: writing the checkpoint: No space left on device"),
            std::string::npos)
      << msg;
  EXPECT_FALSE(fs::exists(path + ".tmp"));
  EXPECT_EQ(io::read_checkpoint(path).state, sample(1000).state); // the old one, intact
  ::umount(mnt.c_str());
}

} // namespace
} // namespace mhdem
