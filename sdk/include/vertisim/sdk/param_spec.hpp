#pragma once
// Declared parameters: each plugin class lists the keys of its `params:` once, as plain data the
// host reads from the manifest without creating or configuring the plugin:
//
//   static vertisim::sdk::ParamSpecList parameters() {
//     static constexpr vertisim::sdk::ParamSpec specs[] = {
//         {"power", vertisim::sdk::ParamKind::quantity, "kW", "350 kW", "> 0", "what it draws"},
//     };
//     return vertisim::sdk::param_list(specs);
//   }
//
// `entry<T>` (plugin.hpp) puts T::parameters in the manifest. The host then refuses a getter for
// a key the list does not name (a bug in the plugin), suggests declared keys for a misspelt one,
// and prints the list with `vertisim plugins --describe NAME`. Standard library only.

#include <cstddef>
#include <cstdint>

namespace vertisim::sdk {

enum class ParamKind : std::uint32_t {
  quantity,  // a value with a unit; `unit` is the unit of a plain number ("kW")
  fraction,  // 0.2 or "20 %"
  number,
  integer,
  boolean,
  string,  // also paths
  choice,  // one of the words listed in `range` ("linear, nearest")
  list,    // a sequence; `unit` may say of what ("numbers", "{soc, power_fraction}")
  map,     // a nested map; `unit` may name its keys
};

inline constexpr std::uint32_t kParamKindCount = static_cast<std::uint32_t>(ParamKind::map) + 1;

// One declared key. Every string is static, owned by the plugin library; "" when not applicable.
struct ParamSpec {
  const char* name;      // the key under `params:`
  ParamKind kind;        //
  const char* unit;      // quantity: the unit of a plain number; list/map: what it holds
  const char* fallback;  // the default as written ("350 kW", "true"), "" when required or none
  const char* range;     // as text ("> 0", "[0, 1]"); choice: the allowed words
  const char* doc;       // one line
};

struct ParamSpecList {
  const ParamSpec* items = nullptr;
  std::uint32_t count = 0;
};

using ParametersFn = ParamSpecList (*)();

template <std::size_t N>
constexpr ParamSpecList param_list(const ParamSpec (&specs)[N]) {
  return ParamSpecList{specs, static_cast<std::uint32_t>(N)};
}

constexpr const char* to_string(ParamKind kind) {
  switch (kind) {
    case ParamKind::quantity: return "quantity";
    case ParamKind::fraction: return "fraction";
    case ParamKind::number: return "number";
    case ParamKind::integer: return "integer";
    case ParamKind::boolean: return "boolean";
    case ParamKind::string: return "string";
    case ParamKind::choice: return "choice";
    case ParamKind::list: return "list";
    case ParamKind::map: return "map";
  }
  return "unknown";
}

}  // namespace vertisim::sdk
