#include "build_identity.hpp"

#include <cstdint>
#include <cstdio>
#include <fstream>
#include <vector>

namespace mhdem::app {

namespace {

// The hash of the stream's bytes; false when a read failed before its end.
bool fnv1a(std::ifstream& in, std::uint64_t& hash) {
  hash = 0xcbf29ce484222325ULL;
  std::vector<char> block(1 << 16);
  while (in) {
    in.read(block.data(), static_cast<std::streamsize>(block.size()));
    const std::streamsize got = in.gcount();
    for (std::streamsize k = 0; k < got; ++k) {
      hash ^= static_cast<unsigned char>(block[static_cast<std::size_t>(k)]);
      hash *= 0x100000001b3ULL;
    }
  }
  return !in.bad();
}

} // namespace

std::string build_identity(const std::string& version) {
  std::ifstream exe("/proc/self/exe", std::ios::binary);
  std::uint64_t hash = 0;
  if (!exe || !fnv1a(exe, hash)) return version + " " + kUnknownBinary;
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(hash));
  return version + " (binary " + hex + ")";
}

bool identifies_a_binary(const std::string& identity) {
  return identity.find(kUnknownBinary) == std::string::npos;
}

} // namespace mhdem::app
