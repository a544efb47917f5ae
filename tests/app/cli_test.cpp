// Smoke tests of the `vertisim` command line: the real binary, the real plugin loader and the
// shipped plugins, run as a user would.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "cli_runner.hpp"
#include "plan_replay.hpp"
#include "temp_folder.hpp"

namespace {

namespace fs = std::filesystem;
using test_support::read_file;
using test_support::TempFolder;

using Result = cli_support::CliResult;

Result vertisim(const std::string& arguments) {
  return cli_support::run_cli(VERTISIM_CLI, arguments);
}

const std::string kDefaultScenario = std::string(VERTISIM_SOURCE_DIR) + "/scenarios/monterey.yaml";

std::string default_scenario_text() {
  return read_file(kDefaultScenario);
}

TEST(Cli, HelpListsTheSubcommands) {
  const Result r = vertisim("--help");
  EXPECT_EQ(r.exit_code, 0);
  for (const char* sub : {"run", "validate", "plugins"})
    EXPECT_NE(r.output.find(sub), std::string::npos) << sub;
}

TEST(Cli, UnknownSubcommandIsAUsageError) {
  const Result r = vertisim("fly-me-to-the-moon");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("vertisim: error:"), std::string::npos) << r.output;
}

TEST(Cli, PluginsListsEveryKindFromTheBuildTree) {
  const Result r = vertisim("plugins");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("(build tree)"), std::string::npos) << r.output;
  for (const char* name :
       {"wind.calm", "wind.constant", "aircraft.constant_power", "charger.constant_rate",
        "demand.poisson", "dispatch.first_available", "output.csv", "output.json"}) {
    EXPECT_NE(r.output.find(name), std::string::npos) << name << "\n" << r.output;
  }
  EXPECT_EQ(r.output.find("refused libraries"), std::string::npos) << r.output;
}

TEST(Cli, PluginsReportsARefusedLibraryWithItsReason) {
  TempFolder folder("refused");
  folder.write("libbroken.so", "not a shared object\n");
  const Result r = vertisim("plugins --plugin-path " + folder.path().string());
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("refused libraries"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("libbroken.so: not a loadable library"), std::string::npos) << r.output;
}

TEST(Cli, PluginsDescribePrintsKindVersionLibraryAndTheParameterTable) {
  const Result r = vertisim("plugins --describe charger.cc_taper");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  for (const char* text : {"charger.cc_taper: charger plugin, version 1.0.0", "library: ",
                           "libvertisim_charger_cc_taper.so", "NAME            KIND/UNIT",
                           "  power           power (kW)                     350 kW   > 0        "
                           "what the charger draws",
                           "  curve           list of {soc, power_fraction}  none"}) {
    EXPECT_NE(r.output.find(text), std::string::npos) << text << "\n" << r.output;
  }
  const Result calm = vertisim("plugins --describe wind.calm");
  EXPECT_EQ(calm.exit_code, 0) << calm.output;
  EXPECT_NE(calm.output.find("parameters: none"), std::string::npos) << calm.output;
}

TEST(Cli, PluginsDescribeMarkdownPrintsOnlyTheTable) {
  const Result r = vertisim("plugins --describe planner.fleet_milp --markdown");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(r.output.rfind(
                "| key | kind / unit | default | range | meaning |\n|---|---|---|---|---|\n", 0),
            0u)
      << r.output;
  EXPECT_NE(r.output.find("| `time_limit` | time (s) | `60 s` | (0, 1e6] s | wall clock, model "
                          "building included |\n"),
            std::string::npos)
      << r.output;
  EXPECT_NE(
      r.output.find("| `formulation` | choice | `strengthened` | one of strengthened, plain |"),
      std::string::npos)
      << r.output;
  EXPECT_EQ(r.output.find("library"), std::string::npos) << r.output;
}

TEST(Cli, PluginsDescribeOfAnUnknownPluginIsAUsageErrorWithASuggestion) {
  const Result r = vertisim("plugins --describe dispatch.ondemand");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("vertisim: error: plugins --describe: unknown plugin "
                          "'dispatch.ondemand'; did you mean 'dispatch.on_demand'?"),
            std::string::npos)
      << r.output;
  const Result markdown_alone = vertisim("plugins --markdown");
  EXPECT_EQ(markdown_alone.exit_code, 2) << markdown_alone.output;
}

TEST(Cli, ValidateAcceptsTheDefaultScenario) {
  const Result r = vertisim("validate " + kDefaultScenario);
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("valid scenario 'monterey-80mi'"), std::string::npos) << r.output;
}

TEST(Cli, ValidateReportsLineColumnAndKeyPathOfABadValue) {
  TempFolder folder("bad-value");
  std::string text = default_scenario_text();
  const std::string from = "distance: 80 mi";
  text.replace(text.find(from), from.size(), "distance: 80 furlongs");
  const fs::path file = folder.write("bad.yaml", text);
  const Result r = vertisim("validate " + file.string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find(file.string() + ":"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("network.vertiports.1.from.distance"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("furlongs"), std::string::npos) << r.output;
}

TEST(Cli, UnknownPluginSuggestsTheClosest) {
  const Result r =
      vertisim("validate " + kDefaultScenario + " --set plugins.demand.plugin=demand.poison");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("unknown plugin 'demand.poison'; did you mean 'demand.poisson'?"),
            std::string::npos)
      << r.output;
}

TEST(Cli, UnknownPluginParameterIsRejected) {
  const Result r =
      vertisim("validate " + kDefaultScenario + " --set plugins.charger.params.pwer=\"300 kW\"");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("plugins.charger.params.pwer: unknown key 'pwer'; did you mean 'power'?"),
            std::string::npos)
      << r.output;
}

