#pragma once
// The plugin base class, what a plugin receives in `configure`, the manifest a library exports,
// and the one registration macro:
//
//   class ConstantWind final : public vertisim::sdk::WindModel { ... };
//   VERTISIM_PLUGINS(vertisim::sdk::entry<ConstantWind>("wind.constant", "1.0.0", "Uniform wind"))
//
// Lifetime rules the host guarantees: a plugin object is created and destroyed by its own
// library (so new/delete match), configured once before any other call, and destroyed before
// its library is unloaded. Exceptions thrown from a plugin call are caught by the host and
// reported with the plugin's name; derive them from std::exception (ParamError for bad input).

#include <concepts>
#include <cstdint>
#include <string>

#include "vertisim/sdk/abi.hpp"
#include "vertisim/sdk/log.hpp"
#include "vertisim/sdk/param_spec.hpp"
#include "vertisim/sdk/params.hpp"

namespace vertisim::sdk {

// Facts about the scenario every plugin may read.
struct ScenarioInfo {
  std::string name;
  std::string source_file;        // the YAML file as the user named it, "" when built in code
  std::uint64_t seed = 0;         // the scenario's master seed
  std::int64_t start_unix_s = 0;  // simulation time 0 as UTC seconds since 1970-01-01
  double horizon_s = 0.0;         // length of the simulated period
};

struct PluginContext {
  const Params& params;  // the plugin's `params:` subtree (an empty map when absent)
  Log log;               // routed into the host's logger, tagged with the instance name
  const ScenarioInfo& scenario;
  std::string instance;  // where the scenario names the plugin, e.g. "plugins.wind"
  std::uint64_t seed =
      0;  // seed of this plugin's own random stream (derived from the scenario seed)
};

class VERTISIM_SDK_EXPORT Plugin {
 public:
  virtual ~Plugin();
  // Reads parameters and prepares the model. Called once, before anything else.
  virtual void configure(const PluginContext& context);
};

using CreateFn = Plugin* (*)();
using DestroyFn = void (*)(Plugin*);

// One plugin a library provides. Strings are static and owned by the library.
struct PluginEntry {
  const char* name;  // "<kind>.<model>", e.g. "wind.constant"; unique among loaded libraries
  PluginKind kind;
  const char* version;  // the plugin's own version, e.g. "1.0.0"
  const char* summary;  // one line for `vertisim plugins`
  CreateFn create;
  DestroyFn destroy;
  // The plugin's declared parameters (T::parameters), read without creating the plugin;
  // nullptr when the class declares none (then its getters are not checked against a list).
  ParametersFn parameters;
};

// What the exported symbol returns. The first three fields never move: the host checks them
// before reading anything else.
struct PluginManifest {
  std::uint32_t abi_version;    // kAbiVersion the library was built with
  std::uint32_t manifest_size;  // sizeof(PluginManifest) in the library
  std::uint32_t entry_size;     // sizeof(PluginEntry) in the library
  std::uint32_t entry_count;
  const PluginEntry* entries;
};

using ManifestFn = const PluginManifest* (*)();

// True when T declares its parameters: `static ParamSpecList parameters()` (param_spec.hpp).
template <class T>
concept DeclaresParameters = requires {
  { T::parameters() } -> std::same_as<ParamSpecList>;
};

// Builds the entry of plugin class T; T derives from one of the seven kind interfaces, which
// define T::kind, and declares its parameters with a static parameters().
template <class T>
constexpr PluginEntry entry(const char* name, const char* version, const char* summary) {
  ParametersFn parameters = nullptr;
  if constexpr (DeclaresParameters<T>) parameters = &T::parameters;
  return PluginEntry{name,
                     T::kind,
                     version,
                     summary,
                     []() -> Plugin* { return new T(); },
                     [](Plugin* p) { delete static_cast<T*>(p); },
                     parameters};
}

}  // namespace vertisim::sdk

// Exports the library's manifest. Use once per plugin library, at namespace scope.
#define VERTISIM_PLUGINS(...)                                                       \
  extern "C" VERTISIM_SDK_EXPORT const ::vertisim::sdk::PluginManifest*             \
  vertisim_plugin_manifest() {                                                      \
    static const ::vertisim::sdk::PluginEntry entries[] = {__VA_ARGS__};            \
    static const ::vertisim::sdk::PluginManifest manifest{                          \
        ::vertisim::sdk::kAbiVersion, sizeof(::vertisim::sdk::PluginManifest),      \
        sizeof(::vertisim::sdk::PluginEntry),                                       \
        static_cast<std::uint32_t>(sizeof(entries) / sizeof(entries[0])), entries}; \
    return &manifest;                                                               \
  }
