// `vertisim study`: the wind-resilience study (docs/study.md) — flight tables over the wind
// period, day clustering, one fleet plan per (distance, cluster) in planner processes, the plans
// flown on real days, and the database, CSV tables, figures and report of the study folder.
#include <spdlog/spdlog.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <mutex>
#include <optional>
#include <random>
#include <set>
#include <sstream>
#include <thread>

#include "app/commands.hpp"
#include "app/host_files.hpp"
#include "app/output_folder.hpp"
#include "app/process_pool.hpp"
#include "app/progress.hpp"
#include "app/scenario_run.hpp"
#include "config/content_hash.hpp"
#include "config/yaml_tree.hpp"
#include "flight/flight_table.hpp"
#include "geo/great_circle.hpp"
#include "planning/plan_file.hpp"
#include "plugin/search_path.hpp"
#include "study/day_clustering.hpp"
#include "study/flight_days.hpp"
#include "study/resilience.hpp"
#include "study/study_database.hpp"
#include "study/study_spec.hpp"
#include "study/study_wind.hpp"
#include "vertisim/sdk/atomic_file.hpp"
#include "vertisim/sdk/json_text.hpp"
#include "vertisim/sdk/utc_time.hpp"

namespace vertisim::app {
namespace {

namespace fs = std::filesystem;
using study::Cell;
using study::Column;
using study::opt;
using study::opt_int;
using study::StudySpec;
using study::StudyTable;

constexpr double kMile = 1609.344;
constexpr double kKwh = 3.6e6;
constexpr double kDay = 86400.0;

// Ctrl-C outside the planner pool (which handles it itself): the flag is checked between units
// of work. A signal handler can only reach a static.
std::atomic<bool> g_interrupted{false};
extern "C" void on_interrupt(int) {
  g_interrupted.store(true);
}

struct Interrupted : std::runtime_error {
  Interrupted() : std::runtime_error("interrupted") {}
};
void check_interrupt() {
  if (g_interrupted.load()) throw Interrupted();
}

class InterruptScope {
 public:
  InterruptScope() {
    old_int_ = std::signal(SIGINT, on_interrupt);
    old_term_ = std::signal(SIGTERM, on_interrupt);
  }
  ~InterruptScope() {
    std::signal(SIGINT, old_int_);
    std::signal(SIGTERM, old_term_);
  }

 private:
  void (*old_int_)(int) = nullptr;
  void (*old_term_)(int) = nullptr;
};

std::string day_text(std::int64_t unix_s) {
  return sdk::format_utc_time(static_cast<double>(unix_s)).substr(0, 10);
}
double miles(double m) {
  return std::round(m / kMile * 1000.0) / 1000.0;
}
std::string distance_label(double m) {
  const double mi = m / kMile;
  char buf[32];
  if (std::abs(mi - std::round(mi)) < 1e-6)
    std::snprintf(buf, sizeof buf, "d%03.0f", mi);
  else
    std::snprintf(buf, sizeof buf, "d%07.2f", mi);
  return buf;
}

const plugin::PluginInfo* find_plugin(const plugin::PluginCatalog& catalog,
                                      const std::string& name) {
  for (const auto& p : catalog.plugins())
    if (p.name == name) return &p;
  return nullptr;
}
std::string plugin_version(const plugin::PluginCatalog& catalog, const std::string& name) {
  const auto* info = find_plugin(catalog, name);
  return info ? info->version : "?";
}
std::string plugin_identity(const plugin::PluginCatalog& catalog,
                            const config::PluginChoice& choice) {
  const auto* info = find_plugin(catalog, choice.name);
  std::string params = config::to_yaml(choice.params);
  while (!params.empty() && params.back() == '\n') params.pop_back();
  std::replace(params.begin(), params.end(), '\n', ' ');
  return choice.name + "@" + (info ? info->version : "?") + " " + params;
}

class StageClock {
 public:
  explicit StageClock(std::vector<std::vector<Cell>>& rows) : rows_(rows) {}
  void done(const std::string& stage, const std::string& detail) {
    const auto now = std::chrono::steady_clock::now();
    const double s = std::chrono::duration<double>(now - last_).count();
    last_ = now;
    rows_.push_back({stage, s, detail});
    spdlog::info("study: {} done in {:.2f} s ({})", stage, s, detail);
  }

 private:
  std::vector<std::vector<Cell>>& rows_;
  std::chrono::steady_clock::time_point last_ = std::chrono::steady_clock::now();
};

// A stage's progress: the terminal bar, and a log line about every 10 % with the ETA (for logs
// and CI, where the bar is not drawn). Thread-safe.
class StageProgress {
 public:
  // Logs to the logger that is the default when it is made.
  StageProgress(std::string label, std::size_t total)
      : label_(std::move(label)), total_(total), bar_(label_, total) {}
  spdlog::logger& log() const { return *log_; }
  ~StageProgress() { bar_.finish(); }
  void step() {
    const std::lock_guard lock(mutex_);
    advance(done_ + 1);
  }
  // `done` of the total, for work that reports absolute counts (the flight table).
  void set(std::size_t done) {
    const std::lock_guard lock(mutex_);
    advance(done);
  }
  void finish() { bar_.finish(); }

 private:
  void advance(std::size_t done) {
    done_ = done;
    bar_.update(done_);
    const std::size_t tenth = total_ > 0 ? done_ * 10 / total_ : 10;
    if (tenth != last_tenth_ && !bar_.enabled()) {
      last_tenth_ = tenth;
      const double elapsed =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
      const double eta = done_ > 0 ? elapsed * static_cast<double>(total_ - done_) / done_ : 0.0;
      log_->info("study: {} {}/{} ({:.0f} s, ETA {:.0f} s)", label_, done_, total_, elapsed, eta);
    }
  }

