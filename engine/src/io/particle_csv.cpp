// Particle CSV files -> InitialParticles (see docs/configs.md, "Particle CSV files").
//
// The reader never trusts the input: lines are read in bounded chunks (a huge line is an error,
// not an allocation), binary bytes are rejected, every value must be a finite decimal number.

#include "io/particle_csv.hpp"
#include "io/number_text.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>
#include <string_view>
#include <system_error>
#include <vector>

#include "mhdem/errors.hpp"

namespace mhdem::io {
namespace {

namespace fs = std::filesystem;

constexpr std::size_t kMaxLineBytes = 1u << 20; // longer lines are an error
constexpr std::size_t kMaxRows = 10000000;      // same bound as generated packings
constexpr std::size_t kMaxShown = 40;           // characters of a bad value quoted in messages

// Column order in InitialParticles terms.
enum Column : int { kX, kY, kR, kVx, kVy, kOmega, kColumnCount };
constexpr std::array<const char*, kColumnCount> kColumnNames = {"x", "y", "r", "vx", "vy", "omega"};

std::string printable(std::string_view s) {
  std::string out;
  for (const char ch : s) {
    if (out.size() >= kMaxShown) {
      out += "...";
      break;
    }
    const auto c = static_cast<unsigned char>(ch);
    if (c < 0x20 || c >= 0x7f) {
      static constexpr char kHex[] = "0123456789abcdef";
      out += "\\x";
      out += kHex[c >> 4];
      out += kHex[c & 0xf];
    } else {
      out += ch;
    }
  }
  return out;
}

std::string in_quotes(std::string_view s) {
  return std::string("'").append(printable(s)).append("'"); // appends: see fail()
}

[[noreturn]] void fail(const std::string& file, std::size_t line, const std::string& column,
                       const std::string& expected, const std::string& got) {
  // Appends only: GCC 12 gives a false -Wrestrict for `"literal" + std::string` at -O3.
  std::string msg = file;
  if (line > 0) msg.append(":").append(std::to_string(line));
  if (!column.empty()) msg.append(": ").append(column);
  msg.append(": expected ").append(expected).append(", got ").append(got);
  std::replace_if(
      msg.begin(), msg.end(), [](char c) { return c == '\n' || c == '\r'; }, ' ');
  throw ConfigError(msg);
}

std::string_view trim(std::string_view s) {
  const auto first = s.find_first_not_of(" \t");
  if (first == std::string_view::npos) return {};
  const auto last = s.find_last_not_of(" \t");
  return s.substr(first, last - first + 1);
}

// Splits on ',' into trimmed fields.
void split_fields(std::string_view line, std::vector<std::string_view>& fields) {
  fields.clear();
  std::size_t start = 0;
  for (;;) {
    const auto comma = line.find(',', start);
    fields.push_back(
        trim(line.substr(start, comma == std::string_view::npos ? comma : comma - start)));
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
}

// Lines of a stream, read in fixed-size chunks so that no line can grow beyond kMaxLineBytes.
class LineReader {
public:
  explicit LineReader(std::istream& in)
      : in_(in)
      , buf_(1u << 16) {}

  enum class Result { line, end, too_long, read_error };

  Result next(std::string& line) {
    line.clear();
    bool any = false;
    for (;;) {
      if (pos_ == end_) {
        if (eof_) return any ? Result::line : Result::end;
        in_.read(buf_.data(), static_cast<std::streamsize>(buf_.size()));
        end_ = static_cast<std::size_t>(in_.gcount());
        pos_ = 0;
        if (in_.bad()) return Result::read_error;
        if (end_ < buf_.size()) eof_ = true;
        if (end_ == 0) return any ? Result::line : Result::end;
      }
      any = true;
      const char* start = buf_.data() + pos_;
      const void* nl = std::memchr(start, '\n', end_ - pos_);
      const std::size_t n =
          nl ? static_cast<std::size_t>(static_cast<const char*>(nl) - start) : end_ - pos_;
      if (line.size() + n > kMaxLineBytes) return Result::too_long;
      line.append(start, n);
      pos_ += n;
      if (nl) {
        ++pos_;
        return Result::line;
      }
    }
  }

private:
  std::istream& in_;
  std::vector<char> buf_;
  std::size_t pos_ = 0, end_ = 0;
  bool eof_ = false;
};

} // namespace

InitialParticles read_particle_csv(const std::string& path) {
  const std::string what_file = "a readable particle CSV file";
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  if (!fs::exists(st)) fail(path, 0, "", what_file, "no such file");
  if (fs::is_directory(st)) fail(path, 0, "", what_file, "a directory");
  std::ifstream in(path, std::ios::binary);
  if (!in) fail(path, 0, "", what_file, "an unreadable file");

  InitialParticles out;
  std::array<std::vector<double>*, kColumnCount> targets = {&out.x,  &out.y,  &out.r,
                                                            &out.vx, &out.vy, &out.omega};
  std::vector<int> columns; // header position -> Column
  std::size_t header_line = 0;
  bool has_velocity = false;

  LineReader reader(in);
  std::string line;
  std::vector<std::string_view> fields;
  std::size_t line_no = 0;
  for (;;) {
    const LineReader::Result res = reader.next(line);
    if (res == LineReader::Result::end) break;
    ++line_no;
    if (res == LineReader::Result::too_long)
      fail(path, line_no, "file", "lines of at most " + std::to_string(kMaxLineBytes) + " bytes",
           "a longer line");
    if (res == LineReader::Result::read_error)
      fail(path, line_no, "file", what_file, "a read error");

    std::string_view text = line;
    if (!text.empty() && text.back() == '\r') text.remove_suffix(1);
    if (line_no == 1 && text.substr(0, 3) == "\xEF\xBB\xBF") text.remove_prefix(3); // UTF-8 BOM
    for (std::size_t i = 0; i < text.size(); ++i) {
      const auto c = static_cast<unsigned char>(text[i]);
      if ((c < 0x20 && c != '\t') || c == 0x7f)
        fail(path, line_no, "file", "a text CSV file",
             "binary data (byte " + printable(text.substr(i, 1)) + " at column " +
                 std::to_string(i + 1) + ")");
    }
    const std::string_view content = trim(text);
    if (content.empty() || content.front() == '#') continue;

    split_fields(content, fields);
    if (columns.empty()) { // the header
      header_line = line_no;
      std::array<bool, kColumnCount> seen{};
      for (const std::string_view name : fields) {
        const auto it = std::find(kColumnNames.begin(), kColumnNames.end(), name);
        if (it == kColumnNames.end())
          fail(path, line_no, "header", "column names among x, y, r, vx, vy, omega",
               name.empty() ? std::string("an empty column name") : in_quotes(name));
        const int col = static_cast<int>(it - kColumnNames.begin());
        if (seen[col])
          fail(path, line_no, "header", "each column once", in_quotes(name) + " twice");
        seen[col] = true;
        columns.push_back(col);
        if (col >= kVx) has_velocity = true;
      }
      for (int col : {kX, kY, kR})
        if (!seen[col]) {
          std::string got;
          for (const auto name : fields) got += (got.empty() ? "" : ", ") + printable(name);
          fail(path, line_no, kColumnNames[col],
               std::string("a header column named ") + kColumnNames[col], "columns " + got);
        }
      continue;
    }

    if (fields.size() != columns.size())
      fail(path, line_no, "row",
           std::to_string(columns.size()) + " comma-separated values (as in the header)",
           std::to_string(fields.size()));
    if (out.r.size() >= kMaxRows)
      fail(path, line_no, "row", "at most " + std::to_string(kMaxRows) + " particles", "more");
    for (std::size_t i = 0; i < fields.size(); ++i) {
      const int col = columns[i];
      const std::string_view field = fields[i];
      double v = 0.0;
      const NumberStatus ns = parse_decimal(field, v);
      if (ns == NumberStatus::out_of_range ||
          (ns == NumberStatus::syntax && is_nonfinite_word(field)))
        fail(path, line_no, kColumnNames[col], "a finite number", in_quotes(field));
      if (ns == NumberStatus::syntax)
        fail(path, line_no, kColumnNames[col], "a number",
             field.empty() ? std::string("an empty field") : in_quotes(field));
      if (col == kR && !(v > 0.0))
        fail(path, line_no, kColumnNames[col], "a radius > 0 [m]", printable(field));
      targets[col]->push_back(v);
    }
    // Velocity columns absent from the header are zero when any velocity column is present.
    if (has_velocity)
      for (int col : {kVx, kVy, kOmega})
        if (targets[col]->size() < out.r.size()) targets[col]->push_back(0.0);
  }

  if (columns.empty())
    fail(path, std::max<std::size_t>(line_no, 1), "header",
         "a header line naming the columns (x, y, r)",
         line_no == 0 ? "an empty file" : "only blank and comment lines");
  if (out.r.empty())
    fail(path, header_line, "row", "at least one data row after the header", "none");
  return out;
}

} // namespace mhdem::io
