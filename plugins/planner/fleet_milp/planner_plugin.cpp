#include "planner_plugin.hpp"

#include <filesystem>
#include <string>
#include <system_error>

namespace vertisim::plugins::planner {

sdk::ParamSpecList FleetMilpPlanner::parameters() {
  using K = sdk::ParamKind;
  static constexpr sdk::ParamSpec specs[] = {
      {"time_limit", K::quantity, "s", "60 s", "(0, 1e6] s", "wall clock, model building included"},
      {"relative_gap", K::fraction, "", "0", "[0, 1]",
       "stop when (best − bound) / best ≤ this; 0 proves optimality"},
      {"threads", K::integer, "", "1", "[1, 64]",
       "CBC threads (its parallel search is not deterministic)"},
      {"seed", K::integer, "", "the run's seed", "[0, 2147483647]", "CBC/CLP random seed"},
      {"flight_weight", K::number, "", "1e-5", "[0, 1]",
       "α of the objective fleet + α · flights; α · flights must stay below 1"},
      {"formulation", K::choice, "", "strengthened", "strengthened, plain",
       "`plain`: the paper's statement with every column integer"},
      {"log_level", K::integer, "", "1", "[0, 4]",
       "CBC's verbosity; its messages go to the log at debug level"},
      {"model_file", K::string, "", "", "",
       "write the MILP as built (MPS) to this file before solving"},
      {"coarse_first", K::boolean, "", "true", "",
       "with 24 or more (even) levels, solve on half the levels first for a first incumbent"},
  };
  return sdk::param_list(specs);
}

void FleetMilpPlanner::configure(const sdk::PluginContext& context) {
  const sdk::Params& params = context.params;
  MilpOptions o;
  o.time_limit_s = params.quantity("time_limit", "60 s", {0.0, 1e6});
  if (!(o.time_limit_s > 0.0)) params.fail("time_limit", "must be greater than zero");
  o.relative_gap = params.fraction("relative_gap", 0.0, {0.0, 1.0});
  o.threads = static_cast<int>(params.integer("threads", 1, {1.0, 64.0}));
  o.seed = static_cast<std::uint64_t>(params.integer(
      "seed", static_cast<std::int64_t>(context.seed & 0x7fffffffULL), {0.0, 2147483647.0}));
  o.flight_weight = params.number("flight_weight", 1e-5, {0.0, 1.0});
  o.formulation = params.choice("formulation", {"strengthened", "plain"}, "strengthened") == "plain"
                      ? Formulation::plain
                      : Formulation::strengthened;
  o.log_level = static_cast<int>(params.integer("log_level", 1, {0.0, 4.0}));
  o.model_file = params.string("model_file", "");
  if (std::error_code ec; !o.model_file.empty() && std::filesystem::is_directory(o.model_file, ec))
    params.fail("model_file", "'" + o.model_file + "' is a folder, not a file",
                "name a file in it, e.g. '" +
                    (std::filesystem::path(o.model_file) / "model.mps").string() + "'");
  o.coarse_first = params.boolean("coarse_first", true);
  options_ = o;
  log_ = context.log;
}

sdk::Plan FleetMilpPlanner::plan(const sdk::PlanningInputs& inputs) {
  last_ = solve_fleet_milp_report(inputs, options_, log_);
  return last_.plan;
}

}  // namespace vertisim::plugins::planner