TEST(Cli, MalformedYamlIsOneClearError) {
  TempFolder folder("malformed");
  const fs::path file = folder.write("broken.yaml", "name: x\nnetwork: [unclosed\n");
  const Result r = vertisim("run " + file.string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find(file.string() + ":"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("terminate"), std::string::npos) << r.output;
}

TEST(Cli, RunWritesOutputsAndPrintsTheSummary) {
  TempFolder folder("run");
  const fs::path out = folder.path() / "out";
  const Result r = vertisim("run " + kDefaultScenario + " -o " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("passengers.delivered"), std::string::npos) << r.output;
  EXPECT_TRUE(fs::exists(out / "summary.json")) << r.output;
  EXPECT_TRUE(fs::exists(out / "flights.csv")) << r.output;
  EXPECT_TRUE(fs::exists(out / "passengers.csv")) << r.output;
  for (const auto& e : fs::directory_iterator(out)) {
    EXPECT_EQ(e.path().string().find(".tmp"), std::string::npos) << "temporary left: " << e.path();
  }
}

TEST(Cli, SameSeedGivesByteIdenticalOutputsAndAnotherSeedDoesNot) {
  TempFolder folder("determinism");
  const fs::path a = folder.path() / "a", b = folder.path() / "b", c = folder.path() / "c";
  ASSERT_EQ(vertisim("run " + kDefaultScenario + " -o " + a.string()).exit_code, 0);
  ASSERT_EQ(vertisim("run " + kDefaultScenario + " -o " + b.string()).exit_code, 0);
  ASSERT_EQ(vertisim("run " + kDefaultScenario + " --seed 7 -o " + c.string()).exit_code, 0);
  EXPECT_EQ(read_file(a / "passengers.csv"), read_file(b / "passengers.csv"));
  EXPECT_EQ(read_file(a / "flights.csv"), read_file(b / "flights.csv"));
  EXPECT_NE(read_file(a / "passengers.csv"), read_file(c / "passengers.csv"));
}

TEST(Cli, UnwritableOutputFolderFailsWithoutLeavingFiles) {
  if (geteuid() == 0) {
    // root ignores folder permissions: use a path below a regular file instead.
    TempFolder folder("unwritable-root");
    const fs::path file = folder.write("a-file", "x");
    const Result r = vertisim("run " + kDefaultScenario + " -o " + (file / "out").string());
    EXPECT_EQ(r.exit_code, 1) << r.output;
    EXPECT_NE(r.output.find("cannot create output folder"), std::string::npos) << r.output;
    return;
  }
  TempFolder folder("unwritable");
  const fs::path out = folder.path() / "out";
  fs::create_directories(out);
  fs::permissions(out, fs::perms::owner_read | fs::perms::owner_exec);
  const Result r = vertisim("run " + kDefaultScenario + " -o " + out.string());
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_TRUE(fs::is_empty(out));
}

TEST(Cli, AFailedRunLeavesNoEmptyOutputFolderBehind) {
  // output.csv checks its `tables` in begin(), after the output folder is made: the run fails
  // there, and the folders it created (out and its parent) are gone again.
  const std::string bad_sink =
      " --set 'outputs.sinks=[{plugin: output.json}, {plugin: output.csv, params: {tables: "
      "[no_such_table]}}]'";
  TempFolder folder("failed-run");
  const fs::path created = folder.path() / "new" / "out";
  const Result r = vertisim("run " + kDefaultScenario + bad_sink + " -o " + created.string());
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("unknown table 'no_such_table'"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(folder.path() / "new")) << r.output;
  EXPECT_TRUE(fs::is_empty(folder.path()));

  // A folder that was there before the run stays, and stays empty.
  const fs::path existing = folder.path() / "existing";
  fs::create_directories(existing);
  const Result again = vertisim("run " + kDefaultScenario + bad_sink + " -o " + existing.string());
  EXPECT_EQ(again.exit_code, 1) << again.output;
  EXPECT_TRUE(fs::is_directory(existing));
  EXPECT_TRUE(fs::is_empty(existing));
}

TEST(Cli, UnknownLayoutPresetIsLocatedWithTheKnownOnes) {
  const Result r =
      vertisim("validate " + kDefaultScenario + " --set network.vertiports.0.layout=tripple_fato");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(
      r.output.find(
          "network.vertiports.0.layout: unknown vertiport layout preset 'tripple_fato' (known: "
          "single_fato, two_fato)"),
      std::string::npos)
      << r.output;
}

TEST(Cli, LayoutPresetAndGroundTimesChangeTheRun) {
  const Result base = vertisim("run " + kDefaultScenario + " --no-outputs");
  const Result two = vertisim("run " + kDefaultScenario +
                              " --no-outputs --set network.vertiports.0.layout=two_fato"
                              " --set network.vertiports.1.taxi_out=\"3 min\"");
  ASSERT_EQ(base.exit_code, 0) << base.output;
  ASSERT_EQ(two.exit_code, 0) << two.output;
  EXPECT_NE(base.output.substr(base.output.find("passengers.trip_s.mean")),
            two.output.substr(two.output.find("passengers.trip_s.mean")));
}

TEST(Cli, SetOverridesAScenarioValue) {
  TempFolder folder("set");
  const Result r =
      vertisim("run " + kDefaultScenario +
               " --no-outputs --set fleet.size=2 --set 'fleet.placement={A: 1, B: 1}'");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("fleet 2"), std::string::npos) << r.output;
}

}  // namespace

