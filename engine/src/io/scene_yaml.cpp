// YAML scene files -> validated mhdem::Scene (see docs/configs.md for the format).
//
// Flow: read the file, parse it with yaml-cpp, apply the --set overrides to the YAML tree, then
// convert the tree into a Scene, checking every key, type and range on the way. Every error is a
// one-line ConfigError "FILE:LINE: key.path: expected ..., got ...".

#include "io/scene_yaml.hpp"
#include "io/number_text.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <limits>
#include <numbers>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <string_view>
#include <system_error>
#include <utility>
#include <vector>

#include "mhdem/errors.hpp"

namespace mhdem::io {
namespace {

namespace fs = std::filesystem;

constexpr const char* kDocumentPath = "(document)";  // the key path shown for the whole file
constexpr const char* kOverrideFile = "--set";       // the FILE shown for errors in overrides
constexpr std::int64_t kMaxCount = 10000000;         // generate: at most this many disks
constexpr std::int64_t kMaxUcmLayers = 100;          // ucm.layers: at most this many layers
constexpr std::int64_t kMaxGridCells = 10000;        // fluid.grid.cells.x/y: at most this many
constexpr std::uintmax_t kMaxSceneBytes = 64u << 20; // a scene file is small; refuse huge files
constexpr std::size_t kMaxShown = 60;                // characters of user text quoted in messages

// ---------------------------------------------------------------------------------------------
// Text helpers

// Length of the valid UTF-8 sequence starting at s[i], or 0.
std::size_t utf8_length(std::string_view s, std::size_t i) {
  const auto c = static_cast<unsigned char>(s[i]);
  const std::size_t n = c >= 0xc2 && c <= 0xdf   ? 2
                        : c >= 0xe0 && c <= 0xef ? 3
                        : c >= 0xf0 && c <= 0xf4 ? 4
                                                 : 0;
  if (n == 0 || i + n > s.size()) return 0;
  for (std::size_t k = 1; k < n; ++k)
    if ((static_cast<unsigned char>(s[i + k]) & 0xc0) != 0x80) return 0;
  return n;
}

// User text made safe for a one-line message: control bytes and invalid UTF-8 escaped as \xNN,
// long text cut.
std::string printable(std::string_view s, std::size_t max_shown = kMaxShown) {
  std::string out;
  for (std::size_t i = 0; i < s.size();) {
    if (out.size() >= max_shown) {
      out += "...";
      break;
    }
    const auto c = static_cast<unsigned char>(s[i]);
    if (c >= 0x20 && c < 0x7f) {
      out += static_cast<char>(c);
      ++i;
    } else if (const std::size_t n = c >= 0x80 ? utf8_length(s, i) : 0; n > 0) {
      out.append(s.substr(i, n));
      i += n;
    } else {
      static constexpr char kHex[] = "0123456789abcdef";
      out += "\\x";
      out += kHex[c >> 4];
      out += kHex[c & 0xf];
      ++i;
    }
  }
  return out;
}

std::string in_quotes(std::string_view s) {
  return std::string("'").append(printable(s)).append("'"); // appends only: see throw_at
}

// Shortest decimal text that reads back as exactly the same double.
std::string format_double(double v) {
  char buf[64];
  const auto res = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, res.ptr);
}

std::string join_path(const std::string& parent, const std::string& key) {
  return parent.empty() ? key : parent + "." + key;
}

// True if `path` is `prefix` or lies below it ("a.b" is below "a", "ab" is not).
bool path_within(const std::string& path, const std::string& prefix) {
  if (prefix.empty()) return true;
  if (path.size() < prefix.size() || path.compare(0, prefix.size(), prefix) != 0) return false;
  return path.size() == prefix.size() || path[prefix.size()] == '.';
}

bool is_digits(std::string_view s) {
  return !s.empty() && std::all_of(s.begin(), s.end(), [](char c) { return c >= '0' && c <= '9'; });
}

// An integer: [-+]? digits, in the range of T.
template <class T> NumberStatus parse_integer(std::string_view s, T& out) {
  std::string_view body = s;
  if (!body.empty() && body.front() == '+') body.remove_prefix(1);
  const std::string_view unsigned_part =
      (!body.empty() && body.front() == '-') ? body.substr(1) : body;
  if (!is_digits(unsigned_part)) return NumberStatus::syntax;
  const auto res = std::from_chars(body.data(), body.data() + body.size(), out);
  if (res.ec == std::errc::result_out_of_range) return NumberStatus::out_of_range;
  if (res.ec != std::errc() || res.ptr != body.data() + body.size())
    return NumberStatus::out_of_range; // e.g. a '-' sign for an unsigned type
  return NumberStatus::ok;
}

// What a node is, for the "got ..." part of a message.
std::string describe(const YAML::Node& node) {
  if (!node.IsDefined()) return "nothing";
  switch (node.Type()) {
  case YAML::NodeType::Null:
    return "null";
  case YAML::NodeType::Scalar:
    return in_quotes(node.Scalar());
  case YAML::NodeType::Sequence:
    return "a list";
  case YAML::NodeType::Map:
    return "a mapping";
  default:
    return "nothing";
  }
}

std::string join_names(std::initializer_list<const char*> names) {
  std::string out;
  for (const char* n : names) {
    if (!out.empty()) out += ", ";
    out += n;
  }
  return out;
}

[[noreturn]] void throw_at(const std::string& file, int line, const std::string& key_path,
                           const std::string& expected, const std::string& got) {
  // Appends only: GCC 12 gives a false -Wrestrict for `"literal" + std::string` at -O3.
  std::string msg = file;
  if (line >= 0) msg.append(":").append(std::to_string(line));
  // Without a line the error is about the file itself: no key path.
  if (line >= 0 || !key_path.empty())
    msg.append(": ").append(key_path.empty() ? std::string(kDocumentPath) : key_path);
  msg.append(": expected ").append(expected).append(", got ").append(got);
  std::replace_if(
      msg.begin(), msg.end(), [](char c) { return c == '\n' || c == '\r'; }, ' ');
  throw ConfigError(msg);
}

// ---------------------------------------------------------------------------------------------
// Reading the file

std::string read_scene_text(const std::string& path) {
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  if (!fs::exists(st)) throw_at(path, -1, "", "a readable scene file", "no such file");
  if (fs::is_directory(st)) throw_at(path, -1, "", "a readable scene file", "a directory");
  if (fs::is_regular_file(st)) {
    const std::uintmax_t size = fs::file_size(path, ec);
    if (!ec && size > kMaxSceneBytes)
      throw_at(path, -1, "", "a scene file of at most 64 MiB",
               "a file of " + std::to_string(size) + " bytes");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw_at(path, -1, "", "a readable scene file", "an unreadable file");
  std::string text;
  char buf[1 << 16];
  while (in) {
    in.read(buf, sizeof buf);
    text.append(buf, static_cast<std::size_t>(in.gcount()));
    if (text.size() > kMaxSceneBytes)
      throw_at(path, -1, "", "a scene file of at most 64 MiB", "a larger file");
  }
  if (in.bad()) throw_at(path, -1, "", "a readable scene file", "a read error");
  return text;
}

YAML::Node parse_scene_text(const std::string& path, const std::string& text) {
  std::vector<YAML::Node> docs;
  try {
    docs = YAML::LoadAll(text);
  } catch (const YAML::Exception& e) {
    throw_at(path, e.mark.is_null() ? 1 : e.mark.line + 1, "", "valid YAML", in_quotes(e.msg));
  }
  if (docs.empty() || (docs.size() == 1 && docs[0].IsNull()))
    throw_at(path, 1, "", "a mapping of scene keys", "an empty file");
  if (docs.size() > 1)
    throw_at(path, docs[1].Mark().is_null() ? 1 : docs[1].Mark().line + 1, "",
             "a single YAML document", std::to_string(docs.size()) + " documents");
  if (!docs[0].IsMap())
    throw_at(path, docs[0].Mark().is_null() ? 1 : docs[0].Mark().line + 1, "",
             "a mapping of scene keys", describe(docs[0]));
  return docs[0];
}

// ---------------------------------------------------------------------------------------------
// Overrides: "key.path=value", applied to the YAML tree. Returns the canonical path (list items
// by index) of the value that was set.

[[noreturn]] void override_fail(const std::string& key_path, const std::string& expected,
                                const std::string& got) {
  throw_at(kOverrideFile, 0, key_path.empty() ? "(override)" : key_path, expected, got);
}

std::string trim(std::string_view s) {
  const auto first = s.find_first_not_of(" \t");
  if (first == std::string_view::npos) return {};
  const auto last = s.find_last_not_of(" \t");
  return std::string(s.substr(first, last - first + 1));
}

// The child of a map with the given key, or an undefined node.
YAML::Node map_child(const YAML::Node& map, const std::string& key) {
  for (auto it = map.begin(); it != map.end(); ++it)
    if (it->first.IsScalar() && it->first.Scalar() == key) return it->second;
  return YAML::Node(YAML::NodeType::Undefined);
}

// Index of a list item addressed by index or by its `name`; -1 if there is none.
long list_index(const YAML::Node& list, const std::string& segment) {
  const auto size = static_cast<long>(list.size());
  if (is_digits(segment)) {
    long index = -1;
    const auto res = std::from_chars(segment.data(), segment.data() + segment.size(), index);
    if (res.ec == std::errc() && index < size) return index;
    return -1;
  }
  for (long i = 0; i < size; ++i) {
    const YAML::Node item = list[static_cast<std::size_t>(i)];
    if (!item.IsMap()) continue;
    const YAML::Node name = map_child(item, "name");
    if (name.IsScalar() && name.Scalar() == segment) return i;
  }
  return -1;
}

std::string apply_override(YAML::Node& root, const std::string& text) {
  const auto eq = text.find('=');
  if (eq == std::string::npos) override_fail("", "key.path=value", in_quotes(text));
  const std::string key = trim(std::string_view(text).substr(0, eq));
  const std::string value_text = trim(std::string_view(text).substr(eq + 1));
  std::vector<std::string> segments;
  {
    std::size_t start = 0;
    for (;;) {
      const auto dot = key.find('.', start);
      segments.push_back(key.substr(start, dot == std::string::npos ? dot : dot - start));
      if (dot == std::string::npos) break;
      start = dot + 1;
    }
  }
  for (const auto& s : segments)
    if (s.empty()) override_fail("", "key.path=value with non-empty keys", in_quotes(text));

  const YAML::Node value = [&] {
    try {
      return YAML::Load(value_text);
    } catch (const YAML::Exception& e) {
      override_fail(key, "a YAML value", in_quotes(value_text) + " (" + printable(e.msg) + ")");
    }
  }();

  YAML::Node cur = root;
  std::string canonical;
  for (std::size_t i = 0; i < segments.size(); ++i) {
    const std::string& seg = segments[i];
    const bool last = i + 1 == segments.size();
    if (cur.IsNull()) cur = YAML::Node(YAML::NodeType::Map); // replaces the null in the tree
    if (cur.IsMap()) {
      canonical = join_path(canonical, seg);
      if (last) {
        cur[seg] = value;
        break;
      }
      // Never `node = other` on a bound node: yaml-cpp would overwrite the node it refers to.
      YAML::Node child = map_child(cur, seg);
      if (!child.IsDefined()) {
        cur[seg] = YAML::Node(YAML::NodeType::Map);
        child.reset(map_child(cur, seg));
      }
      cur.reset(child);
    } else if (cur.IsSequence()) {
      const long index = list_index(cur, seg);
      if (index < 0)
        override_fail(join_path(canonical, seg),
                      "an index below " + std::to_string(cur.size()) + " or the name of an item",
                      in_quotes(seg));
      canonical = join_path(canonical, std::to_string(index));
      if (last) {
        cur[static_cast<std::size_t>(index)] = value;
        break;
      }
      YAML::Node child = cur[static_cast<std::size_t>(index)];
      cur.reset(child);
    } else {
      override_fail(canonical, "a mapping or a list to set " + in_quotes(seg) + " in",
                    describe(cur));
    }
  }
  return canonical;
}

// ---------------------------------------------------------------------------------------------
// Conversion of the tree into a Scene

struct Field {
  YAML::Node node;
  std::string path;
};

const char* kind_name(StageKind k) {
  switch (k) {
  case StageKind::move_walls:
    return "move_walls";
  case StageKind::relax:
    return "relax";
  case StageKind::generate:
    return "generate";
  case StageKind::consolidate:
    return "consolidate";
  case StageKind::monotonic:
    return "monotonic";
  case StageKind::cyclic:
    return "cyclic";
  case StageKind::hold:
    return "hold";
  case StageKind::activate_bonds:
    return "activate_bonds";
  }
  return "relax";
}

// "a relax stage", "an activate_bonds stage".
std::string a_kind(const std::string& kind) {
  const bool vowel =
      !kind.empty() && std::string_view("aeiou").find(kind.front()) != std::string_view::npos;
  return (vowel ? "an " : "a ") + kind;
}

const char* drainage_name(Stage::Drainage d) {
  return d == Stage::Drainage::undrained ? "undrained" : "drained";
}

// The drainage a stage runs with (physics.md §6.7, §7.1): unset = drained except cyclic.
Stage::Drainage resolved_drainage(const Stage& st) {
  if (st.drainage != Stage::Drainage::automatic) return st.drainage;
  return st.kind == StageKind::cyclic ? Stage::Drainage::undrained : Stage::Drainage::drained;
}

// Stage kinds that take a `drainage` key: not generate (drained, physics.md §6.7) nor the
// instantaneous activate_bonds.
bool takes_drainage(StageKind k) {
  return k != StageKind::generate && k != StageKind::activate_bonds;
}

const char* fluid_mode_name(FluidMode m) {
  switch (m) {
  case FluidMode::none:
    return "none";
  case FluidMode::lumped:
    return "lumped";
  case FluidMode::grid:
    return "grid";
  }
  return "none";
}

const char* modulus_temperature_name(ModulusTemperature t) {
  return t == ModulusTemperature::celsius_over_1C ? "celsius_over_1C" : "kelvin_over_273K";
}

const char* rate_measure_name(RateMeasure m) {
  switch (m) {
  case RateMeasure::bond_normal:
    return "bond_normal";
  case RateMeasure::bond_equivalent:
    return "bond_equivalent";
  case RateMeasure::macroscopic_axial:
    return "macroscopic_axial";
  }
  return "bond_normal";
}

const char* side_name(SideCondition c) {
  return c == SideCondition::drained ? "drained" : "no_flow";
}

const char* amplitude_name(CyclicAmplitude a) {
  switch (a) {
  case CyclicAmplitude::value:
    return "value";
  case CyclicAmplitude::fraction_of_qf:
    return "fraction_of_qf";
  case CyclicAmplitude::stress_ratio:
    return "stress_ratio";
  }
  return "fraction_of_qf";
}

// True if the first stage of the (not yet checked) tree is a generate stage: then UCM sizes the
// box and `walls` must be absent. The stages themselves are checked later.
bool first_stage_is_generate(const YAML::Node& stages) {
  if (!stages.IsDefined() || !stages.IsSequence() || stages.size() == 0) return false;
  const YAML::Node first = stages[0];
  if (!first.IsMap()) return false;
  const YAML::Node kind = map_child(first, "kind");
  return kind.IsScalar() && kind.Scalar() == "generate";
}

class Converter;

// A YAML mapping whose keys are checked against a list of allowed names.
class MapView {
public:
  MapView(Converter& conv, const Field& field, std::initializer_list<const char*> allowed);
  std::optional<Field> get(const std::string& key) const;
  Field require(const std::string& key) const;
  bool has(const std::string& key) const { return get(key).has_value(); }
  const std::string& path() const { return path_; }

private:
  Converter& conv_;
  std::string path_;
  std::vector<std::pair<std::string, YAML::Node>> entries_;
};

class Converter {
public:
  Converter(LoadedScene& out, std::vector<std::string> overridden)
      : out_(out)
      , overridden_(std::move(overridden)) {}

  // Line to record for `path` whose node (key or list item) is `mark_node`; 0 = from --set.
  int line_of(const std::string& path, const YAML::Node& mark_node) const {
    for (const auto& o : overridden_)
      if (path_within(path, o)) return 0;
    const YAML::Mark mark = mark_node.Mark();
    if (mark.is_null()) return 0; // created by an override
    return mark.line + 1;
  }
  void note(const std::string& path, const YAML::Node& mark_node) {
    out_.lines[path] = line_of(path, mark_node);
  }
  [[noreturn]] void fail(const std::string& path, const std::string& expected,
                         const std::string& got) const {
    out_.fail(path, expected, got);
  }

  // -- scalars ---------------------------------------------------------------------------------

  // The scalar text of a plain (unquoted) scalar, or fail with `what` expected.
  const std::string& plain_scalar(const Field& f, const std::string& what) const {
    if (!f.node.IsScalar()) fail(f.path, what, describe(f.node));
    if (f.node.Tag() != "?") fail(f.path, what, "the string " + in_quotes(f.node.Scalar()));
    return f.node.Scalar();
  }

  double number(const Field& f) const {
    const std::string& s = plain_scalar(f, "a number");
    double v = 0.0;
    switch (parse_decimal(s, v)) {
    case NumberStatus::ok:
      return v;
    case NumberStatus::out_of_range:
      fail(f.path, "a finite number", in_quotes(s));
    case NumberStatus::syntax:
      break;
    }
    if (is_nonfinite_word(s)) fail(f.path, "a finite number", in_quotes(s));
    fail(f.path, "a number", in_quotes(s));
  }

  template <class Pred> double number_if(const Field& f, const std::string& what, Pred ok) const {
    const double v = number(f);
    if (!ok(v)) fail(f.path, what, printable(f.node.Scalar()));
    return v;
  }

  template <class T, class Pred>
  T integer_if(const Field& f, const std::string& what, Pred ok) const {
    const std::string& s = plain_scalar(f, "an integer");
    T v{};
    switch (parse_integer(s, v)) {
    case NumberStatus::ok:
      if (!ok(v)) fail(f.path, what, printable(s));
      return v;
    case NumberStatus::out_of_range:
      fail(f.path, what, printable(s));
    case NumberStatus::syntax:
      break;
    }
    fail(f.path, "an integer", in_quotes(s));
  }

  bool boolean(const Field& f) const {
    const std::string& s = plain_scalar(f, "true or false");
    if (s == "true" || s == "True" || s == "TRUE") return true;
    if (s == "false" || s == "False" || s == "FALSE") return false;
    fail(f.path, "true or false", in_quotes(s));
  }

  // Any scalar, quoted or not; null is not a string.
  std::string text(const Field& f) const {
    if (!f.node.IsScalar()) fail(f.path, "a string", describe(f.node));
    if (f.node.Scalar().empty()) fail(f.path, "a non-empty string", "''");
    return f.node.Scalar();
  }

  std::string choice(const Field& f, std::initializer_list<const char*> names) const {
    const std::string expected = "one of: " + join_names(names);
    if (!f.node.IsScalar()) fail(f.path, expected, describe(f.node));
    const std::string& s = f.node.Scalar();
    for (const char* n : names)
      if (s == n) return s;
    fail(f.path, expected, in_quotes(s));
  }

  // -- sections --------------------------------------------------------------------------------

  void convert(const YAML::Node& root);

private:
  void materials(const Field& f);
  void damping(const Field& f);
  void particles(const Field& f, const std::string& scene_path);
  void walls(const Field& f);
  void effects(const Field& f);
  void time_step(const Field& f);
  void neighbour(const Field& f);
  void servo(const Field& f);
  void gravity(const Field& f);
  void mh(const Field& f);
  void fluid(const Field& f);
  void stages(const Field& f);
  Stage stage(const Field& f, std::size_t index);
  StageKind stage_kind(const Field& f) const;
  void outputs(const Field& f);
  void record(const Field& f);
  std::vector<RequestedSnapshot> requested_values(const Field& f, const std::string& what,
                                                  bool non_negative_only);
  void ucm_box(const MapView& particles);
  void check_fit(const MapView& particles, bool ucm) const;
  std::string existing_file(const Field& file, const std::string& scene_path) const;

  LoadedScene& out_;
  std::vector<std::string> overridden_;
  std::optional<MapView> particles_view_;
};

MapView::MapView(Converter& conv, const Field& field, std::initializer_list<const char*> allowed)
    : conv_(conv)
    , path_(field.path) {
  if (!field.node.IsMap()) conv.fail(path_, "a mapping", describe(field.node));
  for (auto it = field.node.begin(); it != field.node.end(); ++it) {
    const YAML::Node key = it->first; // a copy: `it->` yields a temporary proxy
    if (!key.IsScalar()) {
      conv.note(path_, key);
      conv.fail(path_, "keys that are names (one of: " + join_names(allowed) + ")", describe(key));
    }
    const std::string& name = key.Scalar();
    const std::string sub = join_path(path_, name);
    conv.note(sub, key);
    if (std::find_if(allowed.begin(), allowed.end(), [&](const char* a) { return name == a; }) ==
        allowed.end())
      conv.fail(sub, "one of: " + join_names(allowed), in_quotes(name));
    for (const auto& e : entries_)
      if (e.first == name) conv.fail(sub, "each key once", in_quotes(name) + " again");
    entries_.emplace_back(name, it->second);
  }
}

std::optional<Field> MapView::get(const std::string& key) const {
  for (const auto& e : entries_)
    if (e.first == key) return Field{e.second, join_path(path_, key)};
  return std::nullopt;
}

Field MapView::require(const std::string& key) const {
  auto f = get(key);
  if (!f) conv_.fail(join_path(path_, key), "a value (the key is required)", "nothing");
  return *f;
}

const auto positive = [](double v) { return v > 0.0; };
const auto non_negative = [](double v) { return v >= 0.0; };

void Converter::convert(const YAML::Node& root) {
  Scene& s = out_.scene;
  const MapView top(*this, Field{root, ""},
                    {"name", "seed", "thickness", "materials", "damping", "particles", "walls",
                     "effects", "gravity", "mh", "fluid", "time_step", "neighbour", "servo",
                     "stages", "outputs"});

  s.name = text(top.require("name"));
  if (auto f = top.get("seed"))
    s.seed =
        integer_if<std::uint64_t>(*f, "a non-negative integer", [](std::uint64_t) { return true; });
  if (auto f = top.get("thickness")) s.thickness = number_if(*f, "a number > 0 [m]", positive);
  if (auto f = top.get("materials")) materials(*f);
  if (auto f = top.get("effects")) effects(*f);
  if (auto f = top.get("damping")) damping(*f);
  if (auto f = top.get("gravity")) gravity(*f);
  if (auto f = top.get("mh")) mh(*f);
  const auto fluid_field = top.get("fluid");
  if (fluid_field) fluid(*fluid_field);
  if (s.effects.pore_fluid && !fluid_field)
    fail("effects", "a fluid block with mode lumped or grid for the pore_fluid effect",
         "no fluid block");
  // The fluid feels the body force of the scene (physics.md §6.1), or none.
  s.fluid.grid.gravity = s.effects.gravity ? s.gravity : std::array<double, 2>{0.0, 0.0};
  // A first stage of kind generate (UCM) sizes the box itself, from the particles and its ucm
  // block: then there are no walls to give.
  const auto stages_field = top.get("stages");
  const bool ucm = stages_field && first_stage_is_generate(stages_field->node);
  if (ucm) {
    if (auto f = top.get("walls"))
      fail(f->path, "no walls when the first stage is generate (UCM sizes the box)", "walls");
  } else {
    walls(top.require("walls"));
  }
  particles(top.require("particles"), s.source_file);
  if (ucm && s.particles.kind != ParticleSourceKind::generate) {
    const Field source = particles_view_->require("source");
    fail(source.path, "generate when the first stage is generate (UCM places the disks)",
         in_quotes(source.node.Scalar()));
  }
  if (auto f = top.get("time_step")) time_step(*f);
  if (auto f = top.get("neighbour")) neighbour(*f);
  if (auto f = top.get("servo")) servo(*f);
  stages(top.require("stages"));
  if (auto f = top.get("outputs")) outputs(*f);

  if (s.effects.bonds && std::none_of(s.stages.begin(), s.stages.end(), [](const Stage& st) {
        return st.kind == StageKind::activate_bonds;
      }))
    fail("effects", "an activate_bonds stage to create the bonds", "no activate_bonds stage");
  // Unset drainage resolved, so that the resolved configuration states it.
  if (s.effects.pore_fluid)
    for (Stage& st : s.stages)
      if (takes_drainage(st.kind)) st.drainage = resolved_drainage(st);

  // Consistency between sections.
  if (auto f = top.get("damping"); f && !s.effects.viscous_damping)
    fail(f->path, "the viscous_damping effect to be declared", "no such effect");
  if (ucm) ucm_box(*particles_view_);
  if (s.particles.kind == ParticleSourceKind::generate) check_fit(*particles_view_, ucm);
  if (std::isnan(s.neighbour.skin) && s.particles.kind == ParticleSourceKind::generate)
    s.neighbour.skin = 0.2 * s.particles.d_min;
  // A bond must stay in the neighbour list: max_gap below half the skin (when the skin is known
  // here; otherwise app::prepare_run checks it once the disks are read).
  if (!std::isnan(s.neighbour.skin))
    for (std::size_t k = 0; k < s.stages.size(); ++k)
      if (s.stages[k].kind == StageKind::activate_bonds &&
          s.stages[k].bonding.max_gap >= 0.5 * s.neighbour.skin)
        fail("stages." + std::to_string(k) + ".bonding.max_gap",
             "a gap below half the neighbour skin (< " + format_double(0.5 * s.neighbour.skin) +
                 " m; raise neighbour.skin or lower max_gap)",
             format_double(s.stages[k].bonding.max_gap));
}

void Converter::materials(const Field& f) {
  const MapView m(*this, f, {"particle", "wall"});
  if (auto pf = m.get("particle")) {
    ParticleMaterial& p = out_.scene.particle;
    const MapView pm(*this, *pf,
                     {"density", "kn", "ks", "kn_over_kun", "friction", "rolling_beta"});
    if (auto x = pm.get("density")) p.density = number_if(*x, "a number > 0 [kg/m^3]", positive);
    if (auto x = pm.get("kn")) p.kn = number_if(*x, "a number > 0 [N/m]", positive);
    if (auto x = pm.get("ks")) p.ks = number_if(*x, "a number > 0 [N/m]", positive);
    if (auto x = pm.get("kn_over_kun"))
      p.kn_over_kun = number_if(*x, "a number in (0, 1]", [](double v) { return v > 0 && v <= 1; });
    if (auto x = pm.get("friction")) p.friction = number_if(*x, "a number >= 0", non_negative);
    if (auto x = pm.get("rolling_beta"))
      p.rolling_beta = number_if(*x, "a number >= 0", non_negative);
  }
  if (auto wf = m.get("wall")) {
    WallMaterial& w = out_.scene.wall;
    const MapView wm(*this, *wf, {"kn", "ks", "friction"});
    if (auto x = wm.get("kn")) w.kn = number_if(*x, "a number > 0 [N/m]", positive);
    if (auto x = wm.get("ks")) w.ks = number_if(*x, "a number > 0 [N/m]", positive);
    if (auto x = wm.get("friction")) w.friction = number_if(*x, "a number >= 0", non_negative);
  }
}

void Converter::damping(const Field& f) {
  Damping& d = out_.scene.damping;
  const MapView m(*this, f, {"restitution", "calibration"});
  if (auto x = m.get("restitution"))
    d.restitution = number_if(*x, "a number in (0, 1]", [](double v) { return v > 0 && v <= 1; });
  if (auto x = m.get("calibration"))
    d.calibration = choice(*x, {"exact", "paper_eq25"}) == "exact"
                        ? RestitutionCalibration::exact
                        : RestitutionCalibration::paper_eq25;
}

void Converter::particles(const Field& f, const std::string& scene_path) {
  ParticleSource& p = out_.scene.particles;
  particles_view_.emplace(*this, f,
                          std::initializer_list<const char*>{"source", "count", "diameter",
                                                             "packing_fraction", "file",
                                                             "snapshot"});
  const MapView& m = *particles_view_;
  const std::string source = choice(m.require("source"), {"generate", "csv", "snapshot"});
  p.kind = source == "generate" ? ParticleSourceKind::generate
           : source == "csv"    ? ParticleSourceKind::csv
                                : ParticleSourceKind::snapshot;

  const auto not_applicable = [&](const char* key, const char* applies_to) {
    if (auto x = m.get(key))
      fail(x->path,
           std::string("no ") + key + " for source " + source + " (it applies to " + applies_to +
               ")",
           describe(x->node));
  };

  if (p.kind == ParticleSourceKind::generate) {
    not_applicable("file", "sources csv and snapshot");
    not_applicable("snapshot", "source snapshot");
    p.count = static_cast<int>(integer_if<std::int64_t>(
        m.require("count"), "an integer in [1, " + std::to_string(kMaxCount) + "]",
        [](std::int64_t v) { return v >= 1 && v <= kMaxCount; }));
    if (auto x = m.get("diameter")) {
      const MapView d(*this, *x, {"min", "max"});
      p.d_min = number_if(d.require("min"), "a number > 0 [m]", positive);
      const Field max = d.require("max");
      const double dmin = p.d_min;
      p.d_max = number_if(max, "a number >= min (" + format_double(dmin) + ") [m]",
                          [dmin](double v) { return v >= dmin; });
    }
    if (auto x = m.get("packing_fraction"))
      p.packing_fraction =
          number_if(*x, "a number in (0, 0.55]", [](double v) { return v > 0 && v <= 0.55; });
    return;
  }

  not_applicable("count", "source generate");
  not_applicable("diameter", "source generate");
  not_applicable("packing_fraction", "source generate");
  if (p.kind == ParticleSourceKind::csv) not_applicable("snapshot", "source snapshot");

  p.file = existing_file(m.require("file"), scene_path);

  if (p.kind == ParticleSourceKind::snapshot)
    if (auto x = m.get("snapshot"))
      p.snapshot = static_cast<int>(integer_if<std::int64_t>(
          *x, "an integer >= -1 (-1 = the last snapshot)",
          [](std::int64_t v) { return v >= -1 && v <= std::numeric_limits<int>::max(); }));
}

// The resolved path of an existing, readable file: a relative path is relative to the folder of
// the scene file; the result is absolute and lexically normal.
std::string Converter::existing_file(const Field& file, const std::string& scene_path) const {
  const std::string given = text(file);
  fs::path resolved(given);
  if (resolved.is_relative()) resolved = fs::path(scene_path).parent_path() / resolved;
  std::error_code ec;
  const fs::path absolute = fs::absolute(resolved, ec);
  if (!ec) resolved = absolute;
  resolved = resolved.lexically_normal();
  const fs::file_status st = fs::status(resolved, ec);
  const auto bad_file = [&](const char* what) {
    fail(file.path, "a readable file",
         in_quotes(given) + " (" + what + ": " + printable(resolved.string(), 4096) + ")");
  };
  if (!fs::exists(st)) bad_file("no such file");
  if (fs::is_directory(st)) bad_file("a directory");
  if (!std::ifstream(resolved, std::ios::binary)) bad_file("unreadable");
  return resolved.string();
}

// The provisional box of a UCM specimen, {0, W, 0, 2H}: W H = A_s (1 + e_t) with A_s the solid
// area of the disks (mean squared diameter E[d^2]) and H = aspect_ratio x W.
void Converter::ucm_box(const MapView& m) {
  Scene& s = out_.scene;
  const ParticleSource& p = s.particles;
  const UcmSettings& u = s.stages.front().ucm;
  const double mean_d2 = (p.d_min * p.d_min + p.d_min * p.d_max + p.d_max * p.d_max) / 3.0;
  const double solid_area = static_cast<double>(p.count) * std::numbers::pi * mean_d2 / 4.0;
  const double width = std::sqrt(solid_area * (1.0 + u.void_ratio) / u.aspect_ratio);
  const double height = u.aspect_ratio * width;
  if (!(width > 0.0) || !std::isfinite(2.0 * height))
    fail(join_path(m.path(), "diameter"),
         "diameters that give a finite, non-empty UCM box (width " + format_double(width) +
             " m, height " + format_double(2.0 * height) + " m)",
         "{min: " + format_double(p.d_min) + ", max: " + format_double(p.d_max) + "}");
  s.box = Box{0.0, width, 0.0, 2.0 * height};
}

void Converter::check_fit(const MapView& m, bool ucm) const {
  const Scene& s = out_.scene;
  const ParticleSource& p = s.particles;
  const double area = (s.box.x_max - s.box.x_min) * (s.box.y_max - s.box.y_min);
  const double mean_d2 = (p.d_min * p.d_min + p.d_min * p.d_max + p.d_max * p.d_max) / 3.0;
  const double capacity = p.packing_fraction * area / (std::numbers::pi * mean_d2 / 4.0);
  if (ucm) {
    // The box grows with the count: only the packing fraction decides, capacity / count =
    // 2 packing_fraction (1 + void_ratio). A relative slack absorbs the rounding of the box.
    if (static_cast<double>(p.count) <= capacity * (1.0 + 1e-12)) return;
    const double needed = 1.0 / (2.0 * (1.0 + s.stages.front().ucm.void_ratio));
    fail(join_path(m.path(), "packing_fraction"),
         "a number >= 1 / (2 (1 + ucm.void_ratio)) = " + format_double(needed) +
             " (the disks must fit the provisional UCM box, twice the specimen height)",
         format_double(p.packing_fraction));
  }
  if (static_cast<double>(p.count) <= capacity) return;
  const double n = std::isnan(capacity) ? 0.0 : std::floor(capacity);
  fail(m.require("count").path,
       "at most " + std::to_string(static_cast<std::int64_t>(n)) +
           " disks to fit the walls at packing_fraction " + format_double(p.packing_fraction),
       std::to_string(p.count));
}

void Converter::walls(const Field& f) {
  Box& b = out_.scene.box;
  const MapView m(*this, f, {"x_min", "x_max", "y_min", "y_max"});
  const auto any = [](double) { return true; };
  b.x_min = number_if(m.require("x_min"), "a number [m]", any);
  const double x_min = b.x_min;
  b.x_max = number_if(m.require("x_max"), "a number > x_min (" + format_double(x_min) + ") [m]",
                      [x_min](double v) { return v > x_min; });
  b.y_min = number_if(m.require("y_min"), "a number [m]", any);
  const double y_min = b.y_min;
  b.y_max = number_if(m.require("y_max"), "a number > y_min (" + format_double(y_min) + ") [m]",
                      [y_min](double v) { return v > y_min; });
}

void Converter::effects(const Field& f) {
  Effects& e = out_.scene.effects;
  if (!f.node.IsSequence()) fail(f.path, "a list of effect names", describe(f.node));
  e = Effects{false, false, false, false, false, false};
  std::vector<std::string> seen;
  for (std::size_t i = 0; i < f.node.size(); ++i) {
    const Field item{f.node[i], join_path(f.path, std::to_string(i))};
    note(item.path, item.node);
    const std::string name = choice(item, {"contacts", "rolling_resistance", "viscous_damping",
                                           "bonds", "pore_fluid", "gravity"});
    if (std::find(seen.begin(), seen.end(), name) != seen.end())
      fail(item.path, "each effect listed once", in_quotes(name) + " again");
    seen.push_back(name);
    if (name == "contacts") e.contacts = true;
    if (name == "rolling_resistance") e.rolling_resistance = true;
    if (name == "viscous_damping") e.viscous_damping = true;
    if (name == "bonds") e.bonds = true;
    if (name == "pore_fluid") e.pore_fluid = true;
    if (name == "gravity") e.gravity = true;
  }
  if (!e.contacts) {
    std::string got = "[";
    for (const auto& n : seen) got += (got.size() > 1 ? ", " : "") + n;
    fail(f.path, "a list that contains contacts", got + "]");
  }
}

void Converter::time_step(const Field& f) {
  TimeStep& t = out_.scene.time_step;
  const MapView m(*this, f, {"mode", "safety", "value"});
  if (auto x = m.get("mode")) t.automatic = choice(*x, {"auto", "fixed"}) == "auto";
  if (auto x = m.get("safety"))
    t.safety = number_if(*x, "a number in (0, 1]", [](double v) { return v > 0 && v <= 1; });
  const auto value = m.get("value");
  if (t.automatic) {
    if (value)
      fail(value->path, "no value with mode auto (the step is computed; use mode: fixed)",
           describe(value->node));
    return;
  }
  const Field v = value ? *value : m.require("value");
  t.fixed = number_if(v, "a number > 0 [s]", positive);
}

void Converter::neighbour(const Field& f) {
  const MapView m(*this, f, {"skin"});
  if (auto x = m.get("skin"))
    out_.scene.neighbour.skin = number_if(*x, "a number > 0 [m]", positive);
}

void Converter::servo(const Field& f) {
  Servo& v = out_.scene.servo;
  const MapView m(*this, f, {"alpha", "max_velocity", "integral_gain"});
  if (auto x = m.get("alpha"))
    v.alpha = number_if(*x, "a number in (0, 1]", [](double a) { return a > 0 && a <= 1; });
  if (auto x = m.get("max_velocity"))
    v.max_velocity = number_if(*x, "a number > 0 [m/s]", positive);
  if (auto x = m.get("integral_gain"))
    v.integral_gain = number_if(*x, "a number in [0, 1)", [](double a) { return a >= 0 && a < 1; });
}

void Converter::gravity(const Field& f) {
  if (!out_.scene.effects.gravity)
    fail(f.path, "the gravity effect to be declared", "no such effect");
  const MapView m(*this, f, {"x", "y"});
  const auto any = [](double) { return true; };
  out_.scene.gravity[0] = number_if(m.require("x"), "a number [m/s^2]", any);
  out_.scene.gravity[1] = number_if(m.require("y"), "a number [m/s^2]", any);
}

void Converter::mh(const Field& f) {
  MhBondParameters& b = out_.scene.mh;
  if (!out_.scene.effects.bonds) fail(f.path, "the bonds effect to be declared", "no such effect");
  const MapView m(*this, f,
                  {"temperature", "density", "atmospheric_pressure", "water_density_4c",
                   "modulus_temperature", "strength", "rate", "rolling_length", "friction",
                   "max_width_ratio", "residual_coefficient"});
  const auto any = [](double) { return true; };
  const auto temperature_choice = [&](const Field& x) {
    return choice(x, {"celsius_over_1C", "kelvin_over_273K"}) == "celsius_over_1C"
               ? ModulusTemperature::celsius_over_1C
               : ModulusTemperature::kelvin_over_273K;
  };
  if (auto x = m.get("temperature")) b.temperature = number_if(*x, "a number > 0 [K]", positive);
  if (auto x = m.get("density")) b.density = number_if(*x, "a number > 0 [kg/m^3]", positive);
  if (auto x = m.get("atmospheric_pressure"))
    b.atmospheric_pressure = number_if(*x, "a number > 0 [Pa]", positive);
  if (auto x = m.get("water_density_4c"))
    b.water_density_4c = number_if(*x, "a number > 0 [kg/m^3]", positive);
  if (auto x = m.get("modulus_temperature")) b.modulus_temperature = temperature_choice(*x);

  if (auto sf = m.get("strength")) {
    const MapView sm(*this, *sf, {"form", "linear", "paper_form"});
    if (auto x = sm.get("form"))
      b.strength_form = choice(*x, {"linear", "paper_form"}) == "linear"
                            ? PeakStrengthForm::linear
                            : PeakStrengthForm::paper_form;
    const char* form = b.strength_form == PeakStrengthForm::linear ? "linear" : "paper_form";
    const auto for_form = [&](const char* key, PeakStrengthForm applies) {
      auto x = sm.get(key);
      if (x && b.strength_form != applies)
        fail(x->path,
             std::string("no ") + key + " with form " + form + " (it applies to form " + key + ")",
             describe(x->node));
      return x;
    };
    if (auto lf = for_form("linear", PeakStrengthForm::linear)) {
      LinearPeakStrength& c = b.linear_strength;
      const MapView v(*this, *lf,
                      {"q_ref", "sigma_ref", "t_ref", "rho_ref", "k_sigma", "k_t", "k_rho"});
      if (auto x = v.get("q_ref")) c.q_ref = number_if(*x, "a number > 0 [Pa]", positive);
      if (auto x = v.get("sigma_ref"))
        c.sigma_ref = number_if(*x, "a number >= 0 [Pa]", non_negative);
      if (auto x = v.get("t_ref")) c.t_ref = number_if(*x, "a number > 0 [K]", positive);
      if (auto x = v.get("rho_ref")) c.rho_ref = number_if(*x, "a number > 0 [kg/m^3]", positive);
      if (auto x = v.get("k_sigma"))
        c.k_sigma = number_if(*x, "a number >= 0 (N_phi = 1 + k_sigma >= 1)", non_negative);
      if (auto x = v.get("k_t")) c.k_t = number_if(*x, "a number [Pa/K]", any);
      if (auto x = v.get("k_rho")) c.k_rho = number_if(*x, "a number [Pa]", any);
    }
    if (auto pf = for_form("paper_form", PeakStrengthForm::paper_form)) {
      PaperFormPeakStrength& c = b.paper_strength;
      const MapView v(*this, *pf, {"a1", "a2", "a3", "a4", "temperature"});
      if (auto x = v.get("a1"))
        c.a1 = number_if(*x, "a number >= 0 (N_phi = 1 + a1 >= 1)", non_negative);
      if (auto x = v.get("a2")) c.a2 = number_if(*x, "a number", any);
      if (auto x = v.get("a3")) c.a3 = number_if(*x, "a number", any);
      if (auto x = v.get("a4")) c.a4 = number_if(*x, "a number", any);
      if (auto x = v.get("temperature")) c.temperature = temperature_choice(*x);
    }
  }

  if (auto rf = m.get("rate")) {
    RateCoefficient& c = b.rate;
    const MapView v(
        *this, *rf,
        {"a", "b", "t_star", "sign_fix", "min_rate", "min_strength_fraction", "measure"});
    if (auto x = v.get("a")) c.a = number_if(*x, "a number", any);
    if (auto x = v.get("b")) c.b = number_if(*x, "a number", any);
    if (auto x = v.get("t_star")) c.t_star = number_if(*x, "a number > 0 [K]", positive);
    if (auto x = v.get("sign_fix")) c.sign_fix = boolean(*x);
    if (auto x = v.get("min_rate")) c.min_rate = number_if(*x, "a number > 0 [%/min]", positive);
    if (auto x = v.get("min_strength_fraction"))
      c.min_strength_fraction =
          number_if(*x, "a number in [0, 1]", [](double a) { return a >= 0 && a <= 1; });
    if (auto x = v.get("measure")) {
      const std::string r = choice(*x, {"bond_normal", "bond_equivalent", "macroscopic_axial"});
      b.rate_measure = r == "bond_normal"       ? RateMeasure::bond_normal
                       : r == "bond_equivalent" ? RateMeasure::bond_equivalent
                                                : RateMeasure::macroscopic_axial;
    }
  }

  if (auto x = m.get("rolling_length"))
    b.rolling_length = choice(*x, {"bond_width", "common_radius"}) == "bond_width"
                           ? RollingLengthFactor::bond_width
                           : RollingLengthFactor::common_radius;
  if (auto x = m.get("friction")) b.friction = number_if(*x, "a number >= 0", non_negative);
  if (auto x = m.get("max_width_ratio"))
    b.max_width_ratio =
        number_if(*x, "a number in (0, 2)", [](double v) { return v > 0 && v < 2; });
  if (auto x = m.get("residual_coefficient")) {
    number_if(*x, "0 (no residual bond strength is modelled: physics.md §1.6 gives no value)",
              [](double v) { return v == 0.0; });
    b.residual_coefficient = 0.0; // also for -0
  }
}

void Converter::fluid(const Field& f) {
  PoreFluid& p = out_.scene.fluid;
  const MapView m(*this, f,
                  {"mode", "pressure", "coupling_interval", "boundary_pressure", "eos", "grid"});
  const auto mode = m.get("mode");
  if (mode) {
    const std::string name = choice(*mode, {"none", "lumped", "grid"});
    p.mode = name == "none"     ? FluidMode::none
             : name == "lumped" ? FluidMode::lumped
                                : FluidMode::grid;
  }
  const std::string mode_name = fluid_mode_name(p.mode);
  const bool pore_fluid = out_.scene.effects.pore_fluid;
  if (p.mode != FluidMode::none && !pore_fluid)
    fail(mode->path,
         "the pore_fluid effect to be declared (mode " + mode_name + " simulates the fluid)",
         "no such effect");
  if (p.mode == FluidMode::none && pore_fluid)
    fail(join_path(f.path, "mode"), "lumped or grid with the pore_fluid effect",
         mode ? "'none'" : "nothing (the default is none)");

  if (auto x = m.get("pressure")) p.pressure = number_if(*x, "a number > 0 [Pa]", positive);

  const auto simulated = [&](const char* key) {
    auto x = m.get(key);
    if (x && p.mode == FluidMode::none)
      fail(x->path,
           std::string("no ") + key +
               " with mode none (no fluid is simulated; it applies to modes lumped and grid)",
           describe(x->node));
    return x;
  };
  if (auto x = simulated("coupling_interval"))
    p.coupling_interval = static_cast<int>(integer_if<std::int64_t>(
        *x, "an integer >= 1 [DEM steps], or 0 for the default of the mode",
        [](std::int64_t v) { return v >= 0 && v <= std::numeric_limits<int>::max(); }));
  if (auto x = simulated("boundary_pressure"))
    p.boundary = choice(*x, {"walls", "particles"}) == "walls" ? BoundaryPressureMode::walls
                                                               : BoundaryPressureMode::particles;
  // Unset: every DEM step (docs/accuracy.md: a longer interval lags the stiff undrained fluid).
  if (p.coupling_interval == 0 && p.mode != FluidMode::none)
    p.coupling_interval = 1; // every step: a lagged stiff fluid pumps energy in (docs/accuracy.md)

  if (auto ef = simulated("eos")) {
    SeawaterParameters& e = p.eos;
    const MapView v(*this, *ef,
                    {"salinity", "temperature_C", "reference_density", "reference_pressure"});
    if (auto x = v.get("salinity"))
      e.salinity = number_if(*x, "a number in [0, 1000) [per mille]",
                             [](double s) { return s >= 0 && s < 1000; });
    if (auto x = v.get("temperature_C"))
      e.temperature_C = number_if(*x, "a number in (-30, 100) [degrees C]",
                                  [](double t) { return t > -30 && t < 100; });
    if (auto x = v.get("reference_density"))
      e.reference_density = number_if(*x, "a number > 0 [kg/m^3]", positive);
    if (auto x = v.get("reference_pressure"))
      e.reference_pressure = number_if(*x, "a number > 0 [Pa]", positive);
  }

  const auto gf = m.get("grid");
  if (gf && p.mode != FluidMode::grid)
    fail(gf->path, "no grid with mode " + mode_name + " (it applies to mode grid)",
         describe(gf->node));
  GridFluidParameters& g = p.grid;
  // Drained sides hold the initial pore pressure unless told otherwise (physics.md §6.7).
  if (p.mode == FluidMode::grid) g.drained_pressure = p.pressure;
  if (!gf) return;
  const MapView v(*this, *gf,
                  {"cells", "viscosity", "drag_porosity", "sides", "drained_pressure", "momentum"});
  if (auto x = v.get("momentum"))
    g.fluid_inertia = choice(*x, {"quasi_steady", "transient"}) == "transient";
  if (auto cf = v.get("cells")) {
    const MapView c(*this, *cf, {"x", "y"});
    const std::string what = "an integer in [1, " + std::to_string(kMaxGridCells) + "]";
    const auto cells_ok = [](std::int64_t n) { return n >= 1 && n <= kMaxGridCells; };
    g.nx = static_cast<int>(integer_if<std::int64_t>(c.require("x"), what, cells_ok));
    g.ny = static_cast<int>(integer_if<std::int64_t>(c.require("y"), what, cells_ok));
  }
  if (auto x = v.get("viscosity")) g.viscosity = number_if(*x, "a number > 0 [Pa s]", positive);
  if (auto x = v.get("drag_porosity"))
    g.drag_porosity = choice(*x, {"raw2d", "equivalent3d"}) == "raw2d" ? PorosityMode::raw2d
                                                                       : PorosityMode::equivalent3d;
  if (auto sf = v.get("sides")) {
    const MapView sv(*this, *sf, {"left", "right", "bottom", "top"});
    const char* names[kWallCount] = {"left", "right", "bottom", "top"};
    for (int w = 0; w < kWallCount; ++w)
      if (auto x = sv.get(names[w]))
        g.sides[w] = choice(*x, {"no_flow", "drained"}) == "no_flow" ? SideCondition::no_flow
                                                                     : SideCondition::drained;
  }
  if (auto x = v.get("drained_pressure"))
    g.drained_pressure = number_if(*x, "a number > 0 [Pa]", positive);
}

void Converter::stages(const Field& f) {
  auto& stages = out_.scene.stages;
  if (!f.node.IsSequence()) fail(f.path, "a list of stages", describe(f.node));
  if (f.node.size() == 0) fail(f.path, "at least one stage", "an empty list");
  for (std::size_t i = 0; i < f.node.size(); ++i) {
    const Field item{f.node[i], join_path(f.path, std::to_string(i))};
    note(item.path, item.node);
    Stage st = stage(item, i);
    if (st.kind == StageKind::activate_bonds)
      for (std::size_t j = 0; j < stages.size(); ++j)
        if (stages[j].kind == StageKind::activate_bonds)
          fail(join_path(item.path, "kind"),
               "activate_bonds at most once (stages." + std::to_string(j) +
                   " creates the bonds already)",
               "activate_bonds");
    for (std::size_t j = 0; j < stages.size(); ++j)
      if (stages[j].name == st.name)
        fail(join_path(item.path, "name"),
             "a unique stage name (stages." + std::to_string(j) + " has it already)",
             in_quotes(st.name));
    stages.push_back(std::move(st));
  }
}

StageKind Converter::stage_kind(const Field& f) const {
  const std::string k = choice(f, {"move_walls", "relax", "generate", "consolidate", "monotonic",
                                   "cyclic", "hold", "activate_bonds"});
  for (StageKind kind :
       {StageKind::move_walls, StageKind::relax, StageKind::generate, StageKind::consolidate,
        StageKind::monotonic, StageKind::cyclic, StageKind::activate_bonds})
    if (k == kind_name(kind)) return kind;
  return StageKind::hold;
}

Stage Converter::stage(const Field& f, std::size_t index) {
  using K = StageKind;
  Stage st;
  const MapView m(*this, f,
                  {"name",
                   "kind",
                   "wall_velocity",
                   "local_damping",
                   "friction",
                   "ucm",
                   "stress",
                   "stress_tolerance",
                   "strain_rate",
                   "time_scale",
                   "inertial_warning",
                   "inertial_error",
                   "amplitude",
                   "q_cyc",
                   "q_cyc_fraction",
                   "q_f",
                   "q_f_from",
                   "stress_ratio",
                   "liquefaction_strain",
                   "liquefaction_p_ratio",
                   "bonding",
                   "drainage",
                   "end",
                   "max_steps"});
  st.name = text(m.require("name"));
  if (auto x = m.get("kind")) {
    st.kind = stage_kind(*x);
    if (st.kind == K::generate && index > 0)
      fail(x->path,
           "generate only as the first stage, at most once (it creates the specimen; this is "
           "stage " +
               std::to_string(index) + ")",
           "generate");
    if (st.kind == K::activate_bonds && !out_.scene.effects.bonds)
      fail(x->path, "the bonds effect to be declared for an activate_bonds stage",
           "no such effect");
  }
  const std::string kind = kind_name(st.kind);

  // A key of some stage kinds only: an error on the others.
  const auto for_kinds = [&](const MapView& v, const char* key, std::initializer_list<K> kinds,
                             const char* applies_to) {
    auto x = v.get(key);
    if (x && std::find(kinds.begin(), kinds.end(), st.kind) == kinds.end())
      fail(x->path,
           std::string("no ") + key + " for " + a_kind(kind) + " stage (it applies to " +
               applies_to + ")",
           describe(x->node));
    return x;
  };
  const auto any = [](double) { return true; };
  const auto fraction_open = [](double v) { return v > 0 && v < 1; };
  const auto fraction_closed = [](double v) { return v > 0 && v <= 1; };

  if (auto x = m.get("wall_velocity")) {
    if (st.kind == K::relax)
      fail(x->path, "no wall_velocity for a relax stage (its walls are fixed)", describe(x->node));
    for_kinds(m, "wall_velocity", {K::move_walls}, "move_walls");
    const MapView v(*this, *x, {"left", "right", "bottom", "top"});
    if (auto w = v.get("left")) st.wall_velocity[kLeft] = number_if(*w, "a number [m/s]", any);
    if (auto w = v.get("right")) st.wall_velocity[kRight] = number_if(*w, "a number [m/s]", any);
    if (auto w = v.get("bottom")) st.wall_velocity[kBottom] = number_if(*w, "a number [m/s]", any);
    if (auto w = v.get("top")) st.wall_velocity[kTop] = number_if(*w, "a number [m/s]", any);
  }
  if (auto x = m.get("local_damping"))
    st.local_damping =
        number_if(*x, "a number in [0, 1)", [](double v) { return v >= 0 && v < 1; });
  if (auto x = m.get("friction")) st.friction = number_if(*x, "a number >= 0", non_negative);

  // generate
  if (auto x = for_kinds(m, "ucm", {K::generate}, "generate")) {
    UcmSettings& u = st.ucm;
    const MapView v(*this, *x,
                    {"layers", "undercompaction", "exponent", "void_ratio", "aspect_ratio",
                     "compaction_speed", "layer_unbalanced_force_ratio"});
    if (auto y = v.get("layers"))
      u.layers = static_cast<int>(
          integer_if<std::int64_t>(*y, "an integer in [1, " + std::to_string(kMaxUcmLayers) + "]",
                                   [](std::int64_t n) { return n >= 1 && n <= kMaxUcmLayers; }));
    if (auto y = v.get("undercompaction"))
      u.undercompaction =
          number_if(*y, "a number in [0, 1)", [](double a) { return a >= 0 && a < 1; });
    if (auto y = v.get("exponent")) u.exponent = number_if(*y, "a number > 0", positive);
    if (auto y = v.get("void_ratio")) u.void_ratio = number_if(*y, "a number > 0", positive);
    if (auto y = v.get("aspect_ratio")) u.aspect_ratio = number_if(*y, "a number > 0", positive);
    if (auto y = v.get("compaction_speed"))
      u.compaction_speed = number_if(*y, "a number > 0 [m/s]", positive);
    if (auto y = v.get("layer_unbalanced_force_ratio"))
      u.layer_unbalanced_force_ratio = number_if(*y, "a number > 0", positive);
  }

  // Stresses: consolidate target, monotonic / cyclic lateral stress, hold servo stress.
  if (auto x = for_kinds(m, "stress", {K::consolidate, K::monotonic, K::cyclic, K::hold},
                         "consolidate, monotonic, cyclic and hold"))
    st.stress = number_if(*x, "a number > 0 [Pa]", positive);
  else if (st.kind == K::consolidate)
    fail(join_path(f.path, "stress"), "a value for a consolidate stage (its isotropic target) [Pa]",
         "nothing");
  if (auto x = for_kinds(m, "stress_tolerance", {K::consolidate}, "consolidate"))
    st.stress_tolerance =
        number_if(*x, "a number in (0, 0.5)", [](double v) { return v > 0 && v < 0.5; });

  // Loading rate: monotonic and cyclic.
  const std::initializer_list<K> loading = {K::monotonic, K::cyclic};
  if (auto x = for_kinds(m, "strain_rate", loading, "monotonic and cyclic"))
    st.strain_rate = number_if(*x, "a number > 0 [1/s]", positive);
  else if (st.kind == K::monotonic || st.kind == K::cyclic)
    fail(join_path(f.path, "strain_rate"),
         std::string("a value for a ").append(kind).append(" stage [1/s]"), "nothing");
  if (auto x = for_kinds(m, "time_scale", loading, "monotonic and cyclic"))
    st.time_scale = number_if(*x, "a number >= 1", [](double v) { return v >= 1; });
  const auto warning = for_kinds(m, "inertial_warning", loading, "monotonic and cyclic");
  if (warning) st.inertial_warning = number_if(*warning, "a number > 0", positive);
  if (auto x = for_kinds(m, "inertial_error", loading, "monotonic and cyclic")) {
    const double w = st.inertial_warning;
    st.inertial_error = number_if(*x, "a number >= inertial_warning (" + format_double(w) + ")",
                                  [w](double v) { return v >= w; });
  } else if (warning && st.inertial_warning > st.inertial_error) {
    fail(warning->path,
         "a number in (0, " + format_double(st.inertial_error) +
             "] (at most inertial_error, here its default)",
         printable(warning->node.Scalar()));
  }

  // Cyclic amplitude and liquefaction criterion.
  if (auto x = for_kinds(m, "amplitude", {K::cyclic}, "cyclic")) {
    const std::string a = choice(*x, {"value", "fraction_of_qf", "stress_ratio"});
    st.amplitude = a == "value"            ? CyclicAmplitude::value
                   : a == "fraction_of_qf" ? CyclicAmplitude::fraction_of_qf
                                           : CyclicAmplitude::stress_ratio;
  }
  const auto for_amplitude = [&](const char* key, CyclicAmplitude a) {
    auto x = for_kinds(m, key, {K::cyclic}, "cyclic");
    if (x && st.amplitude != a)
      fail(x->path,
           std::string("no ") + key + " with amplitude " + amplitude_name(st.amplitude) +
               " (it applies to amplitude " + amplitude_name(a) + ")",
           describe(x->node));
    return x;
  };
  const auto q_cyc = for_amplitude("q_cyc", CyclicAmplitude::value);
  if (q_cyc) st.q_cyc = number_if(*q_cyc, "a number > 0 [Pa]", positive);
  if (auto x = for_amplitude("q_cyc_fraction", CyclicAmplitude::fraction_of_qf))
    st.q_cyc_fraction = number_if(*x, "a number in (0, 1]", fraction_closed);
  const auto q_f = for_amplitude("q_f", CyclicAmplitude::fraction_of_qf);
  if (q_f) st.q_f = number_if(*q_f, "a number > 0 [Pa]", positive);
  const auto q_f_from = for_amplitude("q_f_from", CyclicAmplitude::fraction_of_qf);
  if (q_f_from) {
    if (q_f)
      fail(q_f_from->path, "no q_f_from when q_f is given (q_f_from only supplies q_f)",
           describe(q_f_from->node));
    st.q_f_from = existing_file(*q_f_from, out_.scene.source_file);
  }
  const auto stress_ratio = for_amplitude("stress_ratio", CyclicAmplitude::stress_ratio);
  if (stress_ratio)
    st.stress_ratio = number_if(*stress_ratio, "a number in (0, 1]", fraction_closed);
  if (st.kind == K::cyclic) {
    if (st.amplitude == CyclicAmplitude::value && !q_cyc)
      fail(join_path(f.path, "q_cyc"), "a value with amplitude value [Pa]", "nothing");
    if (st.amplitude == CyclicAmplitude::fraction_of_qf && !q_f && !q_f_from)
      fail(join_path(f.path, "q_f"), "q_f or q_f_from with amplitude fraction_of_qf", "neither");
    if (st.amplitude == CyclicAmplitude::stress_ratio && !stress_ratio)
      fail(join_path(f.path, "stress_ratio"), "a value with amplitude stress_ratio", "nothing");
  }
  if (auto x = for_kinds(m, "liquefaction_strain", {K::cyclic}, "cyclic"))
    st.liquefaction_strain = number_if(*x, "a number > 0", positive);
  if (auto x = for_kinds(m, "liquefaction_p_ratio", {K::cyclic}, "cyclic"))
    st.liquefaction_p_ratio = number_if(*x, "a number in (0, 1)", fraction_open);

  // activate_bonds (physics.md §5.3–5.4)
  if (auto x = for_kinds(m, "bonding", {K::activate_bonds}, "activate_bonds")) {
    BondActivation& b = st.bonding;
    const MapView v(*this, *x,
                    {"saturation", "threshold_saturation", "min_thickness_floor", "max_gap"});
    if (auto y = v.get("saturation"))
      b.saturation = number_if(*y, "a number in (0, 1)", fraction_open);
    if (auto y = v.get("threshold_saturation")) {
      const double sat = b.saturation;
      b.threshold_saturation =
          number_if(*y, "a number in [0, " + format_double(sat) + ") (below saturation)",
                    [sat](double v) { return v >= 0 && v < sat; });
    }
    if (auto y = v.get("min_thickness_floor"))
      b.min_thickness_floor = number_if(*y, "a number > 0 [m]", positive);
    if (auto y = v.get("max_gap")) b.max_gap = number_if(*y, "a number >= 0 [m]", non_negative);
  }

  // Pore fluid drainage (physics.md §6.7).
  if (auto x =
          for_kinds(m, "drainage",
                    {K::move_walls, K::relax, K::consolidate, K::monotonic, K::cyclic, K::hold},
                    "move_walls, relax, consolidate, monotonic, cyclic and hold")) {
    if (!out_.scene.effects.pore_fluid)
      fail(x->path, "the pore_fluid effect to be declared", "no such effect");
    st.drainage = choice(*x, {"drained", "undrained"}) == "drained" ? Stage::Drainage::drained
                                                                    : Stage::Drainage::undrained;
  }

  const auto end = m.get("end");
  if (end && st.kind == K::activate_bonds) {
    // Instantaneous: the bonds are created at the stage start and the stage is over.
    const MapView e(*this, *end,
                    {"duration", "porosity", "unbalanced_force_ratio", "min_duration",
                     "axial_strain", "past_peak", "cycles", "liquefaction"});
    for (const char* key : {"duration", "porosity", "unbalanced_force_ratio", "min_duration",
                            "axial_strain", "past_peak", "cycles", "liquefaction"})
      if (auto x = e.get(key))
        fail(x->path,
             std::string("no ") + key +
                 " for an activate_bonds stage (it is instantaneous: it has no end criteria)",
             describe(x->node));
  } else if (end) {
    const MapView e(*this, *end,
                    {"duration", "porosity", "unbalanced_force_ratio", "min_duration",
                     "axial_strain", "past_peak", "cycles", "liquefaction"});
    if (auto x = e.get("duration")) st.end.duration = number_if(*x, "a number > 0 [s]", positive);
    if (auto x = for_kinds(e, "porosity", {K::move_walls, K::relax}, "move_walls and relax"))
      st.end.porosity = number_if(*x, "a number in (0, 1)", fraction_open);
    if (auto x = e.get("unbalanced_force_ratio"))
      st.end.unbalanced_force_ratio = number_if(*x, "a number > 0", positive);
    if (auto x = e.get("min_duration"))
      st.end.min_duration = number_if(*x, "a number >= 0 [s]", non_negative);
    if (auto x = for_kinds(e, "axial_strain", {K::monotonic}, "monotonic"))
      st.end.axial_strain = number_if(*x, "a number in (0, 1)", fraction_open);
    if (auto x = for_kinds(e, "past_peak", {K::monotonic}, "monotonic"))
      st.end.past_peak = boolean(*x);
    if (auto x = for_kinds(e, "cycles", {K::cyclic}, "cyclic"))
      st.end.cycles = static_cast<int>(
          integer_if<std::int64_t>(*x, "an integer >= 0 (0 = no limit)", [](std::int64_t v) {
            return v >= 0 && v <= std::numeric_limits<int>::max();
          }));
    if (auto x = for_kinds(e, "liquefaction", {K::cyclic}, "cyclic"))
      st.end.liquefaction = boolean(*x);
  }
  const std::string end_path = join_path(f.path, "end");
  const std::string got = end ? "neither" : "no end";
  if (st.kind == K::move_walls && std::isnan(st.end.duration) && std::isnan(st.end.porosity))
    fail(end_path, "duration or porosity for a move_walls stage", got);
  if (st.kind == K::relax && std::isnan(st.end.duration) &&
      std::isnan(st.end.unbalanced_force_ratio))
    fail(end_path, "unbalanced_force_ratio or duration for a relax stage", got);
  if (st.kind == K::monotonic && std::isnan(st.end.axial_strain) && !st.end.past_peak &&
      std::isnan(st.end.duration))
    fail(end_path, "axial_strain, past_peak: true or duration for a monotonic stage",
         end ? "none of them" : "no end");
  if (st.kind == K::cyclic && st.end.cycles == 0 && !st.end.liquefaction)
    fail(end_path, "cycles > 0 or liquefaction: true for a cyclic stage",
         "cycles 0 and liquefaction false");
  if (st.kind == K::hold && std::isnan(st.end.duration))
    fail(end_path, "duration for a hold stage", end ? "no duration" : "no end");
  if (auto x = m.get("max_steps"))
    st.max_steps =
        integer_if<std::int64_t>(*x, "an integer > 0", [](std::int64_t v) { return v > 0; });
  return st;
}

// A list of numbers (each also kept as written, for snapshot labels).
std::vector<RequestedSnapshot> Converter::requested_values(const Field& f, const std::string& what,
                                                           bool non_negative_only) {
  if (!f.node.IsSequence()) fail(f.path, "a list of numbers (" + what + ")", describe(f.node));
  std::vector<RequestedSnapshot> out;
  for (std::size_t i = 0; i < f.node.size(); ++i) {
    const Field item{f.node[i], join_path(f.path, std::to_string(i))};
    note(item.path, item.node);
    RequestedSnapshot r;
    r.value = non_negative_only
                  ? number_if(item, "a number >= 0 (" + what + ")", non_negative)
                  : number_if(item, "a number (" + what + ")", [](double) { return true; });
    r.text = item.node.Scalar();
    for (const auto& e : out)
      if (e.value == r.value) fail(item.path, "each value once", printable(r.text) + " again");
    out.push_back(std::move(r));
  }
  return out;
}

void Converter::record(const Field& f) {
  Recorders& r = out_.scene.outputs.record;
  if (!f.node.IsSequence()) fail(f.path, "a list of recorder names", describe(f.node));
  std::vector<std::string> seen;
  for (std::size_t i = 0; i < f.node.size(); ++i) {
    const Field item{f.node[i], join_path(f.path, std::to_string(i))};
    note(item.path, item.node);
    const std::string name =
        choice(item, {"force_chains", "fabric", "apr", "bond_rates", "saturation", "energy"});
    if (std::find(seen.begin(), seen.end(), name) != seen.end())
      fail(item.path, "each recorder listed once", in_quotes(name) + " again");
    seen.push_back(name);
    if ((name == "bond_rates" || name == "saturation") && !out_.scene.effects.bonds)
      fail(item.path, in_quotes(name) + " only with the bonds effect (effects: [..., bonds])",
           "no bonds effect");
    if (name == "force_chains") r.force_chains = true;
    if (name == "fabric") r.fabric = true;
    if (name == "apr") r.apr = true;
    if (name == "bond_rates") r.bond_rates = true;
    if (name == "saturation") r.saturation = true;
    if (name == "energy") r.energy = true;
  }
}

void Converter::outputs(const Field& f) {
  Outputs& o = out_.scene.outputs;
  const MapView m(*this, f,
                  {"series_every", "snapshot_every", "snapshot_at_stage_end", "snapshot_at_start",
                   "moments", "snapshot_at_strains", "snapshot_at_times", "record", "fabric", "apr",
                   "checkpoint_every"});
  if (auto x = m.get("series_every"))
    o.series_every = integer_if<std::int64_t>(*x, "an integer > 0 [steps]",
                                              [](std::int64_t v) { return v > 0; });
  if (auto x = m.get("snapshot_every"))
    o.snapshot_every = integer_if<std::int64_t>(*x, "an integer >= 0 [steps] (0 = none)",
                                                [](std::int64_t v) { return v >= 0; });
  if (auto x = m.get("checkpoint_every"))
    o.checkpoint_every = integer_if<std::int64_t>(*x, "an integer >= 0 [steps] (0 = none)",
                                                  [](std::int64_t v) { return v >= 0; });
  if (auto x = m.get("snapshot_at_stage_end")) o.snapshot_at_stage_end = boolean(*x);
  if (auto x = m.get("snapshot_at_start")) o.snapshot_at_start = boolean(*x);
  if (auto x = m.get("moments")) o.moments = boolean(*x);
  if (auto x = m.get("snapshot_at_strains"))
    o.snapshot_at_strains = requested_values(*x, "axial strain from the shear stage start", false);
  if (auto x = m.get("snapshot_at_times"))
    o.snapshot_at_times = requested_values(*x, "simulated time [s]", true);
  if (auto x = m.get("record")) record(*x);
  if (auto x = m.get("fabric")) {
    const MapView fm(*this, *x, {"bins"});
    if (auto b = fm.get("bins"))
      o.fabric_bins = static_cast<int>(
          integer_if<std::int64_t>(*b, "an integer in [1, 3600] (rose bins over 180 degrees)",
                                   [](std::int64_t v) { return v >= 1 && v <= 3600; }));
  }
  if (auto x = m.get("apr")) {
    const MapView am(*this, *x, {"cells"});
    if (auto c = am.get("cells")) {
      const std::string what = "a list [nx, ny] of two integers in [1, " +
                               std::to_string(kMaxGridCells) + "] (APR cells)";
      if (!c->node.IsSequence() || c->node.size() != 2) fail(c->path, what, describe(c->node));
      const auto ok = [](std::int64_t n) { return n >= 1 && n <= kMaxGridCells; };
      for (std::size_t k = 0; k < 2; ++k) {
        const Field item{c->node[k], join_path(c->path, std::to_string(k))};
        note(item.path, item.node);
        o.apr_cells[k] = static_cast<int>(integer_if<std::int64_t>(item, what, ok));
      }
    }
  }
}

// ---------------------------------------------------------------------------------------------
// Emitting

void emit_number(YAML::Emitter& e, const char* key, double v) {
  e << YAML::Key << key << YAML::Value << format_double(v);
}

void emit_integer(YAML::Emitter& e, const char* key, std::int64_t v) {
  e << YAML::Key << key << YAML::Value << std::to_string(v);
}

} // namespace

void LoadedScene::fail(const std::string& key_path, const std::string& expected,
                       const std::string& got) const {
  std::string p = key_path;
  for (;;) {
    if (const auto it = lines.find(p); it != lines.end()) {
      if (it->second > 0) throw_at(scene.source_file, it->second, key_path, expected, got);
      throw_at(kOverrideFile, 0, key_path, expected, got);
    }
    if (p.empty()) break;
    const auto dot = p.rfind('.');
    p = dot == std::string::npos ? std::string() : p.substr(0, dot);
  }
  throw_at(scene.source_file, -1, key_path, expected, got);
}

LoadedScene load_scene(const std::string& path, const std::vector<std::string>& overrides) {
  LoadedScene out;
  out.scene.source_file = path;
  YAML::Node root = parse_scene_text(path, read_scene_text(path));
  out.lines[""] = root.Mark().is_null() ? 1 : root.Mark().line + 1;
  std::vector<std::string> overridden;
  for (const auto& o : overrides) overridden.push_back(apply_override(root, o));
  try {
    Converter(out, std::move(overridden)).convert(root);
  } catch (const YAML::Exception& e) { // not expected: every access is checked first
    throw_at(path, e.mark.is_null() ? 1 : e.mark.line + 1, "", "a valid scene", in_quotes(e.msg));
  }
  return out;
}

std::string emit_resolved_yaml(const Scene& s) {
  using YAML::BeginMap, YAML::EndMap, YAML::Key, YAML::Value;
  YAML::Emitter e;
  e << YAML::Comment("mhdem scene, every default filled in (from " +
                     printable(s.source_file, 4096) + ")");
  e << BeginMap;
  e << Key << "name" << Value << YAML::DoubleQuoted << s.name;
  e << Key << "seed" << Value << std::to_string(s.seed);
  emit_number(e, "thickness", s.thickness);

  e << Key << "materials" << Value << BeginMap;
  e << Key << "particle" << Value << BeginMap;
  emit_number(e, "density", s.particle.density);
  emit_number(e, "kn", s.particle.kn);
  emit_number(e, "ks", s.particle.ks);
  emit_number(e, "kn_over_kun", s.particle.kn_over_kun);
  emit_number(e, "friction", s.particle.friction);
  emit_number(e, "rolling_beta", s.particle.rolling_beta);
  e << EndMap;
  e << Key << "wall" << Value << BeginMap;
  emit_number(e, "kn", s.wall.kn);
  emit_number(e, "ks", s.wall.ks);
  emit_number(e, "friction", s.wall.friction);
  e << EndMap << EndMap;

  // A damping block requires the viscous_damping effect; without it the block is not applicable.
  if (s.effects.viscous_damping) {
    e << Key << "damping" << Value << BeginMap;
    emit_number(e, "restitution", s.damping.restitution);
    e << Key << "calibration" << Value
      << (s.damping.calibration == RestitutionCalibration::exact ? "exact" : "paper_eq25");
    e << EndMap;
  }

  const ParticleSource& p = s.particles;
  e << Key << "particles" << Value << BeginMap;
  switch (p.kind) {
  case ParticleSourceKind::generate:
    e << Key << "source" << Value << "generate";
    emit_integer(e, "count", p.count);
    e << Key << "diameter" << Value << YAML::Flow << BeginMap;
    emit_number(e, "min", p.d_min);
    emit_number(e, "max", p.d_max);
    e << EndMap;
    emit_number(e, "packing_fraction", p.packing_fraction);
    break;
  case ParticleSourceKind::csv:
    e << Key << "source" << Value << "csv";
    e << Key << "file" << Value << YAML::DoubleQuoted << p.file;
    break;
  case ParticleSourceKind::snapshot:
    e << Key << "source" << Value << "snapshot";
    e << Key << "file" << Value << YAML::DoubleQuoted << p.file;
    emit_integer(e, "snapshot", p.snapshot);
    break;
  }
  e << EndMap;

  // A scene whose first stage is generate has no walls: the loader derives the box.
  if (s.stages.empty() || s.stages.front().kind != StageKind::generate) {
    e << Key << "walls" << Value << BeginMap;
    emit_number(e, "x_min", s.box.x_min);
    emit_number(e, "x_max", s.box.x_max);
    emit_number(e, "y_min", s.box.y_min);
    emit_number(e, "y_max", s.box.y_max);
    e << EndMap;
  }

  e << Key << "effects" << Value << YAML::Flow << YAML::BeginSeq;
  if (s.effects.contacts) e << "contacts";
  if (s.effects.rolling_resistance) e << "rolling_resistance";
  if (s.effects.viscous_damping) e << "viscous_damping";
  if (s.effects.bonds) e << "bonds";
  if (s.effects.pore_fluid) e << "pore_fluid";
  if (s.effects.gravity) e << "gravity";
  e << YAML::EndSeq;

  if (s.effects.gravity) {
    e << Key << "gravity" << Value << YAML::Flow << BeginMap;
    emit_number(e, "x", s.gravity[0]);
    emit_number(e, "y", s.gravity[1]);
    e << EndMap;
  }

  // The MH bond parameters apply with the bonds effect only; of the two strength forms, the one
  // chosen.
  if (s.effects.bonds) {
    const MhBondParameters& b = s.mh;
    e << Key << "mh" << Value << BeginMap;
    emit_number(e, "temperature", b.temperature);
    emit_number(e, "density", b.density);
    emit_number(e, "atmospheric_pressure", b.atmospheric_pressure);
    emit_number(e, "water_density_4c", b.water_density_4c);
    e << Key << "modulus_temperature" << Value << modulus_temperature_name(b.modulus_temperature);
    e << Key << "strength" << Value << BeginMap;
    if (b.strength_form == PeakStrengthForm::linear) {
      const LinearPeakStrength& c = b.linear_strength;
      e << Key << "form" << Value << "linear";
      e << Key << "linear" << Value << YAML::Flow << BeginMap;
      emit_number(e, "q_ref", c.q_ref);
      emit_number(e, "sigma_ref", c.sigma_ref);
      emit_number(e, "t_ref", c.t_ref);
      emit_number(e, "rho_ref", c.rho_ref);
      emit_number(e, "k_sigma", c.k_sigma);
      emit_number(e, "k_t", c.k_t);
      emit_number(e, "k_rho", c.k_rho);
      e << EndMap;
    } else {
      const PaperFormPeakStrength& c = b.paper_strength;
      e << Key << "form" << Value << "paper_form";
      e << Key << "paper_form" << Value << YAML::Flow << BeginMap;
      emit_number(e, "a1", c.a1);
      emit_number(e, "a2", c.a2);
      emit_number(e, "a3", c.a3);
      emit_number(e, "a4", c.a4);
      e << Key << "temperature" << Value << modulus_temperature_name(c.temperature);
      e << EndMap;
    }
    e << EndMap;
    e << Key << "rate" << Value << YAML::Flow << BeginMap;
    emit_number(e, "a", b.rate.a);
    emit_number(e, "b", b.rate.b);
    emit_number(e, "t_star", b.rate.t_star);
    e << Key << "sign_fix" << Value << (b.rate.sign_fix ? "true" : "false");
    emit_number(e, "min_rate", b.rate.min_rate);
    emit_number(e, "min_strength_fraction", b.rate.min_strength_fraction);
    e << Key << "measure" << Value << rate_measure_name(b.rate_measure);
    e << EndMap;
    e << Key << "rolling_length" << Value
      << (b.rolling_length == RollingLengthFactor::bond_width ? "bond_width" : "common_radius");
    emit_number(e, "friction", b.friction);
    emit_number(e, "max_width_ratio", b.max_width_ratio);
    emit_number(e, "residual_coefficient", b.residual_coefficient);
    e << EndMap;
  }

  // The fluid block always: with mode none its pressure is the back pressure the bonds see.
  {
    const PoreFluid& f = s.fluid;
    e << Key << "fluid" << Value << BeginMap;
    e << Key << "mode" << Value << fluid_mode_name(f.mode);
    emit_number(e, "pressure", f.pressure);
    if (f.mode != FluidMode::none) {
      emit_integer(e, "coupling_interval", f.coupling_interval);
      e << Key << "boundary_pressure" << Value
        << (f.boundary == BoundaryPressureMode::walls ? "walls" : "particles");
      e << Key << "eos" << Value << YAML::Flow << BeginMap;
      emit_number(e, "salinity", f.eos.salinity);
      emit_number(e, "temperature_C", f.eos.temperature_C);
      emit_number(e, "reference_density", f.eos.reference_density);
      emit_number(e, "reference_pressure", f.eos.reference_pressure);
      e << EndMap;
    }
    if (f.mode == FluidMode::grid) {
      const GridFluidParameters& g = f.grid;
      e << Key << "grid" << Value << BeginMap;
      e << Key << "cells" << Value << YAML::Flow << BeginMap;
      emit_integer(e, "x", g.nx);
      emit_integer(e, "y", g.ny);
      e << EndMap;
      emit_number(e, "viscosity", g.viscosity);
      e << Key << "drag_porosity" << Value
        << (g.drag_porosity == PorosityMode::raw2d ? "raw2d" : "equivalent3d");
      e << Key << "momentum" << Value << (g.fluid_inertia ? "transient" : "quasi_steady");
      e << Key << "sides" << Value << YAML::Flow << BeginMap;
      e << Key << "left" << Value << side_name(g.sides[kLeft]);
      e << Key << "right" << Value << side_name(g.sides[kRight]);
      e << Key << "bottom" << Value << side_name(g.sides[kBottom]);
      e << Key << "top" << Value << side_name(g.sides[kTop]);
      e << EndMap;
      emit_number(e, "drained_pressure", g.drained_pressure);
      e << EndMap;
    }
    e << EndMap;
  }

  e << Key << "time_step" << Value << BeginMap;
  e << Key << "mode" << Value << (s.time_step.automatic ? "auto" : "fixed");
  emit_number(e, "safety", s.time_step.safety);
  if (!s.time_step.automatic && !std::isnan(s.time_step.fixed))
    emit_number(e, "value", s.time_step.fixed);
  e << EndMap;

  if (!std::isnan(s.neighbour.skin)) {
    e << Key << "neighbour" << Value << BeginMap;
    emit_number(e, "skin", s.neighbour.skin);
    e << EndMap;
  }

  e << Key << "servo" << Value << BeginMap;
  emit_number(e, "alpha", s.servo.alpha);
  emit_number(e, "max_velocity", s.servo.max_velocity);
  emit_number(e, "integral_gain", s.servo.integral_gain);
  e << EndMap;

  // Each stage with the keys of its kind only (the others are errors there).
  e << Key << "stages" << Value << YAML::BeginSeq;
  for (const Stage& st : s.stages) {
    const bool loading = st.kind == StageKind::monotonic || st.kind == StageKind::cyclic;
    e << BeginMap;
    e << Key << "name" << Value << YAML::DoubleQuoted << st.name;
    e << Key << "kind" << Value << kind_name(st.kind);
    if (st.kind == StageKind::move_walls) {
      e << Key << "wall_velocity" << Value << YAML::Flow << BeginMap;
      emit_number(e, "left", st.wall_velocity[kLeft]);
      emit_number(e, "right", st.wall_velocity[kRight]);
      emit_number(e, "bottom", st.wall_velocity[kBottom]);
      emit_number(e, "top", st.wall_velocity[kTop]);
      e << EndMap;
    }
    if (st.kind == StageKind::generate) {
      e << Key << "ucm" << Value << YAML::Flow << BeginMap;
      emit_integer(e, "layers", st.ucm.layers);
      emit_number(e, "undercompaction", st.ucm.undercompaction);
      emit_number(e, "exponent", st.ucm.exponent);
      emit_number(e, "void_ratio", st.ucm.void_ratio);
      emit_number(e, "aspect_ratio", st.ucm.aspect_ratio);
      emit_number(e, "compaction_speed", st.ucm.compaction_speed);
      emit_number(e, "layer_unbalanced_force_ratio", st.ucm.layer_unbalanced_force_ratio);
      e << EndMap;
    }
    if (st.kind == StageKind::activate_bonds) {
      e << Key << "bonding" << Value << YAML::Flow << BeginMap;
      emit_number(e, "saturation", st.bonding.saturation);
      emit_number(e, "threshold_saturation", st.bonding.threshold_saturation);
      emit_number(e, "min_thickness_floor", st.bonding.min_thickness_floor);
      emit_number(e, "max_gap", st.bonding.max_gap);
      e << EndMap;
    }
    if (s.effects.pore_fluid && takes_drainage(st.kind))
      e << Key << "drainage" << Value << drainage_name(resolved_drainage(st));
    emit_number(e, "local_damping", st.local_damping);
    if (!std::isnan(st.friction)) emit_number(e, "friction", st.friction);
    if ((loading || st.kind == StageKind::consolidate || st.kind == StageKind::hold) &&
        !std::isnan(st.stress))
      emit_number(e, "stress", st.stress);
    if (st.kind == StageKind::consolidate) emit_number(e, "stress_tolerance", st.stress_tolerance);
    if (loading) {
      emit_number(e, "strain_rate", st.strain_rate);
      emit_number(e, "time_scale", st.time_scale);
      emit_number(e, "inertial_warning", st.inertial_warning);
      emit_number(e, "inertial_error", st.inertial_error);
    }
    if (st.kind == StageKind::cyclic) {
      e << Key << "amplitude" << Value << amplitude_name(st.amplitude);
      switch (st.amplitude) {
      case CyclicAmplitude::value:
        emit_number(e, "q_cyc", st.q_cyc);
        break;
      case CyclicAmplitude::fraction_of_qf:
        emit_number(e, "q_cyc_fraction", st.q_cyc_fraction);
        if (!std::isnan(st.q_f))
          emit_number(e, "q_f", st.q_f);
        else
          e << Key << "q_f_from" << Value << YAML::DoubleQuoted << st.q_f_from;
        break;
      case CyclicAmplitude::stress_ratio:
        emit_number(e, "stress_ratio", st.stress_ratio);
        break;
      }
      emit_number(e, "liquefaction_strain", st.liquefaction_strain);
      emit_number(e, "liquefaction_p_ratio", st.liquefaction_p_ratio);
    }
    // activate_bonds is instantaneous: no end criteria.
    if (st.kind != StageKind::activate_bonds) {
      e << Key << "end" << Value << BeginMap;
      if (!std::isnan(st.end.duration)) emit_number(e, "duration", st.end.duration);
      if (!std::isnan(st.end.porosity)) emit_number(e, "porosity", st.end.porosity);
      if (!std::isnan(st.end.unbalanced_force_ratio))
        emit_number(e, "unbalanced_force_ratio", st.end.unbalanced_force_ratio);
      emit_number(e, "min_duration", st.end.min_duration);
      if (st.kind == StageKind::monotonic) {
        if (!std::isnan(st.end.axial_strain)) emit_number(e, "axial_strain", st.end.axial_strain);
        e << Key << "past_peak" << Value << (st.end.past_peak ? "true" : "false");
      }
      if (st.kind == StageKind::cyclic) {
        emit_integer(e, "cycles", st.end.cycles);
        e << Key << "liquefaction" << Value << (st.end.liquefaction ? "true" : "false");
      }
      e << EndMap;
    }
    emit_integer(e, "max_steps", st.max_steps);
    e << EndMap;
  }
  e << YAML::EndSeq;

  e << Key << "outputs" << Value << BeginMap;
  emit_integer(e, "series_every", s.outputs.series_every);
  emit_integer(e, "snapshot_every", s.outputs.snapshot_every);
  if (s.outputs.checkpoint_every > 0) // absent = 0: results do not depend on it
    emit_integer(e, "checkpoint_every", s.outputs.checkpoint_every);
  e << Key << "snapshot_at_stage_end" << Value
    << (s.outputs.snapshot_at_stage_end ? "true" : "false");
  e << Key << "snapshot_at_start" << Value << (s.outputs.snapshot_at_start ? "true" : "false");
  e << Key << "moments" << Value << (s.outputs.moments ? "true" : "false");
  for (const auto& [key, list] : {std::pair{"snapshot_at_strains", &s.outputs.snapshot_at_strains},
                                  std::pair{"snapshot_at_times", &s.outputs.snapshot_at_times}}) {
    e << Key << key << Value << YAML::Flow << YAML::BeginSeq;
    for (const RequestedSnapshot& r : *list)
      e << (r.text.empty() ? format_double(r.value) : r.text);
    e << YAML::EndSeq;
  }
  const Recorders& r = s.outputs.record;
  e << Key << "record" << Value << YAML::Flow << YAML::BeginSeq;
  if (r.force_chains) e << "force_chains";
  if (r.fabric) e << "fabric";
  if (r.apr) e << "apr";
  if (r.bond_rates) e << "bond_rates";
  if (r.saturation) e << "saturation";
  if (r.energy) e << "energy";
  e << YAML::EndSeq;
  e << Key << "fabric" << Value << YAML::Flow << BeginMap;
  emit_integer(e, "bins", s.outputs.fabric_bins);
  e << EndMap;
  e << Key << "apr" << Value << YAML::Flow << BeginMap;
  e << Key << "cells" << Value << YAML::Flow << YAML::BeginSeq
    << std::to_string(s.outputs.apr_cells[0]) << std::to_string(s.outputs.apr_cells[1])
    << YAML::EndSeq;
  e << EndMap;
  e << EndMap;

  e << EndMap;
  if (!e.good()) throw std::runtime_error("emit_resolved_yaml: " + e.GetLastError());
  return std::string(e.c_str()) + "\n";
}

} // namespace mhdem::io
