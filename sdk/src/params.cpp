#include "vertisim/sdk/params.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <optional>

namespace vertisim::sdk {

// ---------------------------------------------------------------- ParamNode

ParamNode ParamNode::make_scalar(std::string text, SourceMark mark) {
  ParamNode n;
  n.type = Type::scalar;
  n.scalar = std::move(text);
  n.mark = std::move(mark);
  return n;
}

ParamNode ParamNode::make_map(SourceMark mark) {
  ParamNode n;
  n.type = Type::map;
  n.mark = std::move(mark);
  return n;
}

ParamNode ParamNode::make_sequence(SourceMark mark) {
  ParamNode n;
  n.type = Type::sequence;
  n.mark = std::move(mark);
  return n;
}

const ParamNode* ParamNode::find(std::string_view key) const {
  for (const auto& e : entries) {
    if (e.key == key) return &e.value;
  }
  return nullptr;
}

ParamNode* ParamNode::find(std::string_view key) {
  for (auto& e : entries) {
    if (e.key == key) return &e.value;
  }
  return nullptr;
}

ParamNode& ParamNode::set(std::string key, ParamNode value) {
  if (ParamNode* existing = find(key)) {
    *existing = std::move(value);
    return *existing;
  }
  entries.push_back(ParamEntry{std::move(key), std::move(value), {}});
  return entries.back().value;
}

const char* to_string(ParamNode::Type type) {
  switch (type) {
    case ParamNode::Type::null: return "nothing";
    case ParamNode::Type::scalar: return "a scalar";
    case ParamNode::Type::sequence: return "a list";
    case ParamNode::Type::map: return "a map";
  }
  return "unknown";
}

// ---------------------------------------------------------------- ParamError

namespace {

// A message part of more than 1000 characters, clipped: an error stays one readable line
// whatever a reader quotes into it.
std::string clip_part(const std::string& s) {
  constexpr std::size_t kMax = 1000;
  if (s.size() <= kMax) return s;
  return s.substr(0, kMax) + "... (" + std::to_string(s.size()) + " characters)";
}

std::string format_error(const SourceMark& mark, const std::string& key_path,
                         const std::string& raw_problem, const std::string& raw_hint) {
  const std::string problem = clip_part(raw_problem);
  const std::string hint = clip_part(raw_hint);
  std::string out;
  out += mark.file.empty() ? std::string("<input>") : mark.file;
  if (mark.line > 0) out += ":" + std::to_string(mark.line) + ":" + std::to_string(mark.column);
  out += ": ";
  if (!key_path.empty()) out += key_path + ": ";
  out += problem;
  if (!hint.empty()) out += "; " + hint;
  return out;
}

// A value as quoted in a message; one of more than 120 characters is clipped (with its length),
// so that a huge value does not make a huge error line.
std::string quoted(std::string_view s) {
  constexpr std::size_t kMax = 120;
  if (s.size() > kMax)
    return "'" + std::string(s.substr(0, kMax)) + "... (" + std::to_string(s.size()) +
           " characters)'";
  return "'" + std::string(s) + "'";
}

std::string describe(const ParamNode& node) {
  if (node.type == ParamNode::Type::scalar) return quoted(node.scalar);
  return to_string(node.type);
}

std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above = row[j];
      const std::size_t cost = a[i - 1] == b[j - 1] ? 0 : 1;
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + cost});
      diagonal = above;
    }
  }
  return row[b.size()];
}

// "a length", "an energy".
std::string with_article(Dimension dimension) {
  const std::string name = to_string(dimension);
  const bool vowel = std::string_view("aeiou").find(name.front()) != std::string_view::npos;
  return (vowel ? "an " : "a ") + name;
}

bool parse_double(std::string_view text, double& out) {
  if (text.empty()) return false;
  const char* first = text.data();
  const char* last = text.data() + text.size();
  if (*first == '+') {
    ++first;
    if (first != last && *first == '-') return false;  // "+-5"
  }
  const auto [end, ec] = std::from_chars(first, last, out);
  return ec == std::errc() && end == last && std::isfinite(out);
}

