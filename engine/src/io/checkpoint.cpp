#include "io/checkpoint.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "mhdem/errors.hpp"

namespace mhdem::io {

namespace {

constexpr char kMagic[] = "mhdem-checkpoint 2\n"; // format name and version, then the sections
constexpr std::size_t kMagicSize = sizeof kMagic - 1;

std::uint64_t fnv1a(const char* p, std::size_t n) {
  std::uint64_t h = 1469598103934665603ULL;
  for (std::size_t k = 0; k < n; ++k) {
    h ^= static_cast<unsigned char>(p[k]);
    h *= 1099511628211ULL;
  }
  return h;
}

void put_section(std::string& out, const std::string& s) {
  const std::uint64_t n = s.size();
  out.append(reinterpret_cast<const char*>(&n), sizeof n);
  out += s;
}

bool get_section(const std::string& in, std::size_t& pos, std::size_t end, std::string& s) {
  std::uint64_t n = 0;
  if (end - pos < sizeof n) return false;
  std::memcpy(&n, in.data() + pos, sizeof n);
  pos += sizeof n;
  if (n > end - pos) return false;
  s.assign(in, pos, static_cast<std::size_t>(n));
  pos += static_cast<std::size_t>(n);
  return true;
}

[[noreturn]] void fail(const std::string& path, const std::string& what, int err) {
  throw RunError(path + ": " + what + ": " + std::strerror(err));
}

} // namespace

void write_checkpoint(const std::string& path, const CheckpointFile& file) {
  std::string bytes(kMagic, kMagicSize);
  put_section(bytes, file.code_version);
  put_section(bytes, file.config);
  put_section(bytes, file.state);
  put_section(bytes, file.journal);
  const std::uint64_t sum = fnv1a(bytes.data(), bytes.size());
  bytes.append(reinterpret_cast<const char*>(&sum), sizeof sum);

  const std::string tmp = path + ".tmp";
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) fail(tmp, "creating the checkpoint", errno);
  auto abandon = [&](const std::string& what, int err) {
    ::close(fd);
    ::unlink(tmp.c_str());
    fail(tmp, what, err);
  };
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t w = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (w < 0) {
      if (errno == EINTR) continue;
      abandon("writing the checkpoint", errno);
    }
    if (w == 0) abandon("writing the checkpoint", ENOSPC);
    done += static_cast<std::size_t>(w);
  }
  if (::fsync(fd) != 0) abandon("flushing the checkpoint", errno);
  if (::close(fd) != 0) {
    const int err = errno;
    ::unlink(tmp.c_str());
    fail(tmp, "closing the checkpoint", err);
  }
  if (::rename(tmp.c_str(), path.c_str()) != 0) {
    const int err = errno;
    ::unlink(tmp.c_str());
    fail(path, "renaming the checkpoint into place", err);
  }
  // Make the rename itself durable (best effort: some file systems refuse fsync on folders).
  const std::filesystem::path parent = std::filesystem::path(path).parent_path();
  const std::filesystem::path dir = parent.empty() ? std::filesystem::path(".") : parent;
  const int dfd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dfd >= 0) {
    ::fsync(dfd);
    ::close(dfd);
  }
}

CheckpointFile read_checkpoint(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ConfigError(path + ": expected a readable checkpoint file, got none");
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto bad = [&](const std::string& got) -> ConfigError {
    return ConfigError(path + ": expected a complete mhdem checkpoint, got " + got);
  };
  if (bytes.size() < kMagicSize + sizeof(std::uint64_t) ||
      bytes.compare(0, kMagicSize, kMagic) != 0)
    throw bad("a file that is not one");
  const std::size_t end = bytes.size() - sizeof(std::uint64_t);
  std::uint64_t sum = 0;
  std::memcpy(&sum, bytes.data() + end, sizeof sum);
  if (sum != fnv1a(bytes.data(), end)) throw bad("a damaged file (checksum mismatch)");
  CheckpointFile f;
  std::size_t pos = kMagicSize;
  if (!get_section(bytes, pos, end, f.code_version) || !get_section(bytes, pos, end, f.config) ||
      !get_section(bytes, pos, end, f.state) || !get_section(bytes, pos, end, f.journal) ||
      pos != end)
    throw bad("a damaged file (bad section lengths)");
  return f;
}

} // namespace mhdem::io