  std::mutex mutex_;
  std::string label_;
  std::size_t total_, done_ = 0, last_tenth_ = 0;
  Progress bar_;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
  std::shared_ptr<spdlog::logger> log_ = spdlog::default_logger();
};

// ---- Flight tables ------------------------------------------------------------------------

struct Route {
  double distance_m = 0;
  flight::TableRoute route;
  std::string key;
  fs::path cache_file;
};

std::vector<Route> study_routes(const StudySpec& s, const plugin::PluginCatalog& catalog) {
  const auto& vs = s.base.network.vertiports;
  const auto& a = vs[static_cast<std::size_t>(s.origin_index)];
  const auto& b = vs[static_cast<std::size_t>(s.destination_index)];
  std::vector<Route> out;
  for (double d : s.distances_m) {
    Route r;
    r.distance_m = d;
    const sdk::GeoPoint to = geo::destination(a.position, s.course_rad, d);
    r.route = {{a.id, a.position, 0.0}, {b.id, to, 0.0}};
    r.key = study::flights_key(s, d, plugin_version(catalog, s.base.wind.name),
                               plugin_version(catalog, s.base.aircraft.name));
    r.cache_file = s.cache_dir / ("flights-" + distance_label(d) + "-" + r.key + ".bin");
    out.push_back(std::move(r));
  }
  return out;
}

std::vector<study::DistanceFlights> flight_stage(const StudySpec& s, std::vector<Route>& routes,
                                                 ScenarioPlugins& plugins, int& flown) {
  const int days = s.days(), slots = s.slots_per_day();
  std::vector<study::DistanceFlights> out(routes.size());
  std::vector<std::size_t> missing;
  for (std::size_t i = 0; i < routes.size(); ++i) {
    if (study::read_cached_flights(routes[i].cache_file, routes[i].key, out[i]) &&
        out[i].days == days && out[i].slots == slots) {
      continue;
    }
    missing.push_back(i);
  }
  flown = 0;
  spdlog::info("study: flight tables: {} of {} distances cached, {} to fly",
               routes.size() - missing.size(), routes.size(), missing.size());
  if (missing.empty()) return out;

  flight::FlightTableSpec spec;
  for (std::size_t i : missing) spec.routes.push_back(routes[i].route);
  spec.both_directions = true;
  spec.departure_times_s = flight::hourly_departures(0.0, days * kDay, s.departure_step_s);
  spec.passengers = s.passengers;
  spec.threads = 0;
  const std::size_t total = spec.routes.size() * 2 * spec.departure_times_s.size();
  StageProgress progress("flights", total);
  const flight::ProfileSpec profile = read_profile(s.base.flight_profile);
  flight::FlightTable table;
  plugin::guarded_call(
      plugins.wind.name() + " or " + plugins.aircraft.name(), "", "the study's flight table", [&] {
        table = flight::compute_flight_table(spec, *plugins.wind, *plugins.aircraft, profile,
                                             [&](std::size_t done, std::size_t) {
                                               check_interrupt();
                                               progress.set(done);
                                             });
      });
  progress.finish();
  flown = static_cast<int>(total);
  const std::size_t per_direction = spec.departure_times_s.size();
  for (std::size_t m = 0; m < missing.size(); ++m) {
    study::DistanceFlights& f = out[missing[m]];
    f.resize(days, slots);
    f.distance_m = routes[missing[m]].distance_m;
    for (int dir = 0; dir < 2; ++dir) {
      const std::size_t base = (2 * m + static_cast<std::size_t>(dir)) * per_direction;
      for (int day = 0; day < days; ++day)
        for (int slot = 0; slot < slots; ++slot) {
          const auto& row = table.rows[base + static_cast<std::size_t>(day) * slots +
                                       static_cast<std::size_t>(slot)];
          const std::size_t q = f.index(dir, day, slot);
          f.duration_s[q] = row.duration_s;
          f.energy_j[q] = row.energy_j;
          f.soc_used[q] = row.soc_used;
          f.rta_fallbacks[q] = row.rta_fallbacks;
        }
    }
    study::write_cached_flights(routes[missing[m]].cache_file, routes[missing[m]].key, f);
  }
  return out;
}

// ---- Clustering ---------------------------------------------------------------------------

struct DistanceClusters {
  study::Clustering clustering;
  std::vector<study::ElbowRow> elbow;
  Eigen::MatrixXd centroids;  // k × 4·slots in original units: [dur AB, dur BA, E AB, E BA]
  std::vector<int> infeasible_hours;  // per day: flights arriving below the reserve
  int k() const { return static_cast<int>(centroids.rows()); }
};

// Feature vector of a day: durations of both directions, then energies of both directions.
Eigen::MatrixXd day_features(const study::DistanceFlights& f) {
  const int S = f.slots;
  Eigen::MatrixXd x(f.days, 4 * S);
  for (int day = 0; day < f.days; ++day)
    for (int dir = 0; dir < 2; ++dir)
      for (int slot = 0; slot < S; ++slot) {
        const std::size_t q = f.index(dir, day, slot);
        x(day, dir * S + slot) = f.duration_s[q];
        x(day, 2 * S + dir * S + slot) = f.energy_j[q];
      }
  return x;
}

DistanceClusters cluster_days(const StudySpec& s, const study::DistanceFlights& f,
                              double usable_soc) {
  DistanceClusters out;
  const Eigen::MatrixXd x = day_features(f);
  const study::Standardisation st = study::standardisation_of(x);
  const Eigen::MatrixXd z = study::standardise(x, st);
  study::KMeansOptions o;
  o.restarts = s.clustering.restarts;
  o.seed = s.clustering.seed;
  out.elbow = study::elbow(z, s.clustering.max_clusters, o);
  o.clusters = s.clustering.clusters > 0
                   ? std::min(s.clustering.clusters, f.days)
                   : study::smallest_clusters_reaching(out.elbow, s.clustering.threshold);
  out.clustering = study::kmeans(z, o);
  out.centroids = study::unstandardise(out.clustering.centroids, st);
  out.infeasible_hours.assign(static_cast<std::size_t>(f.days), 0);
  for (int day = 0; day < f.days; ++day)
    for (int dir = 0; dir < 2; ++dir)
      for (int slot = 0; slot < f.slots; ++slot)
        if (f.soc_used[f.index(dir, day, slot)] > usable_soc + 1e-12)
          ++out.infeasible_hours[static_cast<std::size_t>(day)];
  return out;
}

// ---- Plans --------------------------------------------------------------------------------

struct CellPlan {
  double distance_m = 0;
  int cluster = 0;
  fs::path dir;
  std::string status = "failed";
  int fleet = -1;
  double objective = NAN, best_bound = NAN, gap = NAN, solve_s = NAN;
  std::int64_t rows = 0, columns = 0;
  int flights = 0, charges = 0;
  double charge_time_s[2] = {0, 0};
  std::string message;
  std::shared_ptr<const sdk::RunPlan> plan;
};

std::string json_text(const fs::path& file) {
  std::ifstream in(file);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// Reads what `vertisim plan` wrote into a cell folder.
void read_cell_result(CellPlan& cell, const std::vector<std::string>& ids) {
  const sdk::ParamNode summary = config::load_yaml_file(cell.dir / "plan_summary.json");
  const sdk::Params p(summary, "plan_summary");
  p.allow({"scenario", "steps", "step_s", "soc_levels", "integer_columns"});
  const std::string status = p.string("status", "error");
  cell.status = status == "time_limit_no_solution" ? "time_limit"
                : status == "error"                ? "failed"
                                                   : status;
  // null (or "inf" from older files) where the planner had no finite value.
  const auto number = [&](const char* key) {
    const std::string text = p.string(key, "");
    char* end = nullptr;
    const double v = std::strtod(text.c_str(), &end);
    return text.empty() || *end != '\0' ? NAN : v;
  };
  cell.objective = number("objective");
  cell.best_bound = number("best_bound");
  cell.gap = number("relative_gap");
  // The solve time is in the plan's record, beside the deterministic summary.
  if (fs::exists(cell.dir / "plan-info.json")) {
    const sdk::ParamNode info = config::load_yaml_file(cell.dir / "plan-info.json");
    if (const sdk::ParamNode* t = info.find("solve_s");
        t && t->type == sdk::ParamNode::Type::scalar)
      cell.solve_s = std::strtod(t->scalar.c_str(), nullptr);
  }
  cell.rows = p.integer("rows", 0);
  cell.columns = p.integer("columns", 0);
  cell.message = p.string("message", "");
  if (status == "optimal" || status == "feasible") {
    auto run =
        std::make_shared<sdk::RunPlan>(planning::read_plan_json(cell.dir / "plan.json", ids));
    cell.fleet = run->plan.fleet_size;
    for (const auto& fl : run->plan.flights) cell.flights += fl.count;
    for (const auto& c : run->plan.charges) {
      cell.charges += c.count;
      double seconds = 0;
      for (int k = c.from_level + 1; k <= c.to_level; ++k)
        seconds += run->inputs.charge_time_s[static_cast<std::size_t>(k - 1)];
      cell.charge_time_s[c.vertiport == 0 ? 0 : 1] += seconds * c.count;
    }
    cell.plan = std::move(run);
  }
}

// ---- Evaluation ---------------------------------------------------------------------------

class DayRunner {
 public:
  DayRunner(const plugin::PluginCatalog& catalog, config::Scenario scenario,
            const std::vector<sdk::PassengerRequest>& passengers, const sdk::WindModel& wind,
            std::int64_t period_start)
      : catalog_(catalog),
        scenario_(std::move(scenario)),
        passengers_(passengers),
        wind_(wind),
        period_start_(period_start),
        plugins_(load_plugins(catalog, scenario_)) {}

  // The plan flown on the day of `day_unix_s` (`replay`: in the plan's own world,
  // planning.replay): what its summary counts, or why the run failed.
  study::DayOutcome fly(const std::shared_ptr<const sdk::RunPlan>& plan, std::int64_t day_unix_s,
                        bool replay = false) {
    try {
      reload_dispatch(catalog_, scenario_, plugins_);
      const study::TimeShiftedWind wind(wind_, static_cast<double>(day_unix_s - period_start_));
      RunOptions o;
      o.write_outputs = false;
      o.wind = &wind;
      o.passengers = &passengers_;
      o.plan = plan;
      if (replay) {
        config::Scenario replayed = scenario_;
        replayed.planning.replay = true;
        return study::day_outcome(run_scenario(replayed, plugins_, o).summary);
      }
      return study::day_outcome(run_scenario(scenario_, plugins_, o).summary);
    } catch (const std::exception& e) {
      return study::failed_day(e.what(), static_cast<int>(passengers_.size()));
    }
  }

 private:
  const plugin::PluginCatalog& catalog_;
  config::Scenario scenario_;
  const std::vector<sdk::PassengerRequest>& passengers_;
  const sdk::WindModel& wind_;
  std::int64_t period_start_;
  ScenarioPlugins plugins_;
};

// The cell scenario of a distance for runs that fly in a wind given to them (the study's
// time-shifted view) or plan on centroids: its own wind is still air, so that loading its
// plugins does not build the study's wind again.
sdk::ParamNode in_still_air(sdk::ParamNode doc) {
  sdk::ParamNode calm = sdk::ParamNode::make_map();
  calm.set("plugin", sdk::ParamNode::make_scalar("wind.calm"));
  doc.find("plugins")->set("wind", std::move(calm));
  return doc;
}

config::Scenario calm_scenario(const StudySpec& s, double distance_m) {
  return config::parse_scenario(
      in_still_air(study::cell_document(s, distance_m, s.demand_day_unix_s)),
      s.scenario_file.string(), s.scenario_file.parent_path());
}

// Days of the period to fly every plan on: all of them, or a seeded sample (sorted).
std::vector<int> sample_days(int days, int wanted, std::uint64_t seed) {
  std::vector<int> all(static_cast<std::size_t>(days));
  for (int i = 0; i < days; ++i) all[static_cast<std::size_t>(i)] = i;
  if (wanted <= 0 || wanted >= days) return all;
  std::mt19937_64 rng(seed ^ 0x5eed5a3bULL);
  // Partial Fisher–Yates on the engine's raw bits (std distributions differ between libraries).
  for (int i = 0; i < wanted; ++i) {
    const auto span = static_cast<std::uint64_t>(days - i);
    const int j = i + static_cast<int>(rng() % span);
    std::swap(all[static_cast<std::size_t>(i)], all[static_cast<std::size_t>(j)]);
  }
  all.resize(static_cast<std::size_t>(wanted));
  std::sort(all.begin(), all.end());
  return all;
}

// body(i) for i in [0, n) on `threads` workers (0: every core); the first exception stops the
// others from taking new work and is rethrown. Callers write results into slot i, so the order
// of the results never depends on the threads.
void parallel_for(std::size_t n, unsigned threads, const std::function<void(std::size_t)>& body) {
  if (threads == 0) threads = std::max(1u, std::thread::hardware_concurrency());
  threads = static_cast<unsigned>(std::min<std::size_t>(threads, std::max<std::size_t>(n, 1)));
  std::atomic<std::size_t> next{0};
  std::atomic<bool> failed{false};
  std::exception_ptr error;
  std::mutex error_mutex;
  const auto work = [&] {
    while (!failed.load()) {
      const std::size_t i = next.fetch_add(1);
      if (i >= n) return;
      try {
        body(i);
      } catch (...) {
        const std::lock_guard lock(error_mutex);
        if (!error) error = std::current_exception();
        failed.store(true);
      }
    }
  };
  if (threads <= 1) {
    work();
  } else {
    std::vector<std::jthread> pool;
    for (unsigned t = 0; t < threads; ++t) pool.emplace_back(work);
  }
  if (error) std::rethrow_exception(error);
}

// The plans of one distance (`cells`: every cell of it, with a plan or not) flown on every
// cluster's medoid day and on the sample days; what each day counts is study/resilience.hpp.
study::EvaluationRows evaluate_distance(const StudySpec& s, const plugin::PluginCatalog& catalog,
                                        double distance_m, const DistanceClusters& dc,
                                        const std::vector<const CellPlan*>& cells,
                                        const std::vector<int>& sample,
                                        const std::vector<sdk::PassengerRequest>& passengers,
                                        const sdk::WindModel& wind, StageProgress& progress) {
  study::EvaluationRows e;
  const double mi = miles(distance_m);
  std::vector<std::string> unplanned;
  for (const CellPlan* cell : cells)
    if (!cell->plan) unplanned.push_back(cell->status);
  std::vector<study::PlanResilience> resilience;
  std::optional<DayRunner> runner;
  // A failed run is logged and recorded with its message (the `error` columns), like any other.
  const auto fly = [&](const CellPlan& cell, std::int64_t day, const char* what,
                       bool replay = false) {
    if (!runner)
      runner.emplace(catalog, calm_scenario(s, distance_m), passengers, wind,
                     s.period_start_unix_s);
    check_interrupt();
    study::DayOutcome r = runner->fly(cell.plan, day, replay);
    progress.step();
    if (r.failed())
      progress.log().warn("study: {} of {} cluster {} on {}: {}", what, distance_label(distance_m),
                          cell.cluster, day_text(day), r.error);
    return r;
  };
  for (const CellPlan* cell : cells) {
    if (!cell->plan) continue;
    for (int dcl = 0; dcl < dc.k(); ++dcl) {
      const int medoid = dc.clustering.medoids[static_cast<std::size_t>(dcl)];
      const std::int64_t day = s.period_start_unix_s + static_cast<std::int64_t>(medoid) * 86400;
      const study::DayOutcome r =
          fly(*cell, day, dcl == cell->cluster ? "validation" : "cross-evaluation");
      e.cross.push_back(study::cross_row(mi, cell->cluster, dcl, day_text(day), r));
      if (dcl == cell->cluster) {
        e.validations.push_back(
            study::validation_row(mi, cell->cluster, day_text(day), cell->fleet, r));
        // The consistency check between planner and simulator: the plan in its own world.
        const study::DayOutcome replayed = fly(*cell, day, "replay", true);
        if (!replayed.failed() && !replayed.flown_as_planned())
          progress.log().warn("study: the replay of {} cluster {} was not flown as planned",
                              distance_label(distance_m), cell->cluster);
        e.replays.push_back(study::replay_row(mi, cell->cluster, cell->fleet, replayed));
      }
    }
    study::PlanResilience p{cell->cluster, cell->fleet, {}};
    for (int d : sample) {
      const std::int64_t day = s.period_start_unix_s + static_cast<std::int64_t>(d) * 86400;
      const study::DayOutcome r = fly(*cell, day, "sample day");
      p.count.add(r);
      e.samples.push_back(study::sample_row(mi, cell->cluster, day_text(day), r));
    }
    e.resilience.push_back(study::resilience_row(mi, p));
    resilience.push_back(p);
  }
  e.resilient.push_back(study::resilient_row(
      mi, study::resilient_fleet(resilience, s.validation.zero_spill_share, unplanned),
      static_cast<std::int64_t>(sample.size())));
  return e;
}

// Runs the study's Python modules (e.g. the report and the figures) on the study folder, side by
// side: each reads the database alone.
void run_study_modules(const std::vector<std::string>& names, const fs::path& study_dir) {
  std::vector<ProcessJob> jobs;
  for (const std::string& name : names) {
    const fs::path module = python_module(name);
    if (module.empty()) throw std::runtime_error("the study module " + name + " is not installed");
    ProcessJob job;
    job.id = name;
    job.argv = {python_interpreter(), module.string(), study_dir.string()};
    job.log_file = study_dir / (module.stem().string() + ".log");
    jobs.push_back(std::move(job));
  }
  ProcessPool pool(PoolOptions{static_cast<unsigned>(jobs.size())});
  const auto results = pool.run_all(jobs);
  if (pool.interrupted()) throw Interrupted();
  for (std::size_t i = 0; i < results.size(); ++i) {
    const ProcessResult& r = results[i];
    if (!r.succeeded())
      throw std::runtime_error(jobs[i].id + " failed (" + describe(r) + "): " + r.last_error_line +
                               " (log: " + jobs[i].log_file.string() + ")");
  }
}

int draw_study_figures(const fs::path& study_dir) {
  if (!fs::exists(study_dir / "study.sqlite"))
    throw std::runtime_error("no study database in '" + study_dir.string() +
                             "': run the study first");
  // Redrawn in place, with the folder locked against a study writing it meanwhile.
  OutputFolder folder(study_dir, "study-info.json", "study");
  folder.open();
  run_study_modules({"vertisim_report.py", "vertisim_figures.py"}, study_dir);
  std::printf("report and figures of %s redrawn\n", study_dir.string().c_str());
  return 0;
}

// What the stages of a study hand on to each other.
struct Study {
  Study(const StudySpec& spec, const plugin::PluginCatalog& plugins) : s(spec), catalog(plugins) {}
  const StudySpec& s;
  const plugin::PluginCatalog& catalog;
  sdk::AircraftSpec aircraft;
  std::vector<std::string> ids;  // vertiport ids, by index
  std::vector<Route> routes;
  std::vector<study::DistanceFlights> flights;
  std::vector<std::array<double, 2>> still_energy;  // per distance: A→B, B→A in still air (J)
  std::vector<DistanceClusters> clusters;
  std::vector<sdk::PassengerRequest> passengers;  // the fixed demand of every cell
  sdk::PlanningInputs demand_inputs;              // one cell's inputs: its flight demand f
  std::vector<CellPlan> cells;
  int solved = 0;
  std::vector<int> sample;           // day indices of the resilience runs
  study::EvaluationRows evaluation;  // validations, cross, sample_runs, resilience, ...
};

// 3. Plans: one per (distance, cluster), each in its own planner process.
void plan_stage(Study& st) {
  const StudySpec& s = st.s;
  const plugin::PluginCatalog& catalog = st.catalog;
  const sdk::AircraftSpec& aircraft = st.aircraft;
  const double usable_soc = 1.0 - aircraft.reserve_soc;
  const int slots = s.slots_per_day();
  const std::vector<std::string>& ids = st.ids;
  const std::vector<Route>& routes = st.routes;
  const std::vector<DistanceClusters>& clusters = st.clusters;
  const std::vector<sdk::PassengerRequest>& passengers = st.passengers;
  std::vector<CellPlan>& cells = st.cells;
  sdk::PlanningInputs& demand_inputs = st.demand_inputs;
  int& solved = st.solved;
  std::vector<ProcessJob> jobs;
  std::vector<std::size_t> job_cells;
  for (std::size_t d = 0; d < routes.size(); ++d) {
    sdk::ParamNode doc = study::cell_document(s, routes[d].distance_m, s.demand_day_unix_s);
    {
      sdk::ParamNode& planning = *[&] {
        if (!doc.find("planning")) doc.set("planning", sdk::ParamNode::make_map());
        return doc.find("planning");
      }();
      std::ostringstream step;
      step.precision(17);
      step << s.planning.step_s << " s";
      planning.set("step", sdk::ParamNode::make_scalar(step.str()));
      planning.set("soc_levels",
                   sdk::ParamNode::make_scalar(std::to_string(s.planning.soc_levels)));
      sdk::ParamNode* plugins = doc.find("plugins");
      if (!plugins->find("planner")) {
        sdk::ParamNode planner = sdk::ParamNode::make_map();
        planner.set("plugin", sdk::ParamNode::make_scalar("planner.fleet_milp"));
        plugins->set("planner", planner);
      }
      sdk::ParamNode& planner = *plugins->find("planner");
      if (!planner.find("params")) planner.set("params", sdk::ParamNode::make_map());
      std::ostringstream limit;
      limit.precision(17);
      limit << s.planning.time_limit_s << " s";
      planner.find("params")->set("time_limit", sdk::ParamNode::make_scalar(limit.str()));
      // The cell's scenario file stands alone: plugin folders come from --plugin-path.
      std::erase_if(plugins->entries, [](const sdk::ParamEntry& e) { return e.key == "path"; });
    }
    const config::Scenario cell_scenario =
        config::parse_scenario(doc, s.scenario_file.string(), s.scenario_file.parent_path());
    // The charger and aircraft of the cell (its wind is not used: τ and κ come from centroids).
    const sdk::ParamNode calm_doc = in_still_air(doc);
    ScenarioPlugins cp = load_plugins(
        catalog,
        config::parse_scenario(calm_doc, s.scenario_file.string(), s.scenario_file.parent_path()));
    const DistanceClusters& dc = clusters[d];
    for (int c = 0; c < dc.k(); ++c) {
      CellPlan cell;
      cell.distance_m = routes[d].distance_m;
      cell.cluster = c;
      cell.dir =
          s.output_dir / "plans" / (distance_label(cell.distance_m) + "-c" + std::to_string(c));
      fs::create_directories(cell.dir);
      // τ and κ from the centroid: each departure slot's value for every step of that slot.
      const Eigen::RowVectorXd centroid = dc.centroids.row(c);
      const auto centroid_flight = [&](int o, int, int, double departure_s) {
        const int slot = static_cast<int>(std::floor(departure_s / s.departure_step_s)) % slots;
        const int dir = o == s.origin_index ? 0 : 1;
        sdk::FlightEstimate e;
        e.duration_s = centroid(dir * slots + slot);
        e.energy_j = centroid(2 * slots + dir * slots + slot);
        e.soc_used = e.energy_j / aircraft.battery_capacity_j;
        return e;
      };
      const sdk::PlanningInputs in =
          planning_inputs(cell_scenario, cp, passengers, centroid_flight);
      if (demand_inputs.flight_demand.empty()) demand_inputs = in;
      // A demanded flight that needs more levels than the battery has above the reserve cannot
      // be served by any plan.
      for (int i = 0; i < in.vertiports && cell.message.empty(); ++i)
        for (int j = 0; j < in.vertiports && cell.message.empty(); ++j)
          for (int t = 0; t < in.steps; ++t) {
            const std::size_t q = in.index(i, j, t);
            if (i != j && in.flight_demand[q] > 0 && in.flight_levels[q] > in.soc_levels) {
              char buf[256];
              std::snprintf(buf, sizeof buf,
                            "%s -> %s in step %d needs %d SoC levels, the battery has %d above "
                            "the reserve (%.1f kWh of %.1f kWh usable)",
                            ids[static_cast<std::size_t>(i)].c_str(),
                            ids[static_cast<std::size_t>(j)].c_str(), t, in.flight_levels[q],
                            in.soc_levels,
                            centroid(2 * slots + (i == s.origin_index ? 0 : 1) * slots +
                                     static_cast<int>(t * in.step_s / s.departure_step_s) % slots) /
                                kKwh,
                            usable_soc * aircraft.battery_capacity_j / kKwh);
              cell.message = buf;
              break;
            }
          }
      if (!cell.message.empty()) {
        cell.status = "infeasible";
        cells.push_back(std::move(cell));
        continue;
      }
      std::ostringstream inputs_text;
      planning::write_planning_inputs_json(in, inputs_text);
      // The planner process reads the cell's grid, limits and planner from it; τ and κ come
      // from inputs.json, so its wind is still air (the study's wind is not built again).
      // Its description names the cell's distance and cluster (not the base scenario's).
      sdk::ParamNode cell_doc = calm_doc;
      cell_doc.set("description",
                   sdk::ParamNode::make_scalar(study::cell_description(s, cell.distance_m, c)));
      const std::string scenario_yaml = config::to_yaml(cell_doc);
      // A description does not change a plan: the key hashes the scenario with the base
      // scenario's description, so that plans solved before cells had their own stay valid.
      sdk::ParamNode key_doc = calm_doc;
      if (const sdk::ParamNode* d = s.scenario_document.find("description"))
        key_doc.set("description", *d);
      else
        std::erase_if(key_doc.entries,
                      [](const sdk::ParamEntry& e) { return e.key == "description"; });
      config::ContentHash h;
      h.add("vertisim study plan v1").add(inputs_text.str()).add(config::to_yaml(key_doc));
      if (const auto* info = find_plugin(catalog, cell_scenario.planner->name))
        h.add(info->version);
      const std::string key = h.hex();
      const bool done = fs::exists(cell.dir / "plan_summary.json") &&
                        json_text(cell.dir / "plan.key") == key + "\n";
      const auto publish = [&](const char* name, const std::string& text) {
        sdk::AtomicFile out(cell.dir / name);
        out.stream() << text;
        out.commit();
      };
      // The cell's scenario, also beside a plan solved before (whose description may be older).
      const std::string scenario_text =
          "# " + s.name + ": the cell " + distance_label(cell.distance_m) + ", cluster " +
          std::to_string(c) +
          ", written by vertisim study. Its plan: vertisim plan scenario.yaml --inputs "
          "inputs.json (tau and kappa of the inputs come from the cluster's centroid, so the wind "
          "here is still air)\n" +
          scenario_yaml;
      if (!done || !fs::exists(cell.dir / "scenario.yaml") ||
          json_text(cell.dir / "scenario.yaml") != scenario_text)
        publish("scenario.yaml", scenario_text);
      if (!done) {
        for (const char* f : {"plan_summary.json", "plan.json"}) fs::remove(cell.dir / f);
        publish("inputs.json", inputs_text.str());
        publish("plan.key", key + "\n");
        ProcessJob job;
        job.id = distance_label(cell.distance_m) + "-c" + std::to_string(c);
        job.argv = {this_executable().string(), "--log-level", "warn"};
        for (const auto& f : catalog.folders()) {
          job.argv.push_back("--plugin-path");
          job.argv.push_back(f.folder.string());
        }
        for (const std::string& a :
             {std::string("plan"), (cell.dir / "scenario.yaml").string(), std::string("--inputs"),
              (cell.dir / "inputs.json").string(), std::string("-o"), cell.dir.string()})
          job.argv.push_back(a);
        job.log_file = cell.dir / "plan.log";
        job.time_limit_s = s.planning.time_limit_s * 1.5 + 60.0;
        jobs.push_back(std::move(job));
        job_cells.push_back(cells.size());
      }
      cells.push_back(std::move(cell));
    }
  }
  check_interrupt();
  const auto infeasible = static_cast<std::size_t>(std::count_if(
      cells.begin(), cells.end(), [](const CellPlan& c) { return c.status == "infeasible"; }));
  spdlog::info("study: {} plans: {} to solve ({} at a time), {} solved before, {} infeasible",
               cells.size(), jobs.size(),
               s.jobs == 0 ? std::thread::hardware_concurrency() : s.jobs,
               cells.size() - jobs.size() - infeasible, infeasible);
  std::map<std::size_t, ProcessResult> job_results;
  if (!jobs.empty()) {
    StageProgress progress("plans", jobs.size());
    ProcessPool pool(PoolOptions{s.jobs});
    const auto results = pool.run_all(jobs, [&](const ProcessResult& r, std::size_t, std::size_t) {
      progress.step();
      if (r.outcome != ProcessOutcome::exited || (r.exit_code != 0 && r.exit_code != 1))
        spdlog::warn("study: plan {} {}: {}", r.id, describe(r), r.last_error_line);
    });
    if (pool.interrupted()) throw Interrupted();
    for (std::size_t j = 0; j < results.size(); ++j) job_results[job_cells[j]] = results[j];
  }
  for (std::size_t i = 0; i < cells.size(); ++i) {
    CellPlan& cell = cells[i];
    if (cell.status == "infeasible") continue;
    if (fs::exists(cell.dir / "plan_summary.json")) {
      try {
        read_cell_result(cell, ids);
      } catch (const std::exception& e) {
        // One unreadable cell is that cell's failure, not the study's.
        cell.status = "failed";
        cell.message = std::string("cannot read the planner's result: ") + e.what();
        cell.plan.reset();
        cell.fleet = -1;
      }
      if (cell.plan) ++solved;
    } else {
      const auto it = job_results.find(i);
      cell.status = "failed";
      cell.message = it == job_results.end() ? "no result"
                                             : "planner process " + describe(it->second) + ": " +
                                                   it->second.last_error_line;
    }
  }
}

// 5. The study's tables (docs/study.md lists them).
std::vector<StudyTable> study_tables(const Study& st) {
  const StudySpec& s = st.s;
  const plugin::PluginCatalog& catalog = st.catalog;
  const sdk::AircraftSpec& aircraft = st.aircraft;
  const double usable_soc = 1.0 - aircraft.reserve_soc;
  const int days = s.days(), slots = s.slots_per_day();
  const std::vector<std::string>& ids = st.ids;
  const auto& routes = st.routes;
  const auto& flights = st.flights;
  const auto& still_energy = st.still_energy;
  const auto& clusters = st.clusters;
  const auto& cells = st.cells;
  const sdk::PlanningInputs& demand_inputs = st.demand_inputs;
  const std::vector<int>& demand_row = demand_inputs.flight_demand;
  std::vector<StudyTable> tables;
  {
    const auto& vs = s.base.network.vertiports;
    std::vector<std::vector<Cell>> rows;
    const auto kv = [&](std::string k, Cell v) { rows.push_back({std::move(k), std::move(v)}); };
    kv("name", s.name);
    kv("description", s.description);
    // Paths as given, relative to the study file: the same study from another folder or
    // machine writes the same database (the absolute paths are in study-info.json).
    kv("study_file", s.given_file.string());
    kv("scenario_file", s.scenario_file.lexically_relative(s.source_file.parent_path()).string());
    kv("origin", s.origin);
    kv("destination", s.destination);
    kv("origin_name", vs[static_cast<std::size_t>(s.origin_index)].name);
    kv("destination_name", vs[static_cast<std::size_t>(s.destination_index)].name);
    kv("course_deg", s.course_rad * 180.0 / M_PI);
    kv("period_start", day_text(s.period_start_unix_s));
    kv("period_end", day_text(s.period_end_unix_s));
    kv("days", static_cast<std::int64_t>(days));
    kv("departures_per_day", static_cast<std::int64_t>(slots));
    kv("passengers_per_flight", static_cast<std::int64_t>(s.passengers));
    kv("wind", plugin_identity(catalog, s.base.wind));
    kv("aircraft", plugin_identity(catalog, s.base.aircraft));
    kv("clusters", static_cast<std::int64_t>(clusters.empty() ? 0 : clusters[0].k()));
    kv("clusters_rule", s.clustering.clusters == 0 ? std::string("auto") : std::string("fixed"));
    kv("explained_threshold", s.clustering.threshold);
    kv("focus_distance_mi", s.focus_distance_m / kMile);
    kv("soc_levels", static_cast<std::int64_t>(s.planning.soc_levels));
    kv("step_s", s.planning.step_s);
    kv("time_limit_s", s.planning.time_limit_s);
    kv("demand_day", day_text(s.demand_day_unix_s));
    kv("passengers", static_cast<std::int64_t>(st.passengers.size()));
    kv("sample_days", static_cast<std::int64_t>(st.sample.size()));
    kv("zero_spill_share", s.validation.zero_spill_share);
    kv("battery_kwh", aircraft.battery_capacity_j / kKwh);
    kv("reserve_soc", aircraft.reserve_soc);
    tables.push_back(study::table_of("study", {{"key", "TEXT PRIMARY KEY"}, {"value", "TEXT"}},
                                     std::move(rows)));
  }
  {
    std::vector<std::vector<Cell>> rows;
    for (std::size_t d = 0; d < routes.size(); ++d)
      rows.push_back({miles(routes[d].distance_m), routes[d].distance_m, routes[d].key,
                      still_energy[d][0] / kKwh, still_energy[d][1] / kKwh});
    tables.push_back(study::table_of("distances",
                                     {{"distance_mi", "REAL PRIMARY KEY"},
                                      {"distance_m", "REAL"},
                                      {"flights_key", "TEXT"},
                                      {"still_air_energy_ab_kwh", "REAL"},
                                      {"still_air_energy_ba_kwh", "REAL"}},
                                     std::move(rows)));
  }
  {
    // Streams from the flight tables: (distance, direction, day, slot).
    const std::size_t per_distance = 2 * static_cast<std::size_t>(days) * slots;
    StudyTable t{"flights",
                 {{"distance_mi", "REAL"},
                  {"direction", "TEXT"},
                  {"day", "TEXT"},
                  {"hour", "INTEGER"},
                  {"duration_s", "REAL"},
                  {"energy_kwh", "REAL"},
                  {"soc_used", "REAL"},
                  {"below_reserve", "INTEGER"},
                  {"rta_fallbacks", "INTEGER"}},
                 per_distance * flights.size(),
                 {},
                 {"distance_mi, direction"}};
    std::vector<std::string> day_names;
    for (int day = 0; day < days; ++day)
      day_names.push_back(day_text(s.period_start_unix_s + day * 86400LL));
    t.row = [&flights, per_distance, day_names, days, slots, usable_soc, step = s.departure_step_s](
                std::size_t i, std::vector<Cell>& cells) {
      const auto& f = flights[i / per_distance];
      const std::size_t q = i % per_distance;  // == f.index(dir, day, slot)
      const int dir = static_cast<int>(q / (static_cast<std::size_t>(days) * slots));
      const int day = static_cast<int>(q / slots % days);
      const int slot = static_cast<int>(q % slots);
      cells[0] = miles(f.distance_m);
      cells[1] = std::string(dir == 0 ? "AB" : "BA");
      cells[2] = day_names[static_cast<std::size_t>(day)];
      cells[3] = static_cast<std::int64_t>(std::floor(slot * step / 3600.0));
      cells[4] = f.duration_s[q];
      cells[5] = f.energy_j[q] / kKwh;
      cells[6] = f.soc_used[q];
      cells[7] = static_cast<std::int64_t>(f.soc_used[q] > usable_soc + 1e-12);
      cells[8] = static_cast<std::int64_t>(f.rta_fallbacks[q]);
    };
    tables.push_back(std::move(t));
  }
  {
    std::vector<std::vector<Cell>> day_rows, cluster_rows, centroid_rows, elbow_rows;
    for (std::size_t d = 0; d < routes.size(); ++d) {
      const auto& f = flights[d];
      const DistanceClusters& dc = clusters[d];
      const double mi = miles(routes[d].distance_m);
      for (int day = 0; day < days; ++day)
        day_rows.push_back(
            {mi, day_text(s.period_start_unix_s + day * 86400LL),
             static_cast<std::int64_t>(dc.clustering.assignment[static_cast<std::size_t>(day)]),
             static_cast<std::int64_t>(dc.infeasible_hours[static_cast<std::size_t>(day)])});
      for (int c = 0; c < dc.k(); ++c) {
        double sum_d[2] = {0, 0}, sum_e[2] = {0, 0}, sq_e[2] = {0, 0};
        int n = 0, infeasible = 0;
        for (int day = 0; day < days; ++day) {
          if (dc.clustering.assignment[static_cast<std::size_t>(day)] != c) continue;
          ++n;
          if (dc.infeasible_hours[static_cast<std::size_t>(day)] > 0) ++infeasible;
          for (int dir = 0; dir < 2; ++dir)
            for (int slot = 0; slot < slots; ++slot) {
              const std::size_t q = f.index(dir, day, slot);
              sum_d[dir] += f.duration_s[q];
              sum_e[dir] += f.energy_j[q] / kKwh;
              sq_e[dir] += (f.energy_j[q] / kKwh) * (f.energy_j[q] / kKwh);
            }
        }
        const double m = static_cast<double>(n) * slots;
        const auto sd = [&](int dir) {
          const double mean = sum_e[dir] / m;
          return std::sqrt(std::max(0.0, sq_e[dir] / m - mean * mean));
        };
        cluster_rows.push_back(
            {mi, static_cast<std::int64_t>(c), static_cast<std::int64_t>(n),
             static_cast<double>(n) / days,
             day_text(s.period_start_unix_s +
                      dc.clustering.medoids[static_cast<std::size_t>(c)] * 86400LL),
             static_cast<std::int64_t>(infeasible), sum_d[0] / m, sum_d[1] / m, sum_e[0] / m, sd(0),
             sum_e[1] / m, sd(1)});
        for (int dir = 0; dir < 2; ++dir)
          for (int slot = 0; slot < slots; ++slot)
            centroid_rows.push_back(
                {mi, static_cast<std::int64_t>(c), std::string(dir == 0 ? "AB" : "BA"),
                 static_cast<std::int64_t>(std::floor(slot * s.departure_step_s / 3600.0)),
                 dc.centroids(c, dir * slots + slot),
                 dc.centroids(c, 2 * slots + dir * slots + slot) / kKwh});
      }
      for (const auto& e : dc.elbow)
        elbow_rows.push_back({mi, static_cast<std::int64_t>(e.clusters), e.explained, e.within_ss});
    }
    tables.push_back(study::table_of("days",
                                     {{"distance_mi", "REAL"},
                                      {"day", "TEXT"},
                                      {"cluster", "INTEGER"},
                                      {"infeasible_hours", "INTEGER"}},
                                     std::move(day_rows)));
    tables.push_back(study::table_of("clusters",
                                     {{"distance_mi", "REAL"},
                                      {"cluster", "INTEGER"},
                                      {"days", "INTEGER"},
                                      {"share", "REAL"},
                                      {"medoid_day", "TEXT"},
                                      {"infeasible_days", "INTEGER"},
                                      {"mean_duration_ab_s", "REAL"},
                                      {"mean_duration_ba_s", "REAL"},
                                      {"mean_energy_ab_kwh", "REAL"},
                                      {"sd_energy_ab_kwh", "REAL"},
                                      {"mean_energy_ba_kwh", "REAL"},
                                      {"sd_energy_ba_kwh", "REAL"}},
                                     std::move(cluster_rows)));
    tables.push_back(study::table_of("centroids",
                                     {{"distance_mi", "REAL"},
                                      {"cluster", "INTEGER"},
                                      {"direction", "TEXT"},
                                      {"hour", "INTEGER"},
                                      {"duration_s", "REAL"},
                                      {"energy_kwh", "REAL"}},
                                     std::move(centroid_rows)));
    tables.push_back(study::table_of("elbow",
                                     {{"distance_mi", "REAL"},
                                      {"clusters", "INTEGER"},
                                      {"explained", "REAL"},
                                      {"within_ss", "REAL"}},
                                     std::move(elbow_rows)));
  }
  {
    std::vector<std::vector<Cell>> rows;
    const sdk::PlanningInputs& in = demand_inputs;
    for (int i = 0; i < in.vertiports; ++i)
      for (int j = 0; j < in.vertiports; ++j)
        if (i != j && !demand_row.empty())
          for (int t = 0; t < in.steps; ++t)
            rows.push_back({ids[static_cast<std::size_t>(i)], ids[static_cast<std::size_t>(j)],
                            static_cast<std::int64_t>(t), t * in.step_s,
                            static_cast<std::int64_t>(demand_row[in.index(i, j, t)])});
    tables.push_back(study::table_of("demand",
                                     {{"origin", "TEXT"},
                                      {"destination", "TEXT"},
                                      {"step", "INTEGER"},
                                      {"start_s", "REAL"},
                                      {"flights", "INTEGER"}},
                                     std::move(rows)));
  }
  {
    std::vector<std::vector<Cell>> rows;
    for (const auto& c : cells)
      rows.push_back(
          {miles(c.distance_m), static_cast<std::int64_t>(c.cluster), c.status, opt_int(c.fleet),
           opt(c.objective), opt(c.best_bound), opt(c.gap), c.rows, c.columns,
           static_cast<std::int64_t>(c.flights), static_cast<std::int64_t>(c.charges),
           c.plan ? opt(c.charge_time_s[0]) : Cell{}, c.plan ? opt(c.charge_time_s[1]) : Cell{},
           c.message.empty() ? Cell{} : Cell{c.message}});
    tables.push_back(study::table_of("plans",
                                     {{"distance_mi", "REAL"},
                                      {"cluster", "INTEGER"},
                                      {"status", "TEXT"},
                                      {"fleet", "INTEGER"},
                                      {"objective", "REAL"},
                                      {"best_bound", "REAL"},
                                      {"relative_gap", "REAL"},
                                      {"rows", "INTEGER"},
                                      {"columns", "INTEGER"},
                                      {"flights", "INTEGER"},
                                      {"charges", "INTEGER"},
                                      {"charge_time_origin_s", "REAL"},
                                      {"charge_time_destination_s", "REAL"},
                                      {"message", "TEXT"}},
                                     std::move(rows)));
  }
  for (StudyTable& t : study::evaluation_tables(st.evaluation)) tables.push_back(std::move(t));
  return tables;
}

// 4. Validation and cross-evaluation: every plan of a distance flown on the medoid day of every
// cluster, and on the sample days, each under its own winds (`wind`: the study's, time 0 at the
// period's start). Returns the number of day runs.
std::size_t evaluation_stage(Study& st, const sdk::WindModel& wind) {
  const StudySpec& s = st.s;
  st.sample = sample_days(s.days(), s.validation.sample_days, s.validation.seed);
  std::size_t total_runs = 0;
  for (const auto& cell : st.cells)
    if (cell.plan) {
      const auto d = static_cast<std::size_t>(
          std::find(s.distances_m.begin(), s.distances_m.end(), cell.distance_m) -
          s.distances_m.begin());
      // Every medoid day, the replay, every sample day.
      total_runs += static_cast<std::size_t>(st.clusters[d].k()) + 1 + st.sample.size();
    }
  std::vector<study::EvaluationRows> evaluations(st.routes.size());
  {
    StageProgress progress("day runs", total_runs);
    // Thousands of runs would each log their fleet, their plan and every aircraft that lands
    // below the reserve: the runs log nowhere, and what fails is recorded in the database.
    const auto study_log = spdlog::default_logger();
    auto quiet = study_log->clone("runs");
    quiet->set_level(spdlog::level::off);
    spdlog::set_default_logger(quiet);
    struct RestoreLogger {
      std::shared_ptr<spdlog::logger> log;
      ~RestoreLogger() { spdlog::set_default_logger(log); }
    } restore{study_log};
    parallel_for(st.routes.size(), s.jobs, [&](std::size_t d) {
      std::vector<const CellPlan*> cells;
      for (const auto& cell : st.cells)
        if (cell.distance_m == st.routes[d].distance_m) cells.push_back(&cell);
      evaluations[d] = evaluate_distance(s, st.catalog, st.routes[d].distance_m, st.clusters[d],
                                         cells, st.sample, st.passengers, wind, progress);
    });
  }
  const auto append = [](auto& to, const auto& from) {
    to.insert(to.end(), from.begin(), from.end());
  };
  for (const auto& e : evaluations) {
    append(st.evaluation.validations, e.validations);
    append(st.evaluation.cross, e.cross);
    append(st.evaluation.samples, e.samples);
    append(st.evaluation.resilience, e.resilience);
    append(st.evaluation.resilient, e.resilient);
    append(st.evaluation.replays, e.replays);
  }
  return total_runs;
}

int run_study(const GlobalOptions& global, const StudyOptions& options) {
  const StudySpec s = study::load_study(options.file, options.overrides);
  if (options.figures_only) return draw_study_figures(s.output_dir);
  InterruptScope interrupt_scope;
  g_interrupted.store(false);
  // The study folder is locked for the whole study; its results are published as one set at
  // the end (app/output_folder.hpp).
  OutputFolder folder(s.output_dir, "study-info.json", "study");
  folder.open();
  const auto t_start = std::chrono::steady_clock::now();
  std::vector<std::vector<Cell>> stage_rows;
  StageClock clock(stage_rows);

  const HostOptions host{global.plugin_paths, true};
  const plugin::PluginCatalog catalog = open_catalog(host, &s.base);
  // The wind, aircraft and charger of every stage; the wind's time 0 is the period's start.
  ScenarioPlugins models = load_plugins(catalog, s.base);
  Study st{s, catalog};
  st.aircraft = models.aircraft.call("spec", [](const sdk::AircraftModel& a) { return a.spec(); });
  const double usable_soc = 1.0 - st.aircraft.reserve_soc;
  const int days = s.days(), slots = s.slots_per_day();
  for (const auto& v : s.base.network.vertiports) st.ids.push_back(v.id);
  clock.done("setup", std::to_string(catalog.plugins().size()) + " plugins");

  // 1. Flight tables.
  std::vector<Route>& routes = st.routes;
  routes = study_routes(s, catalog);
  int flown = 0;
  st.flights = flight_stage(s, routes, models, flown);
  const std::vector<study::DistanceFlights>& flights = st.flights;
  clock.done("flights", std::to_string(flown) + " flights flown, " +
                            std::to_string(routes.size() * 2 * days * slots) + " in the table");

  // Still-air reference flights (one per distance and direction).
  st.still_energy.resize(routes.size());
  {
    flight::FlightTableSpec spec;
    for (const auto& r : routes) spec.routes.push_back(r.route);
    spec.departure_times_s = {0.0};
    spec.passengers = s.passengers;
    spec.threads = 1;
    const study::StillAir still;
    const flight::FlightTable t = flight::compute_flight_table(spec, still, *models.aircraft,
                                                               read_profile(s.base.flight_profile));
    for (std::size_t i = 0; i < routes.size(); ++i)
      st.still_energy[i] = {t.rows[2 * i].energy_j, t.rows[2 * i + 1].energy_j};
  }

  // 2. Clustering.
  st.clusters.resize(flights.size());
  parallel_for(flights.size(), s.jobs, [&](std::size_t d) {
    check_interrupt();
    st.clusters[d] = cluster_days(s, flights[d], usable_soc);
  });
  clock.done("clustering", std::to_string(flights.size()) + " distances");

  // The fixed demand: the demand plugin's realisation of the demand day. (Its scenario flies in
  // still air: only the passengers are wanted here.)
  {
    const config::Scenario ds = calm_scenario(s, s.distances_m.front());
    ScenarioPlugins dp = load_plugins(catalog, ds);
    st.passengers = generate_passengers(ds, dp);
  }

  plan_stage(st);
  clock.done("plans", std::to_string(st.cells.size()) + " cells, " + std::to_string(st.solved) +
                          " with a plan");

  const std::size_t runs = evaluation_stage(st, *models.wind);
  clock.done("evaluation", std::to_string(runs) + " day runs");

  std::vector<StudyTable> tables = study_tables(st);
  clock.done("tables", std::to_string(tables.size()) + " tables");
  const double total_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count();
  stage_rows.push_back({std::string("total"), total_s, std::string("before writing")});

  // 6. Outputs: the database, the CSV tables, the report, the figures, written into the study
  // folder's staging area and published as one set; the wall times go into study-info.json.
  check_interrupt();
  const fs::path staged = folder.staging();
  study::write_study_database(staged / "study.sqlite", tables);
  study::write_study_csv(staged / "csv", tables);
  clock.done("outputs", (s.output_dir / "study.sqlite").string());
  if (s.draw_figures && !options.no_figures) {
    run_study_modules({"vertisim_report.py", "vertisim_figures.py"}, staged);
    clock.done("report and figures", (s.output_dir / "figures").string());
  } else {
    run_study_modules({"vertisim_report.py"}, staged);
    clock.done("report", (s.output_dir / "report.md").string());
  }
  check_interrupt();
  std::string stages = "[";
  for (const auto& row : stage_rows) {
    stages += stages.size() > 1 ? ",\n    {" : "\n    {";
    stages += "\"stage\": " + sdk::json_string(std::get<std::string>(row[0])) +
              ", \"seconds\": " + sdk::json_number(std::get<double>(row[1])) +
              ", \"detail\": " + sdk::json_string(std::get<std::string>(row[2])) + "}";
  }
  stages += "\n  ]";
  std::string solve_times = "[";
  for (const auto& c : st.cells) {
    solve_times += solve_times.size() > 1 ? ",\n    {" : "\n    {";
    solve_times += "\"distance_mi\": " + sdk::json_number(miles(c.distance_m)) +
                   ", \"cluster\": " + std::to_string(c.cluster) +
                   ", \"solve_s\": " + sdk::json_number(c.solve_s) + "}";
  }
  solve_times += st.cells.empty() ? "]" : "\n  ]";
  folder.commit({{"vertisim", sdk::json_string(VERTISIM_VERSION)},
                 {"study_file", sdk::json_string(s.source_file.string())},
                 {"scenario_file", sdk::json_string(s.scenario_file.string())},
                 {"stages", stages},
                 {"plan_solve_s", solve_times}});
  for (const auto& row : stage_rows)
    std::printf("  %-20s %9.2f s  %s\n", std::get<std::string>(row[0]).c_str(),
                std::get<double>(row[1]), std::get<std::string>(row[2]).c_str());
  std::printf("study %s: %zu distances x %d days, %d clusters, %d of %zu plans solved; %s\n",
              s.name.c_str(), routes.size(), days, st.clusters.empty() ? 0 : st.clusters[0].k(),
              st.solved, st.cells.size(), s.output_dir.string().c_str());
  return 0;
}

}  // namespace

int study_command(const GlobalOptions& global, const StudyOptions& options) {
  try {
    return run_study(global, options);
  } catch (const Interrupted&) {
    std::fflush(stdout);
    std::fprintf(stderr,
                 "vertisim: study interrupted; cached flight tables and solved plans are kept, "
                 "run the same command again to resume\n");
    return 130;
  }
}

}  // namespace vertisim::app
