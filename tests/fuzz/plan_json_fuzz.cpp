// Fuzz target: the plan.json reader (`planning.plan` of a run, core/planning/plan_file.hpp),
// followed by what a run does with an accepted plan: sdk::fleet_at_start. The vertiport ids the
// reader checks the file against are taken from the file's own `vertiport_ids` when it has them
// (so that inputs get past that check), else A and B.

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "config/yaml_tree.hpp"
#include "fuzz_support.hpp"
#include "planning/plan_file.hpp"
#include "vertisim/sdk/fleet_planner.hpp"

namespace {

std::vector<std::string> ids_in(std::string_view text) {
  std::vector<std::string> ids;
  try {
    const vertisim::sdk::ParamNode root = vertisim::config::parse_yaml(text, "plan.json");
    if (root.type != vertisim::sdk::ParamNode::Type::map) return {"A", "B"};
    const vertisim::sdk::ParamNode* list = root.find("vertiport_ids");
    if (list == nullptr || list->type != vertisim::sdk::ParamNode::Type::sequence)
      return {"A", "B"};
    for (const auto& item : list->items)
      if (item.type == vertisim::sdk::ParamNode::Type::scalar) ids.push_back(item.scalar);
  } catch (const std::runtime_error&) {
    return {"A", "B"};
  }
  return ids;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace vertisim;
  static const fuzz::InputFile file("plan.json");
  const std::string_view text = fuzz::as_text(data, size);
  const std::vector<std::string> ids = ids_in(text);
  fuzz::expect_accept_or_reject([&] {
    const sdk::RunPlan plan = planning::read_plan_json(file.write(text), ids);
    const auto fleet = sdk::fleet_at_start(plan);
    for (const auto& a : fleet)
      fuzz::check(a.vertiport >= 0 && a.vertiport < plan.inputs.vertiports && a.soc_level >= 0 &&
                      a.soc_level <= plan.inputs.soc_levels,
                  "starting aircraft on the plan's grid");
  });
  return 0;
}