// ---- the optimizer-driven dispatch, end to end: plan, fly the plan, compare.

// A coarse grid (10-min steps, 8 levels) keeps the MILP small enough for a test (about 2 s).
const std::string kCoarsePlan = " --set 'planning.step=10 min' --set planning.soc_levels=8";
const std::string kOptimized =
    " --set plugins.dispatch.plugin=dispatch.optimized --set 'plugins.dispatch.params={}'";

// The value printed after `name` in a run summary line ("  passengers.unserved   0").
double summary_value(const std::string& output, const std::string& name) {
  const auto at = output.find("  " + name + " ");
  if (at == std::string::npos) return -1.0;
  return std::stod(output.substr(at + name.size() + 2));
}

int plan_fleet(const std::string& plan_output) {
  const std::string key = ": optimal, fleet ";
  const auto at = plan_output.find(key);
  return at == std::string::npos ? -1 : std::stoi(plan_output.substr(at + key.size()));
}

TEST(Cli, PlanWritesSchedulesAndARunFliesItWithZeroSpill) {
  const TempFolder folder("plan-and-fly");
  const std::string plan_dir = (folder.path() / "plan").string();
  const Result plan = vertisim("plan " + kDefaultScenario + kCoarsePlan + " -o " + plan_dir);
  ASSERT_EQ(plan.exit_code, 0) << plan.output;
  EXPECT_NE(plan.output.find(": optimal, fleet "), std::string::npos) << plan.output;
  for (const char* f :
       {"flight_schedule.csv", "charge_schedule.csv", "plan.json", "plan_summary.json"})
    EXPECT_TRUE(fs::exists(fs::path(plan_dir) / f)) << f;
  const int fleet = plan_fleet(plan.output);
  ASSERT_GT(fleet, 0);

  // Flying the saved plan and solving it again at the start of the run give the same day.
  const Result saved = vertisim("run " + kDefaultScenario + kCoarsePlan + kOptimized +
                                " --set planning.plan=" + plan_dir + " --no-outputs");
  ASSERT_EQ(saved.exit_code, 0) << saved.output;
  const Result solved =
      vertisim("run " + kDefaultScenario + kCoarsePlan + kOptimized + " --no-outputs");
  ASSERT_EQ(solved.exit_code, 0) << solved.output;
  for (const Result* r : {&saved, &solved}) {
    EXPECT_EQ(summary_value(r->output, "fleet.size"), fleet) << r->output;
    EXPECT_EQ(summary_value(r->output, "passengers.unserved"), 0.0) << r->output;
    EXPECT_GT(summary_value(r->output, "passengers.delivered"), 900.0) << r->output;
    EXPECT_EQ(summary_value(r->output, "plan.flights.pending_at_end"), 0.0) << r->output;
    EXPECT_EQ(summary_value(r->output, "plan.flights.flown"),
              summary_value(r->output, "plan.flights.planned"))
        << r->output;
  }
  for (const char* m :
       {"flights.flown", "energy.flight_kwh", "passengers.wait_s.mean", "plan.flight_delay_s.p95"})
    EXPECT_EQ(summary_value(saved.output, m), summary_value(solved.output, m)) << m;
}

// The planner's wall-clock limit lifted to the largest it accepts (11.6 days), for the two long
// plans below: with it the planner's path is the same on a busy machine as on an idle one
// (every stage budget is a share of the limit or a node count, docs/optimizer.md), so a slow run
// only takes longer. The scenarios' own 300 s did not hold on a loaded machine: at load 8 on
// 2 cores the paper scenario's coarse pass used up its 40 % (120 s) without a schedule.
const std::string kNoTimeLimit = " --set 'plugins.planner.params.time_limit=1e6 s'";

// The paper's scenario on its own grid (5-min steps, 32 levels of 2.5 %, parking limits): the
// plan is proven optimal (28 aircraft, docs/performance.md) and the run that flies it serves
// every passenger with that fleet and flies every planned flight. The plan takes 70 s of CPU
// (50 s idle, 143 s wall at load 8.5 on 2 cores).
TEST(Cli, ThePaperScenarioIsPlannedOptimallyAndFlownWithZeroSpill) {
  const TempFolder folder("paper-plan");
  const std::string plan_dir = (folder.path() / "plan").string();
  const Result plan = vertisim("plan " + kDefaultScenario + kNoTimeLimit + " -o " + plan_dir);
  ASSERT_EQ(plan.exit_code, 0) << plan.output;
  EXPECT_NE(plan.output.find("33 levels"), std::string::npos) << plan.output;
  EXPECT_EQ(plan_fleet(plan.output), 28) << plan.output;
  const Result run = vertisim("run " + kDefaultScenario + kOptimized +
                              " --set planning.plan=" + plan_dir + " --no-outputs");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_EQ(summary_value(run.output, "fleet.size"), 28.0) << run.output;
  EXPECT_EQ(summary_value(run.output, "passengers.unserved"), 0.0) << run.output;
  EXPECT_EQ(summary_value(run.output, "passengers.waiting_at_end"), 0.0) << run.output;
  EXPECT_EQ(summary_value(run.output, "plan.flights.flown"),
            summary_value(run.output, "plan.flights.planned"))
      << run.output;
  // Replayed in its own world, the plan is flown exactly (tests/app/plan_replay.hpp).
  plan_replay::expect_exact_replay(VERTISIM_CLI, kDefaultScenario, "", plan_dir, 28);
}