std::string format_number(double v) {
  char buf[32];
  const auto [end, ec] = std::to_chars(buf, buf + sizeof buf, v);
  return ec == std::errc() ? std::string(buf, end) : std::to_string(v);
}

std::string describe_range(Range r) {
  const bool lo = std::isfinite(r.min);
  const bool hi = std::isfinite(r.max);
  if (lo && hi) return "between " + format_number(r.min) + " and " + format_number(r.max);
  if (lo) return "at least " + format_number(r.min);
  if (hi) return "at most " + format_number(r.max);
  return "any value";
}

std::string join(const std::vector<std::string>& items) {
  std::string out;
  for (const auto& i : items) {
    if (!out.empty()) out += ", ";
    out += i;
  }
  return out;
}

}  // namespace

ParamError::ParamError(SourceMark mark, std::string key_path, std::string problem, std::string hint)
    : std::runtime_error(format_error(mark, key_path, problem, hint)),
      mark_(std::move(mark)),
      key_path_(std::move(key_path)),
      problem_(std::move(problem)),
      hint_(std::move(hint)) {}

std::optional<std::string> closest_match(std::string_view word,
                                         const std::vector<std::string>& candidates) {
  std::optional<std::string> best;
  std::size_t best_distance = 0;
  for (const auto& c : candidates) {
    const std::size_t d = edit_distance(word, c);
    if (!best || d < best_distance) {
      best = c;
      best_distance = d;
    }
  }
  // Close enough to be a typo: at most a third of the word wrong, and at least 1-2 edits allowed.
  const std::size_t allowed = std::max<std::size_t>(2, word.size() / 3);
  if (best && best_distance <= allowed) return best;
  return std::nullopt;
}

// ---------------------------------------------------------------- Params

// Which keys of which map nodes some getter asked for; shared by a view and its children.
struct Params::Access {
  std::set<std::pair<const ParamNode*, std::string>> known;
  std::set<const ParamNode*> visited_maps;
  // Set by declare(): the map whose keys are declared, the plugin and its declared keys.
  const ParamNode* declared_map = nullptr;
  std::string plugin;
  std::vector<std::string> declared;
};

Params::Params(const ParamNode& node, std::string path)
    : Params(node, std::move(path), std::make_shared<Access>()) {}

Params::Params(const ParamNode& node, std::string path, std::shared_ptr<Access> access)
    : node_(&node), path_(std::move(path)), access_(std::move(access)) {
  if (node.type != ParamNode::Type::map && node.type != ParamNode::Type::null) {
    throw ParamError(node.mark, path_, "expected a map of parameters, found " + describe(node));
  }
  access_->visited_maps.insert(node_);
}

std::string Params::path_of(std::string_view key) const {
  if (path_.empty()) return std::string(key);
  if (key.empty()) return path_;
  return path_ + "." + std::string(key);
}

void Params::declare(std::string plugin, std::vector<std::string> names) const {
  access_->declared_map = node_;
  access_->plugin = std::move(plugin);
  access_->declared = std::move(names);
}

void Params::declare(std::string plugin, ParamSpecList specs) const {
  std::vector<std::string> names;
  for (std::uint32_t i = 0; i < specs.count; ++i) names.emplace_back(specs.items[i].name);
  declare(std::move(plugin), std::move(names));
}

void Params::check_declared(std::string_view key) const {
  if (access_->declared_map != node_) return;
  const auto& d = access_->declared;
  if (std::find(d.begin(), d.end(), key) != d.end()) return;
  const auto guess = closest_match(key, d);
  throw std::logic_error("plugin '" + access_->plugin + "' reads parameter '" + std::string(key) +
                         "' (" + path_of(key) + ") that its parameters() does not declare" +
                         (guess ? "; did it mean '" + *guess + "'?" : std::string()) +
                         " (declare every key the plugin reads)");
}

