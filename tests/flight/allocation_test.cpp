// The flight engine's fast path allocates nothing per flight once its result buffer exists.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>
#include <sstream>

#include "flight/flight_engine.hpp"
#include "gridded_wind.hpp"
#include "lift_cruise.hpp"
#include "test_support.hpp"
#include "wind_csv.hpp"

namespace {
std::atomic<long> g_allocations{0};
}

void* operator new(std::size_t n) {
  ++g_allocations;
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept {
  std::free(p);
}
void operator delete(void* p, std::size_t) noexcept {
  std::free(p);
}

namespace vertisim::flight {
namespace {

TEST(FlightAllocation, FastPathAllocatesNothingPerFlight) {
  std::istringstream csv(
      "time,lat,lon,speed,direction\n"
      "0,36.5,-122,10,226\n0,36.5,-121,12,230\n0,38,-122,14,220\n0,38,-121,9,200\n"
      "3600,36.5,-122,11,226\n3600,36.5,-121,13,230\n3600,38,-122,15,220\n3600,38,-121,8,200\n");
  const plugins::GriddedWind wind(plugins::windfield::read_wind_csv(csv, "test"), 0.0);
  const plugins::LiftCruiseAircraft aircraft;
  ProfileSpec p;
  p.close_altitude_budget();
  const FlightPlan plan(Route(test::kMonterey, test::study_b(80)), p);
  FlightResult result;
  FlightConditions c;
  fly(plan, c, wind, aircraft, result);  // warm-up
  const long before = g_allocations.load();
  double energy = 0.0;
  for (int i = 0; i < 100; ++i) {
    c.departure_time_s = 36.0 * i;
    fly(plan, c, wind, aircraft, result);
    energy += result.energy_j;
  }
  EXPECT_EQ(g_allocations.load() - before, 0);
  EXPECT_GT(energy, 0.0);
  // With a trajectory the buffer grows once, then is reused.
  c.want_trajectory = true;
  fly(plan, c, wind, aircraft, result);
  const long with_trajectory = g_allocations.load();
  fly(plan, c, wind, aircraft, result);
  EXPECT_EQ(g_allocations.load() - with_trajectory, 0);
}

}  // namespace
}  // namespace vertisim::flight