// The shipped five-vertiport network on its own grid (15-min steps, 8 levels, charger and
// parking limits that bind at every vertiport): the plan is proven optimal (36 aircraft, about
// 50 s idle, docs/performance.md; the test took 177 s at load 7, the paper one beside it 205 s),
// `vertisim plan` reports it per vertiport and per pair, and the run
// that flies it serves every passenger on all 20 directions with that fleet.
TEST(Cli, TheFiveVertiportNetworkIsPlannedOptimallyAndFlownWithZeroSpill) {
  const std::string scenario = std::string(VERTISIM_SOURCE_DIR) + "/scenarios/bay-area-5.yaml";
  const TempFolder folder("bay-area-5");
  const std::string plan_dir = (folder.path() / "plan").string();
  const Result plan = vertisim("plan " + scenario + kNoTimeLimit + " -o " + plan_dir);
  ASSERT_EQ(plan.exit_code, 0) << plan.output;
  EXPECT_EQ(plan_fleet(plan.output), 36) << plan.output;
  for (const char* line :
       {"flights planned/demanded", "  SFO ", "  SJC ", "  LVK ", "  SCZ ", "  MRY "})
    EXPECT_NE(plan.output.find(line), std::string::npos) << line << "\n" << plan.output;
  // Santa Cruz, the small site, uses all of its 3 chargers and 6 pads at some step (its line in
  // the vertiport table, which comes before the flights table).
  const auto scz = plan.output.find("\n  SCZ ");
  ASSERT_NE(scz, std::string::npos) << plan.output;
  const std::string scz_line = plan.output.substr(scz, plan.output.find('\n', scz + 1) - scz);
  EXPECT_NE(scz_line.find(" 3/3 "), std::string::npos) << scz_line;
  EXPECT_NE(scz_line.find(" 6/6 "), std::string::npos) << scz_line;
  const std::string summary = read_file(fs::path(plan_dir) / "plan_summary.json");
  std::size_t pairs = 0;
  for (auto at = summary.find("\"from\": "); at != std::string::npos;
       at = summary.find("\"from\": ", at + 1))
    ++pairs;
  EXPECT_EQ(pairs, 20u) << summary;

  const Result run = vertisim("run " + scenario + kOptimized + " --set planning.plan=" + plan_dir +
                              " --no-outputs");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_EQ(summary_value(run.output, "fleet.size"), 36.0) << run.output;
  EXPECT_GT(summary_value(run.output, "passengers.delivered"), 800.0) << run.output;
  EXPECT_EQ(summary_value(run.output, "passengers.unserved"), 0.0) << run.output;
  EXPECT_EQ(summary_value(run.output, "passengers.waiting_at_end"), 0.0) << run.output;
  EXPECT_EQ(summary_value(run.output, "plan.flights.flown"),
            summary_value(run.output, "plan.flights.planned"))
      << run.output;
  plan_replay::expect_exact_replay(VERTISIM_CLI, scenario, "", plan_dir, 36);
}

TEST(Cli, AStalePlanIsRefusedWithTheFirstDifference) {
  const TempFolder folder("stale-plan");
  const std::string plan_dir = (folder.path() / "plan").string();
  ASSERT_EQ(vertisim("plan " + kDefaultScenario + kCoarsePlan + " -o " + plan_dir).exit_code, 0);
  // Another seed: another day of passengers, so another flight demand.
  const Result r = vertisim("run " + kDefaultScenario + kCoarsePlan + kOptimized +
                            " --seed 99 --set planning.plan=" + plan_dir + " --no-outputs");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("planning.plan: the plan in"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("was made for other planning inputs: flight demand"), std::string::npos)
      << r.output;
  const Result missing = vertisim("run " + kDefaultScenario + kOptimized + " --set planning.plan=" +
                                  (folder.path() / "nowhere").string() + " --no-outputs");
  EXPECT_EQ(missing.exit_code, 2) << missing.output;
  EXPECT_NE(missing.output.find("no plan.json in"), std::string::npos) << missing.output;
}

TEST(Cli, CompareTabulatesHeuristicAndOptimizedSideBySide) {
  const TempFolder folder("compare");
  const fs::path csv = folder.path() / "table.csv";
  const Result r = vertisim("compare " + kDefaultScenario + kCoarsePlan + " -o " + csv.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const char* row : {"on_demand", "optimized", "fleet", "empty (repositioning) flights",
                          "flight energy", "wait mean", "spill (unserved)", "delay vs plan p95"})
    EXPECT_NE(r.output.find(row), std::string::npos) << row << "\n" << r.output;
  const std::string table = read_file(csv);
  EXPECT_EQ(table.rfind("metric,unit,on_demand,optimized\n", 0), 0u) << table;
  EXPECT_NE(table.find("\nfleet.size,1,32,"), std::string::npos) << table;
  EXPECT_NE(table.find("\npassengers.unserved,1,0,0\n"), std::string::npos) << table;
  // The heuristic has no plan: its adherence cells are empty.
  EXPECT_NE(table.find("\nplan.flights.planned,1,,"), std::string::npos) << table;
  // Both ran: the status row says so.
  EXPECT_NE(table.find("\nstatus,,ok,ok\n"), std::string::npos) << table;
  EXPECT_EQ(r.output.find("  status "), std::string::npos) << r.output;
}

