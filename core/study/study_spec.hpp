#pragma once
// The study file: what `vertisim study` computes (docs/study.md has the method, and
// docs/scenario-reference.md every key). Quantities take units as strings, as in scenarios.
//
//   name: study-monterey          required; [A-Za-z0-9_.-]+
//   description: "..."           optional
//   scenario: monterey.yaml       required: the base scenario (relative to this file): the
//                                 network, aircraft, charger, demand, operations and the
//                                 optimizer-driven dispatch every plan is flown with
//   routes:
//     origin: A                   the vertiport that stays where it is (default A)
//     destination: B              the vertiport moved along the course (default B)
//     course: 13 deg              initial great-circle course from the origin
//     distances: {from: 20 mi, to: 150 mi, step: 10 mi}   or a list: [20 mi, 80 mi]
//   wind: {plugin: wind.synthetic, params: {...}}   a normal wind plugin block; it replaces the
//                                 base scenario's; its time 0 is the period's start
//   dispatch: {plugin: dispatch.optimized}   the plan-driven policy that flies every plan
//                                 (default dispatch.optimized; replaces the scenario's)
//   period: {start: 2015-01-01, end: 2020-01-01}    UTC midnights, end exclusive
//   departures: {step: 1 h, passengers: 4}          the flight table's grid (a divisor of a day)
//   clustering: {clusters: 8, max_clusters: 12, threshold: 70 %, restarts: 10, seed: 1}
//                                 clusters: a number, or auto (the smallest k of the elbow
//                                 table whose explained variation reaches the threshold)
//   planning: {step: 5 min, soc_levels: 32, time_limit: 300 s}
//   demand: {day: 2019-01-01}     the day whose realisation of the demand plugin every cell
//                                 plans and flies (fixed, so that cells differ by wind only)
//   validation: {sample_days: 100, seed: 1, zero_spill_share: 95 %}
//                                 sample_days: 0 flies every day of the period
//   figures: {focus_distance: 80 mi, draw: true}
//   jobs: 0                       planner processes at a time (0: every core)
//   outputs: {dir: out/<name>, cache: <dir>/cache}   relative to the working directory
//
// Errors are sdk::ParamError "<file>:<line>:<col>: <key.path>: ...", as for scenarios.

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "config/scenario.hpp"
#include "vertisim/sdk/params.hpp"

namespace vertisim::study {

struct ClusteringSpec {
  int clusters = 8;  // 0: auto
  int max_clusters = 12;
  double threshold = 0.70;
  int restarts = 10;
  std::uint64_t seed = 1;
};

struct StudyPlanning {
  double step_s = 300.0;
  int soc_levels = 32;
  double time_limit_s = 300.0;
};

struct ValidationSpec {
  int sample_days = 100;  // 0: every day of the period
  std::uint64_t seed = 1;
  double zero_spill_share = 0.95;
};

struct StudySpec {
  std::string name, description;
  std::filesystem::path source_file;    // absolute
  std::filesystem::path given_file;     // as the user named it (what study.sqlite records)
  std::filesystem::path scenario_file;  // absolute
  // The base scenario with the study's wind block in plugins.wind, start = period start and
  // horizon 24 h: the tree every cell's scenario is made from (parse_scenario checked it).
  sdk::ParamNode scenario_document;
  config::Scenario base;  // scenario_document, parsed

  std::string origin = "A", destination = "B";
  int origin_index = 0, destination_index = 1;
  double course_rad = 0.0;
  std::vector<double> distances_m;  // ascending, distinct

  std::int64_t period_start_unix_s = 0;
  std::int64_t period_end_unix_s = 0;
  double departure_step_s = 3600.0;
  int passengers = 4;
  std::int64_t demand_day_unix_s = 0;

  ClusteringSpec clustering;
  StudyPlanning planning;
  ValidationSpec validation;
  double focus_distance_m = 80.0 * 1609.344;
  bool draw_figures = true;
  unsigned jobs = 0;
  std::filesystem::path output_dir, cache_dir;

  int days() const { return static_cast<int>((period_end_unix_s - period_start_unix_s) / 86400); }
  int slots_per_day() const { return static_cast<int>(std::lround(86400.0 / departure_step_s)); }
};

// Reads `file`, applies `overrides` ("key.path=value", as for scenarios) in order, validates the
// study and its base scenario.
StudySpec load_study(const std::filesystem::path& file,
                     const std::vector<std::string>& overrides = {});

// The base scenario's tree with the destination at `distance_m` along the course (its position
// written out, so the tree stands alone), `start_unix_s` as its start.
// Its name and description name the study and the distance (cell_description).
sdk::ParamNode cell_document(const StudySpec& study, double distance_m, std::int64_t start_unix_s);

// "study-monterey: A and B 120 miles apart on the 13 deg course", and with a cluster
// ", the plan of wind cluster 3 (tau and kappa from the cluster's centroid)".
std::string cell_description(const StudySpec& study, double distance_m, int cluster = -1);

}  // namespace vertisim::study
