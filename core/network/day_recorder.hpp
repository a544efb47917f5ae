#pragma once
// DayRecorder: every row of the day's tables (flights, passengers, charges, events, trajectory),
// built from the state the processes leave behind. The model calls it unconditionally at each
// step of the story; without a RecordSink every call returns at once and no row is built.

#include <cstddef>
#include <span>
#include <string>
#include <vector>

#include "network/day_state.hpp"
#include "vertisim/sdk/output_sink.hpp"

namespace vertisim::network {

// Receives the rows of the run's tables (see DayRecorder::tables()).
class RecordSink {
 public:
  virtual ~RecordSink() = default;
  virtual void row(std::size_t table, std::span<const sdk::Value> values) = 0;
};

class DayRecorder {
 public:
  // The tables whose rows go to the RecordSink, in table-index order.
  static std::vector<sdk::TableSchema> tables();
  enum Table : std::size_t {
    kFlights = 0,     // one row per completed flight (touchdown), energy per phase
    kPassengers = 1,  // one row per delivered passenger
    kCharges = 2,     // one row per finished charge
    kEvents = 3,      // event log: commands, rejections, movements, holds, violations
    kTrajectory = 4,  // aircraft state changes (and flight-phase starts) with position and SoC
  };

  // `sink` may be null: then nothing is recorded.
  DayRecorder(const DayState& day, RecordSink* sink) : day_(day), sink_(sink) {}

  // Events table.
  void passenger_arrived(int passenger) {
    if (sink_) record_passenger_arrived(passenger);
  }
  void rejected(int aircraft, const std::string& reason) {
    if (sink_) event("rejected", aircraft, -1, -1, reason);
  }
  void fly(const AircraftAgent& a, int boarding) {
    if (sink_) record_fly(a, boarding);
  }
  void charge(const AircraftAgent& a) {
    if (sink_) event("charge", a.id, a.vertiport, -1, "target=" + fmt_double(a.charge_target));
  }
  void takeoff(const AircraftAgent& a) {
    if (sink_) record_takeoff(a);
  }
  void soc_below_zero(const AircraftAgent& a, const char* where) {
    if (sink_) event("soc_below_zero", a.id, a.vertiport, -1, where);
  }
  // Operations that keep an aircraft from running empty, and the safety event when they could
  // not (network/arrival_safety.cpp).
  void ground_delay(const AircraftAgent& a, double delay_s, bool timed_out) {
    if (sink_)
      event("ground_delay", a.id, a.origin, a.destination,
            "delay_s=" + fmt_double(delay_s) + (timed_out ? " released_at_limit" : ""));
  }
  void min_energy(const AircraftAgent& a, double soc) {
    if (sink_) event("minimum_energy", a.id, a.destination, -1, "soc=" + fmt_double(soc));
  }
  void diverted(const AircraftAgent& a, int from, double soc) {
    if (sink_) event("diversion", a.id, a.destination, from, "soc=" + fmt_double(soc));
  }
  void energy_exhausted(const AircraftAgent& a, const std::string& where) {
    if (sink_) event("energy_exhausted", a.id, a.destination, a.origin, where);
  }
  // The hold at the fix (trajectory and events), once the FATO is granted.
  void hold(const AircraftAgent& a, double hold_s) {
    if (sink_) record_hold(a, hold_s);
  }
  // Touchdown: a reserve violation if any, the landing event and the flight's row.
  void touchdown(const AircraftAgent& a, bool below_reserve) {
    if (sink_) record_touchdown(a, below_reserve);
  }

  // Passengers and charges tables.
  void delivered(const AircraftAgent& a, int passenger) {
    if (sink_) record_delivered(a, passenger);
  }
  void charge_finished(const AircraftAgent& a, double soc_from) {
    if (sink_) record_charge_finished(a, soc_from);
  }

  // Trajectory table: the aircraft's new ground or terminal state, and the start of each
  // en-route phase of the flight that reached its fix.
  void state(const AircraftAgent& a) {
    if (sink_ && a.activity != Activity::flying && a.activity != Activity::holding) ground(a);
  }
  void flight_phases(const AircraftAgent& a) {
    if (sink_) record_flight_phases(a);
  }

 private:
  void event(const char* type, int aircraft, int vertiport, int other, std::string detail);
  void trace(const AircraftAgent& a, const char* state, double time_s, double lat, double lon,
             double altitude_m, double soc);
  void ground(const AircraftAgent& a);
  void record_passenger_arrived(int passenger);
  void record_fly(const AircraftAgent& a, int boarding);
  void record_takeoff(const AircraftAgent& a);
  void record_hold(const AircraftAgent& a, double hold_s);
  void record_touchdown(const AircraftAgent& a, bool below_reserve);
  void record_delivered(const AircraftAgent& a, int passenger);
  void record_charge_finished(const AircraftAgent& a, double soc_from);
  void record_flight_phases(const AircraftAgent& a);

  const DayState& day_;
  RecordSink* sink_;
};

}  // namespace vertisim::network
