#pragma once
// The binary contract between the VertiSim++ host and a plugin library.
//
// A plugin library exports exactly one C symbol, kManifestSymbol, returning a PluginManifest.
// The host reads abi_version and the two struct sizes first and refuses the library on any
// mismatch before it touches anything else. Bump kAbiVersion whenever a type that crosses the
// boundary (every header of sdk/) changes layout or virtual-function order.

#include <cstdint>

#define VERTISIM_SDK_EXPORT __attribute__((visibility("default")))

namespace vertisim::sdk {

// 2: NetworkView::plan(), DispatchPolicy::needs_plan() and metrics(),
// PlanningInputs::charge_steps(). 3: PlanningInputs::parking_pads. 4: CommandSink::wake_at()
// returns a WakeupResult. 5: PluginEntry::parameters (declared parameters, param_spec.hpp) and
// Params::declare(). 6: RunInfo::published_dir (sinks write into a staging folder).
inline constexpr std::uint32_t kAbiVersion = 6;
inline constexpr const char* kManifestSymbol = "vertisim_plugin_manifest";

// The families of plugins a scenario composes.
enum class PluginKind : std::uint32_t {
  wind,
  aircraft,
  charger,
  demand,
  dispatch,
  output,
  planner
};

// The kind's key in a scenario (`plugins.wind`, ...) and in `vertisim plugins`.
constexpr const char* to_string(PluginKind kind) {
  switch (kind) {
    case PluginKind::wind: return "wind";
    case PluginKind::aircraft: return "aircraft";
    case PluginKind::charger: return "charger";
    case PluginKind::demand: return "demand";
    case PluginKind::dispatch: return "dispatch";
    case PluginKind::output: return "output";
    case PluginKind::planner: return "planner";
  }
  return "unknown";
}

}  // namespace vertisim::sdk
