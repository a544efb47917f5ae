// Plugin-call overhead: WindModel::wind() on wind.constant loaded through PluginCatalog
// (a virtual call into a shared object opened with RTLD_LOCAL), against a local object.
#include <benchmark/benchmark.h>

#include <cmath>

#include "plugin/catalog.hpp"
#include "vertisim/sdk/wind_model.hpp"

namespace {

using namespace vertisim;

class LocalWind final : public sdk::WindModel {
 public:
  sdk::WindVector wind(const sdk::WindQuery&) const override { return sdk::wind_from(11.4, 3.94); }
};

sdk::WindQuery query(std::int64_t i) {
  return sdk::WindQuery{{36.6 + 1e-6 * static_cast<double>(i & 1023), -121.8}, 450.0, static_cast<double>(i)};
}

void BM_LocalVirtualCall(benchmark::State& state) {
  LocalWind local;
  const sdk::WindModel* model = &local;
  benchmark::DoNotOptimize(model);  // hide the dynamic type: a real virtual call, as for a plugin
  std::int64_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(model->wind(query(i++)));
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_LocalVirtualCall);

plugin::PluginInstance<sdk::WindModel> load_constant_wind(const plugin::PluginCatalog& catalog) {
  sdk::ParamNode node = sdk::ParamNode::make_map();
  node.set("speed", sdk::ParamNode::make_scalar("25.5 mph"));
  node.set("from", sdk::ParamNode::make_scalar("226 deg"));
  const sdk::Params params(node, "plugins.wind.params");
  const sdk::ScenarioInfo info{};
  return catalog.create<sdk::WindModel>("wind.constant", sdk::PluginContext{params, {}, info, "plugins.wind", 1});
}

void BM_LoadedPluginCall(benchmark::State& state) {
  plugin::PluginCatalog catalog;
  catalog.scan({{VERTISIM_SHIPPED_PLUGIN_DIR, "build tree"}});
  auto wind = load_constant_wind(catalog);
  const sdk::WindModel& model = *wind;
  std::int64_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(model.wind(query(i++)));
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_LoadedPluginCall);

void BM_LoadedPluginGuardedCall(benchmark::State& state) {
  plugin::PluginCatalog catalog;
  catalog.scan({{VERTISIM_SHIPPED_PLUGIN_DIR, "build tree"}});
  auto wind = load_constant_wind(catalog);
  std::int64_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(wind.call("wind", [&](const sdk::WindModel& m) { return m.wind(query(i)); }));
    ++i;
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_LoadedPluginGuardedCall);

}  // namespace

BENCHMARK_MAIN();