// The policy's own metrics() beyond the fixed rows get a row each, named by the metric, after
// the fixed rows in the order the policy reports them; blank (CSV) or '-' (table) for a variant
// whose policy does not report them.
TEST(Cli, CompareListsEveryMetricThePoliciesReport) {
  const TempFolder folder("compare-metrics");
  const fs::path csv = folder.path() / "table.csv";
  const Result r = vertisim("compare " + kDefaultScenario + kCoarsePlan + " -o " + csv.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string table = read_file(csv);
  std::size_t last = table.find("\nsimulation.wall_s,s,");
  ASSERT_NE(last, std::string::npos) << table;
  // dispatch.optimized's metrics() in its own order (plugins/dispatch/optimized/optimized.cpp).
  for (const char* row :
       {"\nplan.fleet,1,,", "\nplan.flights.flown,1,,", "\nplan.flights.after_horizon,1,,",
        "\nplan.late_flights,1,,", "\nplan.charges.planned,1,,", "\nplan.charges.started,1,,",
        "\nplan.rejected_commands,1,,0\n", "\nplan.tasks_without_rotation,1,,"}) {
    const std::size_t at = table.find(row);
    ASSERT_NE(at, std::string::npos) << row << "\n" << table;
    EXPECT_GT(at, last) << row << "\n" << table;
    last = at;
  }
  // One row per metric: the fixed rows it already has are not repeated.
  EXPECT_EQ(table.find("plan.flights.planned"), table.rfind("plan.flights.planned")) << table;
  for (const char* row :
       {"  plan.late_flights ", "  plan.charges.planned ", "  plan.rejected_commands "})
    EXPECT_NE(r.output.find(row), std::string::npos) << row << "\n" << r.output;
  const auto line = r.output.find("  plan.fleet ");
  ASSERT_NE(line, std::string::npos) << r.output;
  const std::string fleet_row = r.output.substr(line, r.output.find('\n', line) - line);
  EXPECT_NE(fleet_row.find(" - "), std::string::npos) << fleet_row;  // on_demand: none
}

// A variant that swaps the dispatch plugin without setting its params flies the new plugin with
// its defaults: the base scenario's dispatch.on_demand params (max_wait, charge_to, ...) are not
// handed to dispatch.optimized, which would refuse them.
TEST(Cli, CompareResetsTheParamsOfAPluginAVariantSwaps) {
  const TempFolder folder("compare-swap");
  const fs::path csv = folder.path() / "table.csv";
  const Result r = vertisim("compare " + kDefaultScenario + kCoarsePlan +
                            " --variant 'heuristic: fleet.size=32'"
                            " --variant 'plan: plugins.dispatch.plugin=dispatch.optimized'"
                            " -o " +
                            csv.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("plugins.dispatch.params start from its defaults"), std::string::npos)
      << r.output;
  const std::string table = read_file(csv);
  EXPECT_EQ(table.rfind("metric,unit,heuristic,plan\nstatus,,ok,ok\n", 0), 0u) << table;
  EXPECT_NE(table.find("\nplan.flights.pending_at_end,1,,0\n"), std::string::npos) << table;
  EXPECT_NE(table.find("\npassengers.unserved,1,0,0\n"), std::string::npos) << table;

  // Params the variant sets itself apply on top of the new plugin's defaults: an on_demand key
  // is then refused by dispatch.optimized, located in that variant's override.
  const Result own = vertisim("compare " + kDefaultScenario +
                              " --variant 'plan: plugins.dispatch.plugin=dispatch.optimized;"
                              " plugins.dispatch.params.max_wait=5 min'");
  EXPECT_EQ(own.exit_code, 2) << own.output;
  EXPECT_NE(own.output.find("variant 'plan', override 'plugins.dispatch.params.max_wait=5 "
                            "min':1:25: plugins.dispatch.params.max_wait: unknown key 'max_wait'"),
            std::string::npos)
      << own.output;
}

// One variant's run fails (its plan folder has no plan.json): the other still runs and is
// tabulated, the failed column says so with the reason, in the table and the CSV, and the
// command exits 1.
TEST(Cli, CompareRunsTheOtherVariantsWhenOneFails) {
  const TempFolder folder("compare-failed");
  const fs::path csv = folder.path() / "table.csv";
  const std::string nowhere = (folder.path() / "nowhere").string();
  const Result r = vertisim("compare " + kDefaultScenario + kCoarsePlan +
                            " --variant 'broken: plugins.dispatch.plugin=dispatch.optimized;"
                            " planning.plan=" +
                            nowhere + "' --variant 'heuristic: fleet.size=32' -o " + csv.string());
  EXPECT_EQ(r.exit_code, 1) << r.output;
  const std::string reason = "variant 'broken', override 'planning.plan=" + nowhere +
                             "':1:15: planning.plan: no plan.json in '" + nowhere + "'";
  const auto status = r.output.find("\n  status ");
  ASSERT_NE(status, std::string::npos) << r.output;
  const std::string status_row = r.output.substr(status, r.output.find('\n', status + 1) - status);
  EXPECT_NE(status_row.find(" failed "), std::string::npos) << status_row;
  EXPECT_NE(status_row.find(" ok"), std::string::npos) << status_row;
  EXPECT_NE(r.output.find("\n  broken failed: " + reason), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("vertisim: error: 1 of 2 variants failed: broken"), std::string::npos)
      << r.output;
  const std::string table = read_file(csv);
  EXPECT_EQ(table.rfind("metric,unit,broken,heuristic\nstatus,,\"failed: " + reason, 0), 0u)
      << table;
  EXPECT_NE(table.find("\",ok\n"), std::string::npos) << table;
  EXPECT_NE(table.find("\nfleet.size,1,,32\n"), std::string::npos) << table;
  EXPECT_NE(table.find("\npassengers.unserved,1,,0\n"), std::string::npos) << table;
}

TEST(Cli, CompareHelpStatesTheParamsRuleOfASwappedPlugin) {
  const Result r = vertisim("compare --help");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  std::string text = r.output;  // CLI11 may wrap the footer: compare without line breaks
  for (auto& c : text)
    if (c == '\n') c = ' ';
  EXPECT_NE(text.find("When a variant swaps the plugin of a slot"), std::string::npos) << r.output;
  EXPECT_NE(text.find("does not set that slot's params itself, the params are reset to the new "
                      "plugin's defaults"),
            std::string::npos)
      << r.output;
}

TEST(Cli, CompareRejectsAMalformedVariant) {
  const Result r = vertisim("compare " + kDefaultScenario + " --variant 'no assignment here'");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("--variant"), std::string::npos) << r.output;
  const Result bad_key = vertisim("compare " + kDefaultScenario +
                                  " --variant 'a: plugins.dispatch.plugn=x' --variant 'b: seed=3'");
  EXPECT_EQ(bad_key.exit_code, 2) << bad_key.output;
  EXPECT_NE(bad_key.output.find("plugn"), std::string::npos) << bad_key.output;
}

