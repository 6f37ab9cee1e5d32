#include "io/number_text.hpp"

#include <charconv>
#include <cmath>
#include <string>
#include <system_error>

namespace mhdem::io {

namespace {
std::string lowercase(std::string_view s) {
  std::string out(s);
  for (char& c : out)
    if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
  return out;
}
} // namespace

bool is_nonfinite_word(std::string_view s) {
  const std::string l = lowercase(s);
  for (const char* w : {"nan", "+nan", "-nan", ".nan", "inf", "+inf", "-inf", ".inf", "+.inf",
                        "-.inf", "infinity", "+infinity", "-infinity"})
    if (l == w) return true;
  return false;
}

NumberStatus parse_decimal(std::string_view s, double& out) {
  std::size_t i = 0;
  const std::size_t n = s.size();
  const auto digits = [&] {
    const std::size_t start = i;
    while (i < n && s[i] >= '0' && s[i] <= '9') ++i;
    return i - start;
  };
  if (i < n && (s[i] == '+' || s[i] == '-')) ++i;
  std::size_t mantissa = digits();
  if (i < n && s[i] == '.') {
    ++i;
    mantissa += digits();
  }
  if (mantissa == 0) return NumberStatus::syntax;
  if (i < n && (s[i] == 'e' || s[i] == 'E')) {
    ++i;
    if (i < n && (s[i] == '+' || s[i] == '-')) ++i;
    if (digits() == 0) return NumberStatus::syntax;
  }
  if (i != n) return NumberStatus::syntax;
  std::string_view body = s;
  if (body.front() == '+') body.remove_prefix(1);
  const auto res = std::from_chars(body.data(), body.data() + body.size(), out);
  if (res.ec == std::errc::result_out_of_range) return NumberStatus::out_of_range;
  if (res.ec != std::errc() || res.ptr != body.data() + body.size()) return NumberStatus::syntax;
  if (!std::isfinite(out)) return NumberStatus::out_of_range;
  return NumberStatus::ok;
}

} // namespace mhdem::io
