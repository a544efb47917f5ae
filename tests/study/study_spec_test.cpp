// The study file (scenarios/study-monterey.yaml and its errors) and the flight-table cache key.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "study/flight_days.hpp"
#include "study/study_spec.hpp"

namespace {

using vertisim::study::load_study;
using vertisim::study::StudySpec;

const std::string kStudy = std::string(VERTISIM_SOURCE_DIR) + "/scenarios/study-monterey.yaml";
constexpr double kMile = 1609.344;

std::string error_of(const std::vector<std::string>& overrides) {
  try {
    load_study(kStudy, overrides);
  } catch (const vertisim::sdk::ParamError& e) {
    return e.what();
  }
  return "";
}

std::string key_of(const std::vector<std::string>& overrides, double distance_mi = 80) {
  const StudySpec s = load_study(kStudy, overrides);
  return vertisim::study::flights_key(s, distance_mi * kMile, "1.0.0", "1.0.0");
}

TEST(StudySpec, TheShippedStudyIsThePapers) {
  const StudySpec s = load_study(kStudy);
  EXPECT_EQ(s.name, "study-monterey");
  ASSERT_EQ(s.distances_m.size(), 14u);
  EXPECT_NEAR(s.distances_m.front(), 20 * kMile, 1e-6);
  EXPECT_NEAR(s.distances_m.back(), 150 * kMile, 1e-6);
  EXPECT_EQ(s.days(), 1826);  // 2015-01-01 .. 2019-12-31
  EXPECT_EQ(s.slots_per_day(), 24);
  EXPECT_EQ(s.clustering.clusters, 8);
  EXPECT_EQ(s.planning.soc_levels, 32);
  EXPECT_DOUBLE_EQ(s.planning.step_s, 300.0);
  EXPECT_EQ(s.base.wind.name, "wind.synthetic");
  EXPECT_EQ(s.base.dispatch.name, "dispatch.optimized");  // the base scenario's on_demand replaced
  EXPECT_EQ(s.origin_index, 0);
  EXPECT_EQ(s.destination_index, 1);
}

TEST(StudySpec, ClustersAutoAndDistanceLists) {
  const StudySpec s =
      load_study(kStudy, {"clustering.clusters=auto", "routes.distances=[5 mi, 120 mi, 40 mi]"});
  EXPECT_EQ(s.clustering.clusters, 0);
  ASSERT_EQ(s.distances_m.size(), 3u);
  EXPECT_NEAR(s.distances_m[1], 40 * kMile, 1e-6);  // sorted
}

TEST(StudySpec, ErrorsNameTheKeyAndSuggest) {
  const std::string typo = error_of({"clustering.clusterz=3"});
  EXPECT_NE(typo.find("clustering.clusterz"), std::string::npos) << typo;
  EXPECT_NE(typo.find("clusters"), std::string::npos) << typo;
  const std::string period = error_of({"period.end=2014-01-01"});
  EXPECT_NE(period.find("period.end"), std::string::npos) << period;
  const std::string midnight = error_of({"period.start=2015-01-01T06:00:00Z"});
  EXPECT_NE(midnight.find("midnight"), std::string::npos) << midnight;
  const std::string step = error_of({"departures.step=7 h"});
  EXPECT_NE(step.find("divide a day"), std::string::npos) << step;
  const std::string twice = error_of({"routes.distances=[20 mi, 20 mi]"});
  EXPECT_NE(twice.find("twice"), std::string::npos) << twice;
  const std::string vertiport = error_of({"routes.destination=C"});
  EXPECT_NE(vertiport.find("no vertiport 'C'"), std::string::npos) << vertiport;
  // Errors inside the wind block are the base scenario's checks, located in the study file.
  const std::string wind = error_of({"wind.plugin=aircraft.lift_cruise"});
  EXPECT_NE(wind.find("plugins.wind"), std::string::npos) << wind;
}

TEST(StudySpec, FlightKeyChangesWithWhatDeterminesTheFlightsOnly) {
  const std::string base = key_of({});
  EXPECT_EQ(base.size(), 16u);
  EXPECT_EQ(key_of({}), base);  // stable
  // Clustering, planning, validation, figures and jobs do not change the flights.
  for (const char* same : {"clustering.clusters=3", "planning.soc_levels=8", "planning.step=10 min",
                           "validation.sample_days=5", "jobs=1", "figures.focus_distance=40 mi",
                           "demand.day=2019-07-01"})
    EXPECT_EQ(key_of({same}), base) << same;
  // Everything that determines a flight does.
  for (const char* differs :
       {"wind.params.mean_speed=30 mph", "wind.plugin=wind.calm", "period.end=2019-01-01",
        "period.start=2015-01-02", "departures.step=30 min", "departures.passengers=2",
        "routes.course=20 deg"})
    EXPECT_NE(key_of({differs}), base) << differs;
  EXPECT_NE(key_of({}, 90), base);
}

TEST(StudySpec, PluginVersionsAndAircraftParametersChangeTheKey) {
  StudySpec s = load_study(kStudy);
  const auto a = vertisim::study::flights_key(s, 80 * kMile, "1.0.0", "1.0.0");
  EXPECT_NE(vertisim::study::flights_key(s, 80 * kMile, "1.0.1", "1.0.0"), a);
  EXPECT_NE(vertisim::study::flights_key(s, 80 * kMile, "1.0.0", "1.0.1"), a);
  s.base.aircraft.params.set("battery_capacity", vertisim::sdk::ParamNode::make_scalar("150 kWh"));
  EXPECT_NE(vertisim::study::flights_key(s, 80 * kMile, "1.0.0", "1.0.0"), a);
}

// A cell's scenario describes its own distance (and, for a plan, its cluster), not the base
// scenario's 80 miles.
TEST(StudySpec, ACellDescribesItsOwnDistance) {
  const StudySpec s = load_study(kStudy);
  const vertisim::sdk::ParamNode doc =
      vertisim::study::cell_document(s, 120 * kMile, s.demand_day_unix_s);
  const vertisim::sdk::ParamNode* description = doc.find("description");
  ASSERT_NE(description, nullptr);
  EXPECT_EQ(description->scalar, "study-monterey: A and B 120 miles apart on the 13 deg course");
  EXPECT_EQ(doc.find("name")->scalar, "study-monterey-120mi");
  EXPECT_EQ(vertisim::study::cell_description(s, 20 * kMile, 3),
            "study-monterey: A and B 20 miles apart on the 13 deg course, the plan of wind "
            "cluster 3 (tau and kappa from the cluster's centroid)");
}

}  // namespace