// An error in a variant's override names the variant and the assignment, with the column in it;
// one elsewhere (in the scenario file) that the variant causes names the variant in its hint.
TEST(Cli, CompareNamesTheVariantInItsErrors) {
  const Result key = vertisim("compare " + kDefaultScenario +
                              " --variant 'a: plugins.dispatch.plugn=x' --variant 'b: seed=3'");
  EXPECT_EQ(key.exit_code, 2) << key.output;
  EXPECT_NE(
      key.output.find("vertisim: error: variant 'a', override 'plugins.dispatch.plugn=x':1:18:"
                      " plugins.dispatch.plugn: unknown key 'plugn'; did you mean 'plugin'?"),
      std::string::npos)
      << key.output;
  const Result value =
      vertisim("compare " + kDefaultScenario + " --variant 'b: seed=3; fleet.size=many'");
  EXPECT_EQ(value.exit_code, 2) << value.output;
  EXPECT_NE(value.output.find("variant 'b', override 'fleet.size=many':1:12: fleet.size: expected "
                              "an integer, found 'many'"),
            std::string::npos)
      << value.output;
  const Result syntax =
      vertisim("compare " + kDefaultScenario + " --variant 'c: fleet.placement={A: 3'");
  EXPECT_EQ(syntax.exit_code, 2) << syntax.output;
  EXPECT_NE(syntax.output.find("variant 'c', override 'fleet.placement={A: 3':1:17: "
                               "fleet.placement: invalid YAML"),
            std::string::npos)
      << syntax.output;
  const Result elsewhere =
      vertisim("compare " + kDefaultScenario + " --variant 'd: fleet.size=40'");
  EXPECT_EQ(elsewhere.exit_code, 2) << elsewhere.output;
  EXPECT_NE(elsewhere.output.find("monterey.yaml:"), std::string::npos) << elsewhere.output;
  EXPECT_NE(elsewhere.output.find("fleet.size is 40"), std::string::npos) << elsewhere.output;
  EXPECT_NE(elsewhere.output.find("; in variant 'd'"), std::string::npos) << elsewhere.output;
  // A plain --set keeps its label.
  const Result set = vertisim("validate " + kDefaultScenario + " --set fleet.size=many");
  EXPECT_NE(set.output.find("--set:1:12: fleet.size: expected an integer"), std::string::npos)
      << set.output;
}

// A plugin's log lines carry its instance name; the host's lines stay untagged.
TEST(Cli, PluginLogLinesAreTaggedWithTheInstance) {
  // All aircraft at A: dispatch.on_demand repositions one to B for B's first passengers, and
  // logs it at debug.
  const Result r = vertisim("run " + kDefaultScenario +
                            " --no-outputs --log-level debug --set fleet.size=4"
                            " --set 'fleet.placement={A: 4, B: 0}'");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("\n[debug] [plugins.dispatch] reposition aircraft "), std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("[debug] loaded plugin library "), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("[vertisim]"), std::string::npos) << r.output;
}

// ---- compare --replications: means, confidence intervals and paired differences over seeds.

