#include "app/variant_scenario.hpp"

namespace vertisim::app {

std::vector<const config::PluginChoice*> plugin_slots(const config::Scenario& s) {
  std::vector<const config::PluginChoice*> slots{&s.wind, &s.aircraft, &s.charger, &s.demand,
                                                 &s.dispatch};
  if (s.planner) slots.push_back(&*s.planner);
  for (const auto& o : s.outputs) slots.push_back(&o);
  return slots;
}

VariantScenario load_variant_scenario(const std::filesystem::path& file,
                                      const config::Scenario& base,
                                      const std::vector<config::LabelledOverride>& before,
                                      const std::vector<config::LabelledOverride>& swapping,
                                      const std::vector<config::LabelledOverride>& after,
                                      const std::string& reset_label) {
  auto all = [&](const std::vector<config::LabelledOverride>& resets) {
    std::vector<config::LabelledOverride> out = before;
    out.insert(out.end(), resets.begin(), resets.end());
    out.insert(out.end(), swapping.begin(), swapping.end());
    out.insert(out.end(), after.begin(), after.end());
    return out;
  };
  VariantScenario v{config::load_scenario_labelled(file, all({})), all({}), {}};
  std::vector<config::LabelledOverride> resets;
  for (const config::PluginChoice* slot : plugin_slots(v.scenario))
    for (const config::PluginChoice* was : plugin_slots(base))
      if (slot->instance == was->instance && slot->name != was->name) {
        v.resets.push_back(slot->instance + " is " + slot->name + " instead of " + was->name +
                           "; " + was->params_path + " start from its defaults");
        resets.push_back({was->params_path + "={}", reset_label});
      }
  if (resets.empty()) return v;
  v.overrides = all(resets);
  v.scenario = config::load_scenario_labelled(file, v.overrides);
  return v;
}

}  // namespace vertisim::app
