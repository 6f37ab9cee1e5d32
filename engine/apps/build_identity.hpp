#pragma once
// What a checkpoint must have been written by to be resumed: the code version and this very
// executable. Two builds of one commit (another compiler, -march=native) or two builds of a dirty
// tree (one `git describe`, other code) round differently, so resuming across them would break
// the resumed run's bitwise equality with an uninterrupted one without a word.

#include <string>

namespace mhdem::app {

// "VERSION (binary HASH)": HASH is the FNV-1a 64 of the running executable's bytes
// (/proc/self/exe); "VERSION " + kUnknownBinary where it cannot be read.
inline constexpr const char* kUnknownBinary = "(binary unknown)";
std::string build_identity(const std::string& version);
// False for an identity without a hash, which can vouch for no checkpoint.
bool identifies_a_binary(const std::string& identity);

} // namespace mhdem::app
