#pragma once
// EngineFlights: the day simulation's FlightCalculator on the flight engine (core/flight): the
// seven-phase profile along the great-circle route of each directed vertiport pair, the wind
// model and the aircraft model's power per phase (passenger mass added per seat).
//
// Legs are cached per (pair, passengers, departure time quantum): the engine flies the flight
// departing at the start of the quantum (default 60 s), i.e. within one quantum the wind an
// aircraft meets along its route is taken to be the same. A quantum of 0 flies every call at
// its exact time (no cache).
//
// Holding: the power of sdk::FlightPhase::hold from the aircraft model, hovering (V_v = 0) at the
// hover fix (the profile's hover-climb height above the vertiport, ISA density there) with a
// true airspeed equal to the wind speed at the fix at that time.
//
// Errors: exceptions of the wind and aircraft models propagate (the app hands in plugins
// wrapped so that their exceptions name them); a hold power the aircraft model returns negative
// or NaN is a std::runtime_error naming `models_label` (e.g. "wind.constant or
// aircraft.lift_cruise") when it is not empty.

#include <cstdint>
#include <memory>
#include <string>
#include <unordered_map>
#include <vector>

#include "flight/flight_engine.hpp"
#include "network/flight_model.hpp"
#include "vertisim/sdk/network.hpp"
#include "vertisim/sdk/wind_model.hpp"

namespace vertisim::network {

class EngineFlights {
 public:
  // Builds one FlightPlan per directed pair; throws std::runtime_error naming the pair when the
  // profile does not fit a route. The models must outlive this object.
  EngineFlights(const sdk::NetworkInfo& network, const flight::ProfileSpec& profile,
                const sdk::WindModel& wind, const sdk::AircraftModel& aircraft,
                std::string models_label = {}, double time_quantum_s = 60.0);

  FlightLeg leg(int origin, int destination, int passengers, double departure_s);
  double hold_power_w(int vertiport, int passengers, double time_s) const;
  // A calculator calling this object (which must outlive it).
  FlightCalculator calculator();

  const flight::FlightPlan& plan(int origin, int destination) const;
  double waypoint_spacing_m() const { return profile_.waypoint_spacing_m; }
  std::uint64_t engine_runs() const { return runs_; }
  std::uint64_t cache_hits() const { return hits_; }

 private:
  std::size_t n_ = 0;
  std::vector<sdk::GeoPoint> positions_;
  flight::ProfileSpec profile_;
  const sdk::WindModel& wind_;
  const sdk::AircraftModel& aircraft_;
  std::string label_;
  double quantum_s_ = 60.0;
  sdk::AircraftSpec spec_;
  double fix_density_ = 1.225;
  std::vector<std::unique_ptr<flight::FlightPlan>> plans_;  // [origin * n + destination]
  flight::FlightResult scratch_;
  std::unordered_map<std::uint64_t, FlightLeg> cache_;
  std::uint64_t runs_ = 0;
  std::uint64_t hits_ = 0;
};

}  // namespace vertisim::network