// Two on_demand variants (a run takes a few milliseconds): trips leave after 5 or 10 minutes.
const std::string kWaitVariants =
    " --variant 'w5: plugins.dispatch.params.max_wait=5 min'"
    " --variant 'w10: plugins.dispatch.params.max_wait=10 min'";

// The fields of the CSV line that starts with `prefix` ("flights.flown,1,w5,"), or none.
std::vector<std::string> csv_line(const std::string& table, const std::string& prefix) {
  const auto at = table.find("\n" + prefix);
  if (at == std::string::npos) return {};
  const std::string line = table.substr(at + 1, table.find('\n', at + 1) - at - 1);
  std::vector<std::string> fields;
  std::size_t p = 0;
  while (true) {
    const auto q = line.find(',', p);
    fields.push_back(line.substr(p, q == std::string::npos ? std::string::npos : q - p));
    if (q == std::string::npos) return fields;
    p = q + 1;
  }
}

// With --replications 3 each variant runs on the seeds s, s+1, s+2: the tidy CSV has n = 3,
// the means of the three single-seed compares run with --seed s, s+1 and s+2, the interval
// mean ± t(0.975, 2) · sd / √3 (t = 4.302653), and the paired difference w10 − w5 is the mean of
// the per-seed differences; the table shows mean ± half width and a block of differences.
TEST(Cli, CompareWithReplicationsGivesMeansAndPairedDifferencesOverTheSeeds) {
  const TempFolder folder("compare-replications");
  const fs::path csv = folder.path() / "table.csv";
  const Result r = vertisim("compare " + kDefaultScenario + kWaitVariants +
                            " --replications 3 --seed 7 -o " + csv.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const char* text :
       {"seeds 7..9 (3 replications", "  n (ok runs) ", "difference vs w5", "  flights ", " ± "})
    EXPECT_NE(r.output.find(text), std::string::npos) << text << "\n" << r.output;
  const std::string table = read_file(csv);
  EXPECT_EQ(table.rfind("metric,unit,variant,n,mean,sd,ci_low,ci_high,diff_mean,diff_low,"
                        "diff_high,diff_excludes_zero\n",
                        0),
            0u)
      << table;

  // The same variants, one seed at a time.
  std::map<std::string, std::vector<std::vector<double>>> single;  // metric -> seed -> {w5, w10}
  const char* metrics[] = {"flights.flown", "passengers.wait_s.mean", "energy.flight_kwh",
                           "aircraft.utilization"};
  for (int seed = 7; seed <= 9; ++seed) {
    const fs::path one = folder.path() / ("seed-" + std::to_string(seed) + ".csv");
    const Result s = vertisim("compare " + kDefaultScenario + kWaitVariants + " --seed " +
                              std::to_string(seed) + " -o " + one.string());
    ASSERT_EQ(s.exit_code, 0) << s.output;
    const std::string t = read_file(one);
    ASSERT_EQ(t.rfind("metric,unit,w5,w10\n", 0), 0u) << t;
    for (const char* m : metrics) {
      const auto f = csv_line(t, std::string(m) + ",");
      ASSERT_EQ(f.size(), 4u) << m << "\n" << t;
      single[m].push_back({std::stod(f[2]), std::stod(f[3])});
    }
  }
  const double t975_2 = 4.302652729911275;
  for (const char* m : metrics) {
    double diff = 0.0;
    for (std::size_t v = 0; v < 2; ++v) {
      const std::string name = v == 0 ? "w5" : "w10";
      const auto row = csv_line(table, std::string(m) + ",");
      const auto fields = csv_line(table, std::string(m) + "," + row[1] + "," + name + ",");
      ASSERT_EQ(fields.size(), 12u) << m << ' ' << name << "\n" << table;
      EXPECT_EQ(fields[3], "3") << m << ' ' << name;
      double mean = 0.0;
      for (const auto& s : single[m]) mean += s[v] / 3.0;
      double squares = 0.0;
      for (const auto& s : single[m]) squares += (s[v] - mean) * (s[v] - mean);
      const double sd = std::sqrt(squares / 2.0);
      const double tolerance = 1e-9 * std::max(1.0, std::abs(mean));
      EXPECT_NEAR(std::stod(fields[4]), mean, tolerance) << m << ' ' << name;
      EXPECT_NEAR(std::stod(fields[5]), sd, 1e-9 * std::max(1.0, sd)) << m << ' ' << name;
      if (sd > 0) {
        EXPECT_NEAR(std::stod(fields[6]), mean - t975_2 * sd / std::sqrt(3.0), tolerance) << m;
        EXPECT_NEAR(std::stod(fields[7]), mean + t975_2 * sd / std::sqrt(3.0), tolerance) << m;
      }
      if (v == 0) {
        // The baseline: no difference to itself.
        EXPECT_EQ(fields[8] + fields[9] + fields[10] + fields[11], "") << m;
        continue;
      }
      for (const auto& s : single[m]) diff += (s[1] - s[0]) / 3.0;
      EXPECT_NEAR(std::stod(fields[8]), diff, 1e-9 * std::max(1.0, std::abs(diff))) << m;
      EXPECT_LE(std::stod(fields[9]), diff) << m;
      EXPECT_GE(std::stod(fields[10]), diff) << m;
      EXPECT_TRUE(fields[11] == "0" || fields[11] == "1") << m;
    }
  }
}

