// The end-of-run audit of DaySimulation: conservation of aircraft and passengers, SoC never below
// zero, and every resource unit held by exactly the aircraft (or separation timers) whose state
// says they hold it.

#include <cmath>
#include <numeric>
#include <string>

#include "network/day_state.hpp"

namespace vertisim::network {

AuditResult audit(const DayState& day) {
  const DayCounters& count = day.counters;
  AuditResult r;
  auto fail = [&](std::string what) {
    r.passed = false;
    r.failures.push_back(std::move(what));
  };
  const int n = static_cast<int>(day.vertiports.size());
  const auto name = [](const AircraftAgent& a) { return "aircraft " + std::to_string(a.id); };

  // ---- aircraft: each exactly once, on the ground at one vertiport or in the air.
  const long long fleet = !day.inputs.fleet.aircraft
                              ? std::accumulate(day.inputs.fleet.aircraft_per_vertiport.begin(),
                                                day.inputs.fleet.aircraft_per_vertiport.end(), 0LL)
                              : static_cast<long long>(day.inputs.fleet.aircraft->size());
  if (static_cast<long long>(day.aircraft.size()) != fleet) {
    fail("aircraft not conserved: fleet " + std::to_string(fleet) + ", simulated " +
         std::to_string(day.aircraft.size()));
  }
  std::vector<int> on_ground(static_cast<std::size_t>(n), 0);
  for (std::size_t k = 0; k < day.aircraft.size(); ++k) {
    const AircraftAgent& a = day.aircraft[k];
    if (a.id != static_cast<int>(k)) fail(name(a) + " stored at index " + std::to_string(k));
    const Activity s = a.activity;
    const std::string state = std::string(" is ") + to_string(s);
    if (on_pad(s)) {
      if (a.vertiport < 0 || a.vertiport >= n) {
        fail(name(a) + state + " but at no vertiport");
        continue;
      }
      ++on_ground[static_cast<std::size_t>(a.vertiport)];
      if (a.pad_at != a.vertiport)
        fail(name(a) + state + " at " + day.port_id(a.vertiport) + " without a pad there");
      if (a.fato_at != -1) fail(name(a) + state + " but holds a FATO");
    } else if (s == Activity::takeoff || s == Activity::landing) {
      const int at = s == Activity::takeoff ? a.origin : a.destination;
      if (a.vertiport != at || a.fato_at != at)
        fail(name(a) + state + " but not on the FATO of " + day.port_id(at));
      if (s == Activity::takeoff && a.pad_at != -1)
        fail(name(a) + state + " but still holds a pad");
      if (s == Activity::landing && a.pad_at != a.destination)
        fail(name(a) + state + " without a pad assigned at " + day.port_id(a.destination));
    } else {  // flying, holding
      if (a.vertiport != -1) fail(name(a) + state + " but placed at " + day.port_id(a.vertiport));
      if (a.fato_at != -1) fail(name(a) + state + " but holds a FATO");
      if (s == Activity::flying && a.pad_at != -1) fail(name(a) + state + " but holds a pad");
      if (s == Activity::holding && a.pad_at != -1 && a.pad_at != a.destination)
        fail(name(a) + state + " with a pad at " + day.port_id(a.pad_at) + ", not its destination");
    }
    if (a.charger_at != -1 && (s != Activity::charging || a.charger_at != a.vertiport))
      fail(name(a) + state + " but holds a charger at " + day.port_id(a.charger_at));
    if (s == Activity::charging && a.charger_at != a.vertiport)
      fail(name(a) + state + " without a charger");
    const bool moving =
        !(s == Activity::idle || s == Activity::charge_queue || s == Activity::charging);
    if (moving && (a.destination < 0 || a.destination >= n || a.origin < 0 || a.origin >= n))
      fail(name(a) + state + " without a valid origin and destination");
    if (!moving && a.destination != -1) fail(name(a) + state + " but has a destination");
    if (!moving && !a.on_board.empty()) fail(name(a) + state + " with passengers on board");
  }
  for (int v = 0; v < n; ++v) {
    const int pads = day.inputs.network.vertiports[static_cast<std::size_t>(v)].parking_pads;
    if (on_ground[static_cast<std::size_t>(v)] > pads) {
      fail("vertiport " + day.port_id(v) + ": " +
           std::to_string(on_ground[static_cast<std::size_t>(v)]) + " aircraft on the ground but " +
           std::to_string(pads) + " parking pads");
    }
  }

  // ---- SoC: never below zero (at any settled point of the run), and finite now.
  if (!(count.min_soc_seen >= 0.0))
    fail("an aircraft's SoC fell to " + std::to_string(count.min_soc_seen) + ", below zero");
  for (const AircraftAgent& a : day.aircraft) {
    if (!std::isfinite(a.soc) || a.soc < 0.0 || a.soc > 1.0 + 1e-9)
      fail(name(a) + " has SoC " + std::to_string(a.soc) + " outside [0, 1]");
  }

  // ---- passengers: arrived = delivered + waiting + on board, and each in exactly one place.
  std::size_t arrived = 0, delivered = 0, waiting = 0, boarded = 0;
  for (const PassengerAgent& p : day.passengers) {
    switch (p.status) {
      case PassengerStatus::expected: break;
      case PassengerStatus::waiting: ++arrived, ++waiting; break;
      case PassengerStatus::on_board: ++arrived, ++boarded; break;
      case PassengerStatus::delivered: ++arrived, ++delivered; break;
    }
  }
  std::size_t queued = 0;
  for (int o = 0; o < n; ++o) {
    for (int d = 0; d < n; ++d) {
      for (int id : day.queue(o, d)) {
        ++queued;
        const PassengerAgent& p = day.passengers[static_cast<std::size_t>(id)];
        if (p.status != PassengerStatus::waiting || p.request.origin != o ||
            p.request.destination != d)
          fail("passenger " + std::to_string(id) + " in the wrong waiting room or not waiting");
      }
    }
  }
  std::size_t carried = 0;
  for (const AircraftAgent& a : day.aircraft) {
    carried += a.on_board.size();
    for (int id : a.on_board) {
      const PassengerAgent& p = day.passengers[static_cast<std::size_t>(id)];
      if (p.status != PassengerStatus::on_board || p.aircraft != a.id)
        fail("passenger " + std::to_string(id) + " on board " + name(a) + " but not recorded so");
    }
  }
  if (arrived != count.passengers_arrived || arrived != delivered + queued + carried ||
      waiting != queued || boarded != carried) {
    fail("passengers not conserved: arrived " + std::to_string(count.passengers_arrived) +
         " (status " + std::to_string(arrived) + ") != delivered " + std::to_string(delivered) +
         " + waiting " + std::to_string(queued) + " (status " + std::to_string(waiting) +
         ") + on board " + std::to_string(carried) + " (status " + std::to_string(boarded) + ")");
  }

  // ---- resources: units in use = holders in the matching state; queues = waiters.
  for (int v = 0; v < n; ++v) {
    const Vertiport& port = day.vertiports[static_cast<std::size_t>(v)];
    int pad_holders = 0, pad_waiters = 0, fato_holders = 0, fato_waiters = 0, charger_holders = 0,
        charger_waiters = 0;
    for (const AircraftAgent& a : day.aircraft) {
      if (a.pad_at == v) ++pad_holders;
      if (a.fato_at == v) ++fato_holders;
      if (a.charger_at == v) ++charger_holders;
      if (a.waiting == Waiting::pad && a.destination == v) ++pad_waiters;
      if (a.waiting == Waiting::fato &&
          ((a.activity == Activity::departure_queue && a.origin == v) ||
           (a.activity == Activity::holding && a.destination == v)))
        ++fato_waiters;
      if (a.waiting == Waiting::charger && a.vertiport == v) ++charger_waiters;
      if (a.waiting == Waiting::charger && a.activity != Activity::charge_queue)
        fail(name(a) + " waits for a charger but is " + to_string(a.activity));
      if (a.waiting == Waiting::pad && a.activity != Activity::holding)
        fail(name(a) + " waits for a pad but is " + to_string(a.activity));
    }
    const auto check = [&](const kernel::Resource* res, const char* what, int holders,
                           int waiters) {
      const int in_use = res ? res->in_use() : 0;
      const auto queue_length = static_cast<int>(res ? res->queue_length() : 0);
      if (in_use != holders) {
        fail(std::string(what) + " at " + day.port_id(v) + ": " + std::to_string(in_use) +
             " in use but " + std::to_string(holders) + " held by aircraft in that state");
      }
      if (queue_length != waiters) {
        fail(std::string(what) + " at " + day.port_id(v) + ": " + std::to_string(queue_length) +
             " requests queued but " + std::to_string(waiters) + " aircraft waiting");
      }
    };
    check(port.pads.get(), "parking pads", pad_holders, pad_waiters);
    check(port.fato.get(), "FATO", fato_holders + port.fato_in_separation, fato_waiters);
    check(port.chargers.get(), "chargers", charger_holders, charger_waiters);
    if (port.fato_in_separation < 0)
      fail("FATO at " + day.port_id(v) + ": negative separation count");
  }
  day.airspace.held(day.now_s(), [&](int o, int d, int segment, int id, double leaves_s) {
    const bool ok = id >= 0 && id < day.aircraft_count() &&
                    (day.aircraft[static_cast<std::size_t>(id)].activity == Activity::flying ||
                     day.aircraft[static_cast<std::size_t>(id)].activity == Activity::takeoff) &&
                    day.aircraft[static_cast<std::size_t>(id)].origin == o &&
                    day.aircraft[static_cast<std::size_t>(id)].destination == d;
    if (!ok) {
      fail("airspace " + day.port_id(o) + "->" + day.port_id(d) + " segment " +
           std::to_string(segment) + " held until " + std::to_string(leaves_s) + " s by aircraft " +
           std::to_string(id) + ", which is not flying that route");
    }
  });

  // ---- flights: every one started either landed, is still under way, or ended when its
  // aircraft's battery ran empty in the air.
  std::size_t under_way = 0, ended = 0;
  for (const AircraftAgent& a : day.aircraft) {
    if (a.activity == Activity::takeoff || a.activity == Activity::flying ||
        a.activity == Activity::holding || a.activity == Activity::landing)
      ++under_way;
    if (a.activity == Activity::out_of_service) ++ended;
  }
  if (ended != count.energy_exhausted)
    fail(std::to_string(ended) + " aircraft out of service, " +
         std::to_string(count.energy_exhausted) + " energy exhaustions recorded");
  if (count.flights_started != count.flights_completed + under_way + ended) {
    fail("flights not conserved: " + std::to_string(count.flights_started) + " took off, " +
         std::to_string(count.flights_completed) + " landed, " + std::to_string(under_way) +
         " under way, " + std::to_string(ended) + " ended out of service");
  }
  return r;
}

}  // namespace vertisim::network
