#pragma once
// Params: the typed, read-only view a plugin gets of its `params:` subtree of the scenario.
//
// The host turns the YAML document into a ParamNode tree (plain data, with the file, line and
// column of every node), so no YAML library crosses the ABI. Every getter names the full key path
// and the source position in its error, says what was expected and what was found, and records
// the key as known: after `configure` the host calls `check_no_unknown_keys()`, which rejects a
// key no getter asked for and suggests the closest known one ("did you mean 'speed'?").

#include <cstdint>
#include <limits>
#include <memory>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "vertisim/sdk/abi.hpp"
#include "vertisim/sdk/param_spec.hpp"
#include "vertisim/sdk/units.hpp"

namespace vertisim::sdk {

// Where a value came from. line and column are 1-based; 0 means unknown (e.g. a built-in default).
struct SourceMark {
  std::string file;
  int line = 0;
  int column = 0;
};

struct ParamEntry;

// One node of a parameter tree: null, a scalar (kept as the text written), a sequence or a map
// (entries in file order).
struct ParamNode {
  enum class Type { null, scalar, sequence, map };

  Type type = Type::null;
  std::string scalar;
  std::vector<ParamNode> items;
  std::vector<ParamEntry> entries;
  SourceMark mark;

  VERTISIM_SDK_EXPORT static ParamNode make_scalar(std::string text, SourceMark mark = {});
  VERTISIM_SDK_EXPORT static ParamNode make_map(SourceMark mark = {});
  VERTISIM_SDK_EXPORT static ParamNode make_sequence(SourceMark mark = {});

  // The value under `key` of a map node, or nullptr.
  VERTISIM_SDK_EXPORT const ParamNode* find(std::string_view key) const;
  VERTISIM_SDK_EXPORT ParamNode* find(std::string_view key);
  // Sets `key` of a map node (replacing an existing entry, else appending); returns the value.
  VERTISIM_SDK_EXPORT ParamNode& set(std::string key, ParamNode value);
};

struct ParamEntry {
  std::string key;
  ParamNode value;
  SourceMark key_mark;  // where the key itself is written
};

VERTISIM_SDK_EXPORT const char* to_string(ParamNode::Type type);

// A located configuration error. what() is one line:
//   "<file>:<line>:<col>: <key.path>: <problem>[; <hint>]"
class VERTISIM_SDK_EXPORT ParamError : public std::runtime_error {
 public:
  ParamError(SourceMark mark, std::string key_path, std::string problem, std::string hint = {});
  const SourceMark& mark() const { return mark_; }
  const std::string& key_path() const { return key_path_; }
  const std::string& problem() const { return problem_; }
  const std::string& hint() const { return hint_; }

 private:
  SourceMark mark_;
  std::string key_path_;
  std::string problem_;
  std::string hint_;
};

// Inclusive bounds, in the SI unit of the value checked. A value outside is a ParamError that
// quotes the value as written and gives the range in the unit it was written in (a plain number:
// the unit it is read in) and, when that unit is not SI, in SI too:
//   "value 1500 min is out of range; expected between 0 and 1440 min (0 and 86400 s)".
struct Range {
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
};

class VERTISIM_SDK_EXPORT Params {
 public:
  // A view of `node` (normally a map) whose key path is `path` ("plugins.wind.params").
  // `node` must outlive the view and every child view.
  Params(const ParamNode& node, std::string path);

  const std::string& path() const { return path_; }
  const ParamNode& node() const { return *node_; }
  const SourceMark& mark() const { return node_->mark; }
  // "plugins.wind.params.speed" for key "speed".
  std::string path_of(std::string_view key) const;

  // True when `key` is present and not null. Records the key as known.
  bool has(std::string_view key) const;
  // Records keys this plugin accepts but reads later (or ignores on purpose).
  void allow(std::initializer_list<std::string_view> keys) const;

  std::string string(std::string_view key, std::string_view fallback) const;
  std::string require_string(std::string_view key) const;
  // One of `allowed`; the error lists them and suggests the closest.
  std::string choice(std::string_view key, std::initializer_list<std::string_view> allowed,
                     std::string_view fallback) const;

  double number(std::string_view key, double fallback, Range range = {}) const;
  double require_number(std::string_view key, Range range = {}) const;
  std::int64_t integer(std::string_view key, std::int64_t fallback, Range range = {}) const;
  std::int64_t require_integer(std::string_view key, Range range = {}) const;
  bool boolean(std::string_view key, bool fallback) const;

  // A quantity with a unit, returned in SI. `fallback` carries its unit ("150 mph"), which sets
  // the dimension and the unit of a plain number written without one.
  double quantity(std::string_view key, std::string_view fallback, Range range = {}) const;
  double require_quantity(std::string_view key, Dimension dimension, std::string_view plain_unit,
                          Range range = {}) const;
  // A share: "20 %" or a plain fraction 0.2; must lie in [0, 1] unless `range` says otherwise.
  double fraction(std::string_view key, double fallback, Range range = {0.0, 1.0}) const;

  std::vector<double> numbers(std::string_view key) const;  // empty when absent
  std::vector<std::string> strings(std::string_view key) const;
  std::vector<double> quantities(std::string_view key, Dimension dimension,
                                 std::string_view plain_unit) const;

  // A map under `key` (required) / if present.
  Params child(std::string_view key) const;
  std::optional<Params> optional_child(std::string_view key) const;
  // A sequence of maps under `key`; empty when absent.
  std::vector<Params> list(std::string_view key) const;

  // Declares the keys this map (a plugin's `params:`) may have: the host calls it with the
  // plugin's parameters() before configure. From then on a getter (or has/allow) for a key of
  // this map that is not declared throws std::logic_error naming `plugin` and the key, a bug in
  // the plugin rather than in the scenario; check_no_unknown_keys accepts the declared keys and
  // suggests the closest of them. Child maps and list items are not affected.
  void declare(std::string plugin, std::vector<std::string> names) const;
  void declare(std::string plugin, ParamSpecList specs) const;

  // Throws ParamError for the first key of this map (and of every child view taken from it)
  // that no getter asked for, with the closest known key as a suggestion.
  void check_no_unknown_keys() const;

  // A plugin's own validation error, located on `key` (or on this map when key is empty).
  [[noreturn]] void fail(std::string_view key, std::string problem, std::string hint = {}) const;

 private:
  struct Access;
  Params(const ParamNode& node, std::string path, std::shared_ptr<Access> access);
  const ParamNode* lookup(std::string_view key) const;
  void check_declared(std::string_view key) const;
  const ParamNode& require(std::string_view key, std::string_view expected) const;
  void check_unknown(const ParamNode& node, const std::string& path) const;

  const ParamNode* node_;
  std::string path_;
  std::shared_ptr<Access> access_;
};

// Closest of `candidates` to `word` by edit distance, if reasonably close ("sped" → "speed").
VERTISIM_SDK_EXPORT std::optional<std::string> closest_match(
    std::string_view word, const std::vector<std::string>& candidates);

}  // namespace vertisim::sdk
