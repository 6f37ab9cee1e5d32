#pragma once
#include <string>

namespace mhdem::io {

// A readable summary of a result file (mhdem info): provenance, series, snapshots, summary values.
std::string describe_result(const std::string& path);

} // namespace mhdem::io
