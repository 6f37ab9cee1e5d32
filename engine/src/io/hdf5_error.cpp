#include "io/hdf5_error.hpp"

#include <H5Epublic.h>

namespace mhdem::io {

namespace {
herr_t collect_innermost(unsigned n, const H5E_error2_t* err, void* client) {
  if (n == 0 && err != nullptr && err->desc != nullptr)
    *static_cast<std::string*>(client) = err->desc;
  return 0;
}
} // namespace

std::string hdf5_error_detail(const std::string& fallback) {
  std::string desc;
  H5Ewalk2(H5E_DEFAULT, H5E_WALK_UPWARD, collect_innermost, &desc);
  H5Eclear2(H5E_DEFAULT);
  const std::string key = "error message = '";
  if (const auto at = desc.find(key); at != std::string::npos) {
    const auto begin = at + key.size();
    const auto end = desc.find('\'', begin);
    if (end != std::string::npos && end > begin) return desc.substr(begin, end - begin);
  }
  if (const auto comma = desc.find(", "); comma != std::string::npos) desc.resize(comma);
  return desc.empty() ? fallback : desc;
}

} // namespace mhdem::io
