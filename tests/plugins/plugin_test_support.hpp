#pragma once
// Helpers for the plugin tests: parameter trees written by hand, and configure() called the
// way the host calls it (then the unknown-key check).

#include <cstdint>
#include <initializer_list>
#include <string>
#include <utility>

#include "vertisim/sdk/network.hpp"
#include "vertisim/sdk/plugin.hpp"

namespace vertisim::test {

// A map node {key: scalar, ...}.
inline sdk::ParamNode params_map(
    std::initializer_list<std::pair<std::string, std::string>> scalars = {}) {
  sdk::ParamNode node = sdk::ParamNode::make_map();
  for (const auto& [key, value] : scalars) node.set(key, sdk::ParamNode::make_scalar(value));
  return node;
}

// A sequence node of scalars.
inline sdk::ParamNode params_list(std::initializer_list<std::string> items) {
  sdk::ParamNode node = sdk::ParamNode::make_sequence();
  for (const auto& item : items) node.items.push_back(sdk::ParamNode::make_scalar(item));
  return node;
}

// A sequence node of maps.
inline sdk::ParamNode maps_list(std::initializer_list<sdk::ParamNode> maps) {
  sdk::ParamNode node = sdk::ParamNode::make_sequence();
  for (const auto& m : maps) node.items.push_back(m);
  return node;
}

// The scenario facts tests use unless they say otherwise.
inline sdk::ScenarioInfo test_scenario() {
  return sdk::ScenarioInfo{"test", "", 7, 0, 86400.0};
}

// Configures `plugin` with `node` as its params, then rejects keys it did not read.
template <class PluginT>
void configure(PluginT& plugin, const sdk::ParamNode& node, std::uint64_t seed,
               const sdk::ScenarioInfo& scenario, sdk::Log log = {}) {
  const sdk::Params params(node, "plugins.test.params");
  const sdk::PluginContext context{params, log, scenario, "plugins.test", seed};
  plugin.configure(context);
  params.check_no_unknown_keys();
}

template <class PluginT>
void configure(PluginT& plugin, const sdk::ParamNode& node, std::uint64_t seed = 1,
               sdk::Log log = {}) {
  configure(plugin, node, seed, test_scenario(), log);
}

// A network of vertiports with these ids (1 FATO, 4 pads, 2 chargers each).
inline sdk::NetworkInfo network(std::initializer_list<const char*> ids) {
  sdk::NetworkInfo n;
  for (const char* id : ids) n.vertiports.push_back({id, id, {}, 1, 4, 2});
  return n;
}

}  // namespace vertisim::test
