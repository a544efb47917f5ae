#include "@MODEL@.hpp"

#include <numeric>
#include <string>

namespace @MODEL@_plugin {

namespace sdk = vertisim::sdk;

vertisim::sdk::ParamSpecList @CLASS@::parameters() {
  using K = vertisim::sdk::ParamKind;
  // name, kind, unit of a plain number, default, range, doc
  static constexpr vertisim::sdk::ParamSpec specs[] = {
      {"time_limit", K::quantity, "s", "60 s", "[0, 1e9 s]", "wall-clock limit of a solve"},
  };
  return vertisim::sdk::param_list(specs);
}

void @CLASS@::configure(const sdk::PluginContext& context) {
  time_limit_s_ = context.params.quantity("time_limit", "60 s", {0.0, 1e9});
}

sdk::Plan @CLASS@::plan(const sdk::PlanningInputs& inputs) {
  sdk::Plan result;
  const auto cells = static_cast<std::size_t>(inputs.vertiports) *
                     static_cast<std::size_t>(inputs.vertiports) *
                     static_cast<std::size_t>(inputs.steps);
  if (inputs.vertiports <= 0 || inputs.steps <= 0 || inputs.flight_demand.size() != cells) {
    result.status = sdk::PlanStatus::error;
    result.message = "the planning inputs are inconsistent";
    return result;
  }
  const int flights = std::accumulate(inputs.flight_demand.begin(), inputs.flight_demand.end(), 0);
  result.status = sdk::PlanStatus::infeasible;
  result.message = "@NAME@ does not plan yet: " + std::to_string(flights) +
                   " flights demanded over " + std::to_string(inputs.steps) + " steps";
  return result;
}

}  // namespace @MODEL@_plugin