const ParamNode* Params::lookup(std::string_view key) const {
  check_declared(key);
  access_->known.emplace(node_, std::string(key));
  const ParamNode* n = node_->find(key);
  if (n == nullptr || n->type == ParamNode::Type::null) return nullptr;
  return n;
}

const ParamNode& Params::require(std::string_view key, std::string_view expected) const {
  const ParamNode* n = lookup(key);
  if (n == nullptr) {
    throw ParamError(node_->mark, path_of(key), "missing required key '" + std::string(key) + "'",
                     "expected " + std::string(expected));
  }
  return *n;
}

bool Params::has(std::string_view key) const {
  return lookup(key) != nullptr;
}

void Params::allow(std::initializer_list<std::string_view> keys) const {
  for (auto k : keys) {
    check_declared(k);
    access_->known.emplace(node_, std::string(k));
  }
}

namespace {

const ParamNode& expect_scalar(const ParamNode& n, const std::string& path,
                               std::string_view expected) {
  if (n.type != ParamNode::Type::scalar) {
    throw ParamError(n.mark, path, "expected " + std::string(expected) + ", found " + describe(n));
  }
  return n;
}

// A plain number: the range as it is.
void check_range(const ParamNode& n, const std::string& path, double value, Range range) {
  if (value < range.min || value > range.max) {
    throw ParamError(n.mark, path, "value " + format_number(value) + " is out of range",
                     "expected " + describe_range(range));
  }
}

// The SI unit a Range of `dimension` is in, as the user would write it ("" for fractions and
// plain numbers).
std::string_view si_symbol(Dimension dimension) {
  switch (dimension) {
    case Dimension::length: return "m";
    case Dimension::speed: return "m/s";
    case Dimension::time: return "s";
    case Dimension::energy: return "J";
    case Dimension::power: return "W";
    case Dimension::mass: return "kg";
    case Dimension::angle: return "rad";
    case Dimension::area: return "m2";
    case Dimension::areal_density: return "kg/m2";
    case Dimension::fraction:
    case Dimension::dimensionless: return "";
  }
  return "";
}

// A bound converted to another unit: exact when short, else 6 significant digits.
std::string format_converted(double v) {
  std::string exact = format_number(v);
  if (exact.size() <= 10) return exact;
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

// "between 0 and 1440 min (0 and 86400 s)": the range in the unit the value was written in (or
// read in, for a plain number), followed by SI when that unit is not SI.
std::string describe_range_in(Range r, const UnitInfo& unit) {
  const auto in_unit = [&](double si) { return format_converted(si / unit.to_si); };
  const bool lo = std::isfinite(r.min);
  const bool hi = std::isfinite(r.max);
  const std::string symbol = " " + std::string(unit.symbol);
  const std::string_view si = si_symbol(unit.dimension);
  const std::string si_suffix = si.empty() ? std::string() : " " + std::string(si);
  if (unit.to_si == 1.0) return describe_range(r) + symbol;
  if (lo && hi) {
    return "between " + in_unit(r.min) + " and " + in_unit(r.max) + symbol + " (" +
           format_number(r.min) + " and " + format_number(r.max) + si_suffix + ")";
  }
  if (lo)
    return "at least " + in_unit(r.min) + symbol + " (" + format_number(r.min) + si_suffix + ")";
  if (hi)
    return "at most " + in_unit(r.max) + symbol + " (" + format_number(r.max) + si_suffix + ")";
  return "any value";
}

// The unit written after the number in `text` ("5 min" -> "min"), else `plain_unit`.
std::optional<UnitInfo> written_unit(std::string_view text, std::string_view plain_unit) {
  std::size_t i = 0;
  while (i < text.size() && std::isspace(static_cast<unsigned char>(text[i]))) ++i;
  if (i < text.size() && text[i] == '+') ++i;
  double ignored = 0.0;
  const auto [end, ec] = std::from_chars(text.data() + i, text.data() + text.size(), ignored);
  if (ec != std::errc()) return find_unit(plain_unit);
  std::string_view rest(end, static_cast<std::size_t>(text.data() + text.size() - end));
  while (!rest.empty() && std::isspace(static_cast<unsigned char>(rest.front())))
    rest.remove_prefix(1);
  while (!rest.empty() && std::isspace(static_cast<unsigned char>(rest.back())))
    rest.remove_suffix(1);
  return find_unit(rest.empty() ? plain_unit : rest);
}

std::string trimmed(std::string_view s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.remove_prefix(1);
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.remove_suffix(1);
  return std::string(s);
}

// A value written with a unit (or a plain number read in `plain_unit`): the error quotes the value
// as written and gives the range in that unit, and in SI when that unit is not SI.
void check_range_written(const ParamNode& n, const std::string& path, double value_si, Range range,
                         std::string_view plain_unit) {
  if (value_si >= range.min && value_si <= range.max) return;
  const auto unit = written_unit(n.scalar, plain_unit);
  if (!unit) {
    check_range(n, path, value_si, range);
    return;
  }
  throw ParamError(n.mark, path, "value " + trimmed(n.scalar) + " is out of range",
                   "expected " + describe_range_in(range, *unit));
}

double read_number(const ParamNode& n, const std::string& path, Range range) {
  expect_scalar(n, path, "a number");
  double v = 0.0;
  if (!parse_double(n.scalar, v)) {
    throw ParamError(n.mark, path, "expected a number, found " + quoted(n.scalar));
  }
  check_range(n, path, v, range);
  return v;
}

std::int64_t read_integer(const ParamNode& n, const std::string& path, Range range) {
  expect_scalar(n, path, "an integer");
  std::int64_t v = 0;
  std::string_view text = n.scalar;
  const char* first = text.data();
  const char* last = text.data() + text.size();
  bool two_signs = false;  // "+-5"
  if (first != last && *first == '+') {
    ++first;
    two_signs = first != last && *first == '-';
  }
  const auto [end, ec] = std::from_chars(first, last, v);
  if (two_signs || ec != std::errc() || end != last || first == last) {
    throw ParamError(n.mark, path, "expected an integer, found " + quoted(n.scalar));
  }
  check_range(n, path, static_cast<double>(v), range);
  return v;
}

double read_quantity(const ParamNode& n, const std::string& path, Dimension dimension,
                     std::string_view plain_unit, Range range) {
  const std::string expected =
      dimension == Dimension::dimensionless
          ? std::string("a number")
          : with_article(dimension) + " such as '1 " + std::string(plain_unit) + "'";
  expect_scalar(n, path, expected);
  std::string why;
  const auto q = parse_quantity(n.scalar, dimension, plain_unit, &why);
  if (!q)
    throw ParamError(n.mark, path, "expected " + expected + ", found " + quoted(n.scalar),
                     n.scalar.size() > 120 ? std::string() : why);  // `why` quotes it in full
  if (dimension == Dimension::dimensionless)
    check_range(n, path, q->value_si, range);
  else
    check_range_written(n, path, q->value_si, range, plain_unit);
  return q->value_si;
}

// The unit part of a fallback like "150 mph".
std::string_view unit_of(std::string_view fallback) {
  std::size_t i = 0;
  while (i < fallback.size() &&
         (std::isdigit(static_cast<unsigned char>(fallback[i])) || fallback[i] == '.' ||
          fallback[i] == '-' || fallback[i] == '+' || fallback[i] == 'e')) {
    ++i;
  }
  while (i < fallback.size() && fallback[i] == ' ') ++i;
  return fallback.substr(i);
}

}  // namespace

std::string Params::string(std::string_view key, std::string_view fallback) const {
  const ParamNode* n = lookup(key);
  if (n == nullptr) return std::string(fallback);
  return expect_scalar(*n, path_of(key), "a string").scalar;
}

std::string Params::require_string(std::string_view key) const {
  return expect_scalar(require(key, "a string"), path_of(key), "a string").scalar;
}

std::string Params::choice(std::string_view key, std::initializer_list<std::string_view> allowed,
                           std::string_view fallback) const {
  const std::string value = string(key, fallback);
  std::vector<std::string> options(allowed.begin(), allowed.end());
  if (std::find(options.begin(), options.end(), value) != options.end()) return value;
  const ParamNode* n = lookup(key);
  const auto guess = closest_match(value, options);
  throw ParamError(n ? n->mark : node_->mark, path_of(key),
                   "expected one of " + join(options) + ", found " + quoted(value),
                   guess ? "did you mean '" + *guess + "'?" : std::string());
}

double Params::number(std::string_view key, double fallback, Range range) const {
  const ParamNode* n = lookup(key);
  return n == nullptr ? fallback : read_number(*n, path_of(key), range);
}

double Params::require_number(std::string_view key, Range range) const {
  return read_number(require(key, "a number"), path_of(key), range);
}

std::int64_t Params::integer(std::string_view key, std::int64_t fallback, Range range) const {
  const ParamNode* n = lookup(key);
  return n == nullptr ? fallback : read_integer(*n, path_of(key), range);
}

std::int64_t Params::require_integer(std::string_view key, Range range) const {
  return read_integer(require(key, "an integer"), path_of(key), range);
}

bool Params::boolean(std::string_view key, bool fallback) const {
  const ParamNode* n = lookup(key);
  if (n == nullptr) return fallback;
  const std::string& s = expect_scalar(*n, path_of(key), "true or false").scalar;
  if (s == "true" || s == "yes" || s == "on" || s == "True" || s == "TRUE") return true;
  if (s == "false" || s == "no" || s == "off" || s == "False" || s == "FALSE") return false;
  throw ParamError(n->mark, path_of(key), "expected true or false, found " + quoted(s));
}

double Params::quantity(std::string_view key, std::string_view fallback, Range range) const {
  const std::string_view unit = unit_of(fallback);
  const auto info = find_unit(unit);
  if (!info) {
    // A bug in the plugin, not in the scenario: say so plainly.
    throw ParamError(node_->mark, path_of(key),
                     "plugin default '" + std::string(fallback) + "' has no known unit");
  }
  const ParamNode* n = lookup(key);
  if (n == nullptr) {
    const auto q = parse_quantity(fallback, info->dimension, unit, nullptr);
    return q ? q->value_si : 0.0;
  }
  return read_quantity(*n, path_of(key), info->dimension, unit, range);
}

double Params::require_quantity(std::string_view key, Dimension dimension,
                                std::string_view plain_unit, Range range) const {
  return read_quantity(require(key, with_article(dimension)), path_of(key), dimension, plain_unit,
                       range);
}

double Params::fraction(std::string_view key, double fallback, Range range) const {
  const ParamNode* n = lookup(key);
  if (n == nullptr) return fallback;
  const std::string path = path_of(key);
  expect_scalar(*n, path, "a fraction such as 0.2 or '20 %'");
  double v = 0.0;
  if (!parse_double(n->scalar, v)) {
    std::string why;
    const auto q = parse_quantity(n->scalar, Dimension::fraction, "%", &why);
    if (!q)
      throw ParamError(n->mark, path,
                       "expected a fraction such as 0.2 or '20 %', found " + quoted(n->scalar),
                       why);
    v = q->value_si;
    check_range_written(*n, path, v, range, "%");
    return v;
  }
  check_range(*n, path, v, range);
  return v;
}

std::vector<double> Params::numbers(std::string_view key) const {
  std::vector<double> out;
  const ParamNode* n = lookup(key);
  if (n == nullptr) return out;
  const std::string path = path_of(key);
  if (n->type != ParamNode::Type::sequence)
    throw ParamError(n->mark, path, "expected a list of numbers, found " + describe(*n));
  for (std::size_t i = 0; i < n->items.size(); ++i)
    out.push_back(read_number(n->items[i], path + "." + std::to_string(i), {}));
  return out;
}

std::vector<std::string> Params::strings(std::string_view key) const {
  std::vector<std::string> out;
  const ParamNode* n = lookup(key);
  if (n == nullptr) return out;
  const std::string path = path_of(key);
  if (n->type != ParamNode::Type::sequence)
    throw ParamError(n->mark, path, "expected a list of strings, found " + describe(*n));
  for (std::size_t i = 0; i < n->items.size(); ++i) {
    out.push_back(expect_scalar(n->items[i], path + "." + std::to_string(i), "a string").scalar);
  }
  return out;
}

std::vector<double> Params::quantities(std::string_view key, Dimension dimension,
                                       std::string_view plain_unit) const {
  std::vector<double> out;
  const ParamNode* n = lookup(key);
  if (n == nullptr) return out;
  const std::string path = path_of(key);
  if (n->type != ParamNode::Type::sequence) {
    throw ParamError(n->mark, path,
                     std::string("expected a list of ") + to_string(dimension) + " values, found " +
                         describe(*n));
  }
  for (std::size_t i = 0; i < n->items.size(); ++i) {
    out.push_back(
        read_quantity(n->items[i], path + "." + std::to_string(i), dimension, plain_unit, {}));
  }
  return out;
}

Params Params::child(std::string_view key) const {
  const ParamNode& n = require(key, "a map");
  return Params(n, path_of(key), access_);
}

std::optional<Params> Params::optional_child(std::string_view key) const {
  const ParamNode* n = lookup(key);
  if (n == nullptr) return std::nullopt;
  return Params(*n, path_of(key), access_);
}

std::vector<Params> Params::list(std::string_view key) const {
  std::vector<Params> out;
  const ParamNode* n = lookup(key);
  if (n == nullptr) return out;
  const std::string path = path_of(key);
  if (n->type != ParamNode::Type::sequence)
    throw ParamError(n->mark, path, "expected a list, found " + describe(*n));
  for (std::size_t i = 0; i < n->items.size(); ++i)
    out.push_back(Params(n->items[i], path + "." + std::to_string(i), access_));
  return out;
}

void Params::check_no_unknown_keys() const {
  check_unknown(*node_, path_);
}

void Params::check_unknown(const ParamNode& node, const std::string& path) const {
  if (node.type == ParamNode::Type::sequence) {
    for (std::size_t i = 0; i < node.items.size(); ++i) {
      check_unknown(node.items[i],
                    path.empty() ? std::to_string(i) : path + "." + std::to_string(i));
    }
    return;
  }
  // Only maps some view was opened on are checked; a free-form subtree stays free-form.
  if (node.type != ParamNode::Type::map || !access_->visited_maps.contains(&node)) return;
  std::vector<std::string> known;
  if (access_->declared_map == &node) {
    known = access_->declared;  // the declaration, in its order
  } else {
    for (const auto& [n, key] : access_->known) {
      if (n == &node) known.push_back(key);
    }
  }
  for (const auto& e : node.entries) {
    const std::string child_path = path.empty() ? e.key : path + "." + e.key;
    if (std::find(known.begin(), known.end(), e.key) == known.end()) {
      const auto guess = closest_match(e.key, known);
      std::string hint = guess ? "did you mean '" + *guess + "'?" : std::string();
      if (!known.empty())
        hint += std::string(hint.empty() ? "" : " ") + "(known keys: " + join(known) + ")";
      else
        hint = "this map takes no keys";
      throw ParamError(
          e.key_mark.line > 0 ? e.key_mark : (e.value.mark.line > 0 ? e.value.mark : node.mark),
          child_path, "unknown key '" + e.key + "'", hint);
    }
    check_unknown(e.value, child_path);
  }
}

void Params::fail(std::string_view key, std::string problem, std::string hint) const {
  const ParamNode* n = key.empty() ? node_ : node_->find(key);
  throw ParamError(n ? n->mark : node_->mark, path_of(key), std::move(problem), std::move(hint));
}

}  // namespace vertisim::sdk
