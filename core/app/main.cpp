// vertisim: the command line of VertiSim++.
//
// Exit codes: 0 success, 1 the run failed (a plugin error, a failed audit, an output that could
// not be written), 2 bad input (the command line or the scenario).

#include <spdlog/pattern_formatter.h>
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include <CLI/CLI.hpp>
#include <cstdio>
#include <iostream>
#include <string_view>

#include "app/commands.hpp"
#include "plugin/plugin_activity.hpp"
#include "vertisim/sdk/params.hpp"

namespace {

constexpr std::string_view kHostLogger = "vertisim";

// The %* of the log pattern: "[plugins.dispatch] " on a line a plugin logs (each plugin instance
// logs through a logger named after its instance, plugin::make_plugin_logger, which shares the
// host's sinks and so this formatter); nothing on the host's own lines.
class InstanceTag final : public spdlog::custom_flag_formatter {
 public:
  void format(const spdlog::details::log_msg& msg, const std::tm&,
              spdlog::memory_buf_t& dest) override {
    const std::string_view name(msg.logger_name.data(), msg.logger_name.size());
    if (name.empty() || name == kHostLogger) return;
    dest.push_back('[');
    dest.append(name.data(), name.data() + name.size());
    dest.push_back(']');
    dest.push_back(' ');
  }
  std::unique_ptr<spdlog::custom_flag_formatter> clone() const override {
    return std::make_unique<InstanceTag>();
  }
};

int fail(int code, const std::string& message) {
  std::fflush(stdout);
  std::fprintf(stderr, "vertisim: error: %s\n", message.c_str());
  return code;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace vertisim::app;
  // A plugin that crashes the process or calls exit() is named on the way out.
  vertisim::plugin::install_fatal_reports();
  CLI::App cli{"VertiSim++: simulation-optimization of eVTOL vertiport networks under wind"};
  cli.require_subcommand(1);
  cli.fallthrough();  // global options may follow the subcommand too
  cli.set_version_flag("--version", std::string("vertisim ") + VERTISIM_VERSION);

  GlobalOptions global;
  cli.add_option("--log-level", global.log_level, "trace, debug, info, warn, error or off")
      ->check(CLI::IsMember({"trace", "debug", "info", "warn", "error", "off"}))
      ->capture_default_str();
  cli.add_option("--plugin-path", global.plugin_paths,
                 "Folder to search for plugin libraries first (repeatable)");

  ScenarioOptions scenario;
  auto add_scenario_options = [&](CLI::App* sub) {
    sub->add_option("scenario", scenario.file, "Scenario YAML file")->required();
    sub->add_option("--set", scenario.overrides,
                    "Override a scenario value: key.path=value (repeatable)");
    sub->add_option("--seed", scenario.seed, "Override the scenario's seed");
  };

  CLI::App* run = cli.add_subcommand("run", "Simulate a scenario and write its outputs");
  add_scenario_options(run);
  RunCommandOptions run_options;
  run->add_option("-o,--output", run_options.output_dir,
                  "Output folder (default: the scenario's outputs.dir)");
  run->add_flag("--no-outputs", run_options.no_outputs, "Simulate without writing any output");
  run->add_flag("--strict", run_options.strict,
                "Fail the run when a dispatch command is rejected or an aircraft lands below its "
                "reserve SoC (otherwise only counted in the metrics)");
  run->add_option("--result", run_options.result,
                  "Also write the metrics here, one a line: name TAB value TAB unit (what "
                  "`vertisim sweep` reads back from each run)");

  CLI::App* validate = cli.add_subcommand(
      "validate", "Check a scenario and its plugins' parameters without running it");
  add_scenario_options(validate);

  CLI::App* plugins = cli.add_subcommand(
      "plugins", "List the plugins found, and every library refused with the reason");
  std::string plugins_scenario;
  plugins->add_option("--scenario", plugins_scenario,
                      "Also search the plugins.path of this scenario");
  std::string describe_name;
  bool describe_markdown = false;
  plugins->add_option("--describe", describe_name,
                      "Print this plugin's kind, version, library and declared parameters");
  plugins->add_flag("--markdown", describe_markdown,
                    "With --describe: print only the parameter table, as Markdown");

  CLI::App* fly =
      cli.add_subcommand("fly", "Fly one flight of a scenario's route and print it phase by phase");
  add_scenario_options(fly);
  FlyOptions fly_options;
  fly->add_option("--from", fly_options.from, "Origin vertiport id (default: the first)");
  fly->add_option("--to", fly_options.to, "Destination vertiport id (default: the second)");
  fly->add_option("--depart", fly_options.depart,
                  "Departure: seconds since the scenario start or a UTC time")
      ->capture_default_str();
  fly->add_option("--passengers", fly_options.passengers, "Passengers on board")
      ->capture_default_str();
  fly->add_option("--soc", fly_options.initial_soc, "State of charge at take-off, 0..1")
      ->capture_default_str();
  fly->add_option("--format", fly_options.format, "table, csv or json")
      ->check(CLI::IsMember({"table", "csv", "json"}))
      ->capture_default_str();
  fly->add_option("--trajectory", fly_options.trajectory_file,
                  "Also write the trajectory (time, lat, lon, alt, SoC) as CSV");

  CLI::App* table = cli.add_subcommand(
      "flight-table",
      "Duration and energy of every route and direction for every departure of a period");
  add_scenario_options(table);
  FlightTableOptions table_options;
  table->add_option("--period", table_options.period,
                    "<start>/<end> (UTC times or seconds), default the horizon");
  table->add_option("--step", table_options.step_h, "Hours between departures")
      ->capture_default_str();
  table->add_option("--threads", table_options.threads, "Worker threads (0: every core)")
      ->capture_default_str();
  table->add_option("--passengers", table_options.passengers, "Passengers on board")
      ->capture_default_str();
  table->add_option("-o,--output", table_options.output,
                    "CSV file to write ('-' or nothing: standard output)");

  PlanOptions plan_options;
  auto add_plan_options = [&](CLI::App* sub) {
    add_scenario_options(sub);
    sub->add_option("--step", plan_options.step_min,
                    "Minutes per time step (default: planning.step, 5 min)");
    sub->add_option("--levels", plan_options.soc_levels,
                    "SoC levels above the reserve (default: planning.soc_levels, 32)");
    sub->add_option("--max-wait", plan_options.max_wait_min,
                    "Minutes the first passenger waits before a flight forms (default: "
                    "planning.max_wait, 5 min)");
  };
  CLI::App* plan_inputs = cli.add_subcommand(
      "plan-inputs", "Write the optimizer's inputs (f, tau, kappa, gamma) as JSON");
  add_plan_options(plan_inputs);
  plan_inputs->add_option("-o,--output", plan_options.output,
                          "JSON file ('-' or nothing: standard output)");
  CLI::App* plan = cli.add_subcommand(
      "plan", "Solve the fleet-size and charging MILP: fleet, flight and charge schedules");
  add_plan_options(plan);
  plan->add_option("-o,--output", plan_options.output,
                   "Output folder (default: <outputs.dir>/plan)");
  plan->add_option("--inputs", plan_options.inputs,
                   "Solve these planning inputs (JSON of plan-inputs, maybe hand-edited) instead "
                   "of the scenario's own");

  CLI::App* compare = cli.add_subcommand(
      "compare", "Run a scenario under several variants and print them side by side");
  add_scenario_options(compare);
  CompareOptions compare_options;
  std::vector<std::string> variant_texts;
  compare->add_option("--variant", variant_texts,
                      "NAME: key.path=value; key.path=value (repeatable; default: on_demand vs "
                      "optimized dispatch)");
  compare->add_option("-o,--output", compare_options.output,
                      "CSV file of the table (default: <outputs.dir>/compare.csv)");
  compare->add_flag("--variant-outputs", compare_options.variant_outputs,
                    "Also write each variant's outputs to <outputs.dir>/compare/<variant>/");
  compare
      ->add_option("--replications", compare_options.replications,
                   "Run each variant with R seeds, seed .. seed+R-1, the same for every variant; "
                   "the table shows mean ± 95 % CI and paired differences against the baseline")
      ->check(CLI::Range(std::size_t{1}, std::size_t{100000}))
      ->capture_default_str();
  compare->add_option("--baseline", compare_options.baseline,
                      "With --replications: the variant the others are paired against (default: "
                      "the first)");
  compare->footer(
      "Each variant is the scenario with --set, then the variant's assignments, in order. When a "
      "variant swaps the plugin of a slot (plugins.dispatch.plugin=dispatch.optimized) and does "
      "not set that slot's params itself, the params are reset to the new plugin's defaults "
      "(params keys the variant does set apply on top of them). Bad input in any variant stops "
      "compare before the first run (exit 2); a variant whose run fails is marked failed, with its "
      "reason, in the table and the CSV, the others still run, and compare exits 1. With "
      "--replications R every variant runs on the same R seeds (common random numbers): the "
      "table shows mean ± 95 % CI over each variant's ok runs and the paired differences "
      "against --baseline (* where the interval excludes zero), the CSV one row per metric and "
      "variant.");

  CLI::App* sweep = cli.add_subcommand(
      "sweep",
      "Variants x grid x replications of a scenario: one process per run, a results "
      "database, statistics and a report; locally or on Slurm");
  SweepOptions sweep_options;
  sweep->add_option("sweep", sweep_options.file, "Sweep YAML file (docs/sweep.md)")->required();
  sweep->add_option("--set", sweep_options.overrides,
                    "Override a sweep value: key.path=value (repeatable)");
  sweep->add_flag("--dry-run", sweep_options.dry_run, "List the runs with their ids and stop");
  sweep->add_flag("--report", sweep_options.report,
                  "Write <output>/report/ (statistics, differences, figures, report.html) from "
                  "the database and stop");
  sweep->add_flag("--no-figures", sweep_options.no_figures, "With --report: no figures");
  sweep->add_flag("--collect", sweep_options.collect,
                  "Merge the shard databases of a Slurm sweep into sweep.sqlite and stop");
  sweep->add_option("--backend", sweep_options.backend, "local or slurm")
      ->check(CLI::IsMember({"local", "slurm"}))
      ->capture_default_str();
  sweep->add_option("--jobs", sweep_options.jobs,
                    "Runs at a time (default: the sweep's jobs, else every core)");
  sweep->add_option("--shard", sweep_options.shard,
                    "K/N: run only shard K of N (what each Slurm array task runs)");
  sweep->add_option("--shards", sweep_options.shards,
                    "slurm: array tasks (default: the sweep's slurm.shards)");
  sweep->add_flag("--wait", sweep_options.wait,
                  "slurm: follow the job array until it ends, then collect");
  sweep->add_option("--run-time-limit", sweep_options.run_time_limit_s,
                    "Seconds a run may take before it is killed and recorded failed (0: none)");

  CLI::App* study =
      cli.add_subcommand("study",
                         "The wind-resilience study: flight tables, day clusters, a fleet plan per "
                         "(distance, cluster), validation runs, database, figures and report");
  StudyOptions study_options;
  study->add_option("study", study_options.file, "Study YAML file")->required();
  study->add_option("--set", study_options.overrides,
                    "Override a study value: key.path=value (repeatable)");
  study->add_flag("--figures-only", study_options.figures_only,
                  "Redraw the figures and the report of the study folder and stop");
  study->add_flag("--no-figures", study_options.no_figures, "Do not draw the figures");

  CLI::App* new_plugin = cli.add_subcommand(
      "new-plugin", "Create an out-of-tree plugin project: source, unit test, CMake, scenario");
  NewPluginOptions new_plugin_options;
  new_plugin
      ->add_option("kind", new_plugin_options.kind,
                   "wind, aircraft, charger, demand, dispatch, output or planner")
      ->required();
  new_plugin->add_option("name", new_plugin_options.name, "<kind>.<model>, e.g. dispatch.my_policy")
      ->required();
  new_plugin->add_option("dir", new_plugin_options.dir,
                         "Project folder, new or empty (default: ./<model>)");
  new_plugin->footer(
      "The project builds against an installed VertiSim++ (cmake -DCMAKE_PREFIX_PATH=<prefix>) "
      "and its unit test uses the SDK test kit, vertisim/sdk/testing.hpp. A folder that is not "
      "empty is refused (exit 2).");

  try {
    cli.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return cli.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return cli.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return cli.exit(e);
  } catch (const CLI::ParseError& e) {
    return fail(2, std::string(e.what()) + " (see vertisim --help)");
  }

  // "[info] message" from the host, "[debug] [plugins.dispatch] message" from a plugin.
  auto logger = spdlog::stderr_color_mt(std::string(kHostLogger));
  auto formatter = std::make_unique<spdlog::pattern_formatter>();
  formatter->add_flag<InstanceTag>('*').set_pattern("[%l] %*%v");
  logger->set_formatter(std::move(formatter));
  spdlog::set_default_logger(logger);
  spdlog::set_level(spdlog::level::from_str(global.log_level));

  try {
    if (*run) return run_command(global, scenario, run_options);
    if (*validate) return validate_command(global, scenario);
    if (*plugins) {
      if (!describe_name.empty())
        return describe_plugin_command(global, plugins_scenario, describe_name, describe_markdown);
      if (describe_markdown) return fail(2, "plugins: --markdown needs --describe NAME");
      return plugins_command(global, plugins_scenario);
    }
    if (*fly) return fly_command(global, scenario, fly_options);
    if (*table) return flight_table_command(global, scenario, table_options);
    if (*plan_inputs) return plan_inputs_command(global, scenario, plan_options);
    if (*plan) return plan_command(global, scenario, plan_options);
    if (*study) return study_command(global, study_options);
    if (*sweep) return sweep_command(global, sweep_options);
    if (*new_plugin) return new_plugin_command(new_plugin_options);
    if (*compare) {
      for (const auto& text : variant_texts)
        compare_options.variants.push_back(parse_variant(text));
      return compare_command(global, scenario, compare_options);
    }
  } catch (const vertisim::sdk::ParamError& e) {
    return fail(2, e.what());
  } catch (const std::exception& e) {
    return fail(1, e.what());
  }
  return 0;
}
