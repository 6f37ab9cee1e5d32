#pragma once
// YAML scene files -> validated mhdem::Scene. The only place in the project that knows YAML
// scene syntax. Every error is a ConfigError with one line "FILE:LINE: key.path: expected ..., got
// ...".

#include <map>
#include <string>
#include <vector>

#include "mhdem/scene.hpp"

namespace mhdem::io {

struct LoadedScene {
  Scene scene;
  std::map<std::string, int>
      lines; // key path ("stages.0.end.duration") -> 1-based line; 0 = from --set

  // Throws ConfigError located at key_path (or its nearest ancestor that has a line).
  [[noreturn]] void fail(const std::string& key_path, const std::string& expected,
                         const std::string& got) const;
};

// overrides: "key.path=value" strings from --set; list items are addressed by index or by name.
LoadedScene load_scene(const std::string& path, const std::vector<std::string>& overrides = {});

// The complete configuration with every default filled in, as YAML text (stored in /config).
std::string emit_resolved_yaml(const Scene& scene);

} // namespace mhdem::io
