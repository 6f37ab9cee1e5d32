#pragma once
#include <stdexcept>
#include <string>

namespace mhdem {

// Bad input: the message is one line, "FILE:LINE: key.path: expected ..., got ...". Exit code 2.
struct ConfigError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// A run that cannot reach its stated end (step budget exhausted, instability): exit code 3.
struct RunError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

} // namespace mhdem
