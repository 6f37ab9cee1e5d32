#pragma once
// Strict reading of numbers from text (scene values, CSV cells): decimal only, finite.

#include <string_view>

namespace mhdem::io {

// Words YAML or C would read as NaN or infinity (".nan", "inf", "-Infinity", ...), any case.
bool is_nonfinite_word(std::string_view s);

enum class NumberStatus { ok, syntax, out_of_range };

// A decimal number: [-+]? (digits (. digits?)? | . digits) ([eE] [-+]? digits)?. No hex, no
// words; the result is finite (overflow is out_of_range).
NumberStatus parse_decimal(std::string_view s, double& out);

} // namespace mhdem::io