// --replications 1 (the default) is the single-seed compare; a --baseline that names no variant
// is bad input, stopped before any run.
TEST(Cli, CompareReplicationsOptionsAreChecked) {
  const TempFolder folder("compare-replications-options");
  const fs::path one = folder.path() / "one.csv", plain = folder.path() / "plain.csv";
  ASSERT_EQ(vertisim("compare " + kDefaultScenario + kWaitVariants + " --replications 1 -o " +
                     one.string())
                .exit_code,
            0);
  ASSERT_EQ(
      vertisim("compare " + kDefaultScenario + kWaitVariants + " -o " + plain.string()).exit_code,
      0);
  const std::string a = read_file(one), b = read_file(plain);
  EXPECT_EQ(a.rfind("metric,unit,w5,w10\nstatus,,ok,ok\n", 0), 0u) << a;
  EXPECT_EQ(csv_line(a, "flights.flown,"), csv_line(b, "flights.flown,"));

  const Result bad =
      vertisim("compare " + kDefaultScenario + kWaitVariants +
               " --replications 3 --baseline w7 -o " + (folder.path() / "bad.csv").string());
  EXPECT_EQ(bad.exit_code, 2) << bad.output;
  EXPECT_NE(bad.output.find("--baseline"), std::string::npos) << bad.output;
  EXPECT_NE(bad.output.find("no variant is named 'w7'"), std::string::npos) << bad.output;
  EXPECT_FALSE(fs::exists(folder.path() / "bad.csv"));
  const Result zero = vertisim("compare " + kDefaultScenario + " --replications 0");
  EXPECT_EQ(zero.exit_code, 2) << zero.output;
}

// A variant whose runs fail: each failed run counts against its n, the status row says how many
// of the replications failed, its statistics are those of its ok runs (none here), the others
// are tabulated with their differences against the baseline (--baseline), and compare exits 1.
TEST(Cli, CompareWithReplicationsCountsTheFailedRunsOfAVariant) {
  const TempFolder folder("compare-replications-failed");
  const fs::path csv = folder.path() / "table.csv";
  const std::string nowhere = (folder.path() / "nowhere").string();
  const Result r = vertisim("compare " + kDefaultScenario +
                            " --variant 'broken: plugins.dispatch.plugin=dispatch.optimized;"
                            " planning.plan=" +
                            nowhere + "'" + kWaitVariants + " --replications 2 --baseline w5 -o " +
                            csv.string());
  EXPECT_EQ(r.exit_code, 1) << r.output;
  const auto status = r.output.find("\n  status ");
  ASSERT_NE(status, std::string::npos) << r.output;
  const std::string status_row = r.output.substr(status, r.output.find('\n', status + 1) - status);
  EXPECT_NE(status_row.find(" 2 of 2 failed "), std::string::npos) << status_row;
  EXPECT_NE(status_row.find(" ok "), std::string::npos) << status_row;
  EXPECT_NE(r.output.find("difference vs w5"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("\n  broken seed 2015 failed: "), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("vertisim: error: 2 of 6 runs failed: broken (2)"), std::string::npos)
      << r.output;
  const std::string table = read_file(csv);
  const auto broken = csv_line(table, "flights.flown,1,broken,");
  ASSERT_EQ(broken.size(), 12u) << table;
  EXPECT_EQ(broken[3], "0") << table;
  EXPECT_EQ(broken[4], "") << table;
  const auto w10 = csv_line(table, "flights.flown,1,w10,");
  ASSERT_EQ(w10.size(), 12u) << table;
  EXPECT_EQ(w10[3], "2") << table;
  EXPECT_NE(w10[8], "") << table;  // paired against w5
  const auto w5 = csv_line(table, "flights.flown,1,w5,");
  ASSERT_EQ(w5.size(), 12u) << table;
  EXPECT_EQ(w5[8], "") << table;  // the baseline
}

// --strict turns what a run only counts into a failure: the optimized dispatch on a coarse
// 10-min grid lands one aircraft below its reserve SoC (aircraft.reserve_violations = 1).
TEST(Cli, StrictFailsARunWithAReserveViolationAndPublishesNothing) {
  const TempFolder folder("strict");
  const std::string coarse = kDefaultScenario +
                             " --set plugins.dispatch.plugin=dispatch.optimized"
                             " --set 'plugins.dispatch.params={}' --set planning.soc_levels=8"
                             " --set 'planning.step=10 min'";
  const Result counted = vertisim("run " + coarse + " --no-outputs");
  ASSERT_EQ(counted.exit_code, 0) << counted.output;
  EXPECT_TRUE(std::regex_search(counted.output, std::regex(R"(aircraft.reserve_violations\s+1\s)")))
      << counted.output;
  const fs::path out = folder.path() / "out";
  const Result strict = vertisim("run " + coarse + " --strict -o " + out.string());
  EXPECT_EQ(strict.exit_code, 1) << strict.output;
  EXPECT_NE(strict.output.find("vertisim: error: --strict: the run is not clean: 1 landings were "
                               "below the reserve SoC"),
            std::string::npos)
      << strict.output;
  EXPECT_FALSE(fs::exists(out / "summary.json")) << "a failed run publishes no outputs";
  // A clean run passes --strict.
  EXPECT_EQ(vertisim("run " + kDefaultScenario + " --strict --no-outputs").exit_code, 0);
}
