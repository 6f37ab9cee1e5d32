#pragma once
// One-line messages from the HDF5 error stack, shared by the writer, reader and info.

#include <string>

namespace mhdem::io {

// The most specific message on the HDF5 error stack, shortened to the operating-system error when
// HDF5 reports one ("... errno = 28, error message = 'No space left on device', ..."); `fallback`
// when the stack is empty. Clears the stack.
std::string hdf5_error_detail(const std::string& fallback);

} // namespace mhdem::io
