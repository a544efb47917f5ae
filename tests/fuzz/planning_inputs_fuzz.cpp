// Fuzz target: the planning-inputs JSON reader (`vertisim plan --inputs FILE`,
// core/planning/plan_file.hpp). Accepted inputs must have the sizes the planner indexes by, and
// must survive a write/read round trip unchanged.

#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>

#include "fuzz_support.hpp"
#include "planning/plan_file.hpp"
#include "planning/planning_inputs.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace vertisim;
  static const fuzz::InputFile file("inputs.json");
  static const fuzz::InputFile rewritten("rewritten.json");
  fuzz::expect_accept_or_reject([&] {
    const sdk::PlanningInputs in =
        planning::read_planning_inputs_json(file.write(fuzz::as_text(data, size)));
    const std::size_t cells = static_cast<std::size_t>(in.vertiports) *
                              static_cast<std::size_t>(in.vertiports) *
                              static_cast<std::size_t>(in.steps);
    fuzz::check(in.vertiports > 0 && in.steps > 0 && in.soc_levels > 0, "positive dimensions");
    fuzz::check(in.flight_demand.size() == cells && in.flight_steps.size() == cells &&
                    in.flight_levels.size() == cells,
                "f, tau and kappa hold vertiports^2 x steps values");
    fuzz::check(in.charge_time_s.size() == static_cast<std::size_t>(in.soc_levels),
                "one charge time per level");
    fuzz::check(in.chargers.size() == static_cast<std::size_t>(in.vertiports),
                "one charger count per vertiport");
    (void)in.charge_steps(0, in.soc_levels);

    std::ostringstream first;
    planning::write_planning_inputs_json(in, first);
    const sdk::PlanningInputs again =
        planning::read_planning_inputs_json(rewritten.write(first.str()));
    std::ostringstream second;
    planning::write_planning_inputs_json(again, second);
    fuzz::check(first.str() == second.str(), "write(read(write(inputs))) == write(inputs)");
  });
  return 0;
}
