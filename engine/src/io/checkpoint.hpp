#pragma once
// The checkpoint file OUT.h5.ckpt (docs/output-schema.md "Checkpoints and --resume"): the code
// version and resolved config it belongs to, the run state (sim/checkpoint_state.hpp) and the
// journal of the output recorded so far. Written atomically: PATH.tmp, fsync, rename.

#include <string>

namespace mhdem::io {

struct CheckpointFile {
  std::string code_version;
  std::string config;  // resolved scene text
  std::string state;   // Runner + Simulation state
  std::string journal; // ResultSink calls so far
};

// Writes PATH.tmp, fsyncs it, renames it to PATH and fsyncs the folder; an older PATH stays until
// the rename. Any failure (folder missing or not writable, disk full) removes PATH.tmp and throws
// RunError with one line naming the file and the cause.
void write_checkpoint(const std::string& path, const CheckpointFile& file);

// ConfigError (one line naming the file) when PATH is not a complete mhdem checkpoint.
CheckpointFile read_checkpoint(const std::string& path);

} // namespace mhdem::io
