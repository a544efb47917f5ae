// The operations that keep an aircraft of the day simulation from flying itself empty
// (docs/architecture.md, "Operations that do not run an aircraft empty"), as air traffic control
// and operators do it:
//
// Ground delay before airborne hold. A departure whose passengers have boarded is released to
// taxi only when its destination will have a pad for it: the destination's free pads, plus the
// aircraft there already leaving (taxiing out or queued for the FATO, holding a pad they give up
// at lift-off), plus those there held on the ground for a flight to this departure's origin
// — or for a flight whose chain of held flights leads back there (they release each other: the
// exchange that keeps two, or a cycle of, full vertiports from waiting on each other for ever) —
// must outnumber the aircraft already bound for it without a pad (released departures, flights,
// holders). Checked every kGroundDelayRecheckS. With `operations.max_ground_delay` set (none by
// default), the flight is released at that limit anyway and the rules below take over in the
// air.
//
// In a plan-driven run the plan is the slot allocation: a departure commanded in the step of a
// planned flight between the same vertiports (while that step has planned departures left) —
// of the day, or of the next day flown in the drain period — holds that flight's arrival slot
// (the plan keeps the destination within its pads at the arrival step) and is not
// ground-delayed. Other departures (late ones beyond their step) follow the rule above. (A slot
// is not withdrawn when the destination runs fuller than planned: the pads in use cannot tell an
// aircraft that landed early — inside the rounding of τ — from one whose departure is late, and
// withdrawing slots for the first put plan-driven days off plan.)
//
// Minimum energy. A holder whose SoC reaches the reserve + `min_energy_margin` declares minimum
// energy: its pad request moves ahead of every normal one, and it gets the next FATO ahead of
// departures and other arrivals (minimum-energy holders among themselves in the order they
// declared, i.e. least energy first at equal hold power).
//
// Diversion. A holder still without a pad when its SoC reaches the floor — the reserve +
// `diversion_margin`: the hold cannot be absorbed above it — diverts to the nearest other
// vertiport (by flight time) that has a pad in sight and that it reaches without running empty;
// its passengers deboard there (counted as diverted). With no such vertiport it keeps holding,
// with priority.
//
// Exhaustion. If the battery still runs empty in the air (a policy that ignores the rules, a
// wind the aircraft cannot fly in), that is a recorded safety event (safety.energy_exhausted):
// the aircraft, with its passengers, leaves the day (out_of_service) and the run completes.

#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "kernel/time.hpp"
#include "network/day_simulation.hpp"

namespace vertisim::network {

using flight::FlightPhase;
using kernel::to_ticks;

bool DaySimulation::takes_plan_slot(const AircraftAgent& a) {
  if (day_.plan_slots.empty()) return false;
  const sdk::PlanningInputs& grid = day_.inputs.plan->inputs;
  const double step = std::floor(a.command_s / grid.step_s + 1e-9);
  if (!(step >= 0.0 && step < 2.0 * grid.steps)) return false;  // after the next planned day
  const bool next_day = step >= grid.steps;
  const std::size_t at =
      grid.index(a.origin, a.destination, static_cast<int>(step) - (next_day ? grid.steps : 0)) +
      (next_day ? day_.plan_slots.size() / 2 : 0);
  if (at >= day_.plan_slots.size() || day_.plan_slots[at] <= 0) return false;
  --day_.plan_slots[at];
  return true;
}

bool DaySimulation::pad_in_sight(int destination, int origin) const {
  const Vertiport& d = day_.vertiports[static_cast<std::size_t>(destination)];
  int available = d.free_pads();
  int bound = 0;
  for (const AircraftAgent& b : day_.aircraft) {
    switch (b.activity) {
      case Activity::taxi_out:
      case Activity::departure_queue:
        if (b.vertiport == destination) ++available;  // leaving: its pad frees at lift-off
        if (b.destination == destination) ++bound;
        break;
      case Activity::ground_delay:
        // The exchange: it is held for a flight that would go when this one goes.
        if (b.vertiport == destination && origin >= 0 &&
            held_chain_reaches(b.destination, origin, day_.vertiport_count() - 2))
          ++available;
        break;
      case Activity::takeoff:
      case Activity::flying:
      case Activity::holding:
        if (b.destination == destination && b.pad_at != destination) ++bound;
        break;
      default: break;
    }
  }
  return available > bound;
}

// True when `from` is `to`, or an aircraft at `from` is held on the ground for a flight whose
// chain of held flights (at most `hops` more) reaches `to`: a cycle of full vertiports whose
// held departures free each other's pads when they go together.
bool DaySimulation::held_chain_reaches(int from, int to, int hops) const {
  if (from == to) return true;
  if (hops <= 0) return false;
  for (const AircraftAgent& b : day_.aircraft) {
    if (b.activity == Activity::ground_delay && b.vertiport == from &&
        held_chain_reaches(b.destination, to, hops - 1))
      return true;
  }
  return false;
}

void DaySimulation::end_ground_delay(AircraftAgent& a, double since_s, bool at_limit) {
  DayCounters& count = day_.counters;
  const double delay = day_.now_s() - since_s;
  ++count.ground_delays;
  count.ground_delay_s += delay;
  if (at_limit) ++count.ground_delay_timeouts;
  recorder_.ground_delay(a, delay, at_limit);
}

// At the fix, when the aircraft has to wait: the times its SoC, drawn down by the hold power,
// reaches the minimum-energy, diversion and empty points. Each event acts only if the aircraft
// is still holding on this flight.
void DaySimulation::watch_energy(AircraftAgent& a) {
  a.energy_watched = true;
  const double cap = day_.inputs.aircraft.battery_capacity_j;
  const double reserve = day_.inputs.aircraft.reserve_soc;
  const OperationsSpec& ops = day_.inputs.operations;
  const bool draws = a.hold_power_w > 0.0 && cap > 0.0;
  // Below the reserve already, or where holding will take it there soon.
  if (a.soc < reserve - kSocTolerance || (draws && a.soc <= reserve + ops.min_energy_margin))
    declare_min_energy(a);
  if (!draws) return;  // holding draws nothing
  const double now = day_.now_s();
  const auto when = [&](double soc_left) {
    return to_ticks(now + std::max(0.0, a.soc - soc_left) * cap / a.hold_power_w);
  };
  const int id = a.id;
  const double fix_s = a.fix_s;  // identifies this hold (a diversion holds again, later)
  const auto still_holding = [this, id, fix_s]() -> AircraftAgent* {
    AircraftAgent& b = day_.agent(id);
    const bool waiting = b.waiting == Waiting::pad || b.waiting == Waiting::fato;
    return b.fix_s == fix_s && b.activity == Activity::holding && waiting ? &b : nullptr;
  };
  if (!a.min_energy) {
    day_.sim.schedule_at(when(reserve + ops.min_energy_margin), [this, still_holding] {
      if (AircraftAgent* b = still_holding()) declare_min_energy(*b);
    });
  }
  day_.sim.schedule_at(when(reserve + ops.diversion_margin), [this, still_holding] {
    if (AircraftAgent* b = still_holding(); b && b->waiting == Waiting::pad) consider_diversion(*b);
  });
  day_.sim.schedule_at(when(0.0), [this, still_holding] {
    if (AircraftAgent* b = still_holding()) exhaust(*b, 0.0, "holding at the approach fix");
  });
}

void DaySimulation::declare_min_energy(AircraftAgent& a) {
  if (a.min_energy) return;
  a.min_energy = true;
  ++day_.counters.min_energy_priorities;
  Vertiport& d = day_.port(a.destination);
  if (a.waiting == Waiting::pad && a.pad_request.valid())
    d.pads->reprioritize(a.pad_request, kMinEnergyPriority);
  else if (a.waiting == Waiting::fato && a.fato_request.valid())
    d.fato->reprioritize(a.fato_request, d.fato_priority_arrival - 1);
  recorder_.min_energy(a, day_.soc_now(a));
}

// The leg from the fix of a's destination to vertiport v, already airborne (no hover climb).
FlightLeg DaySimulation::alternate_leg(const AircraftAgent& a, int v) const {
  FlightLeg l = day_.leg(a.destination, v, static_cast<int>(a.on_board.size()), day_.now_s());
  l.energy_j -= l.energy(FlightPhase::hover_climb);
  l.duration_s -= l.duration(FlightPhase::hover_climb);
  l.phase_energy_j[flight::phase_index(FlightPhase::hover_climb)] = 0.0;
  l.phase_duration_s[flight::phase_index(FlightPhase::hover_climb)] = 0.0;
  l.soc_used = l.energy_j / day_.inputs.aircraft.battery_capacity_j;
  return l;
}

// The hold so far is settled; with an alternate that has a pad in sight and is reached without
// running empty, the pad request is withdrawn (which ends the arrival process) and a diversion
// flight starts.
void DaySimulation::consider_diversion(AircraftAgent& a) {
  const double now = day_.now_s();
  const double soc = day_.soc_now(a);
  int best = -1;
  FlightLeg best_leg;
  for (int v = 0; v < day_.vertiport_count(); ++v) {
    if (v == a.destination || !day_.port(v).pads || !pad_in_sight(v, -1)) continue;
    const FlightLeg l = alternate_leg(a, v);
    if (soc - l.soc_used < 0.0) continue;
    if (best < 0 || l.duration_s < best_leg.duration_s) best = v, best_leg = l;
  }
  if (best < 0) return;  // nowhere to go: it keeps holding, with priority
  Vertiport& d = day_.port(a.destination);
  if (!d.pads->withdraw(a.pad_request)) return;  // a pad was granted in this tick after all
  DayCounters& count = day_.counters;
  end_hold(a);
  // The flight so far counts as flown energy; the diversion is a leg of its own.
  for (std::size_t k = 0; k < kPhases; ++k) count.phase_energy_j[k] += a.leg.phase_energy_j[k];
  count.hold_energy_j += a.hold_energy_j;
  count.delay_energy_j += a.delay_energy_j;
  count.flight_energy_j += a.leg.energy_j + a.hold_energy_j + a.delay_energy_j;
  ++count.diversions;
  recorder_.diverted(a, best, soc);
  spdlog::warn("t={:.0f}s aircraft {} diverts from {} to {} with SoC {:.4f}", now, a.id,
               day_.port_id(a.destination), day_.port_id(best), soc);
  a.diverted = true;
  a.diverted_from = a.destination;
  a.origin = a.destination;
  a.destination = best;
  a.leg = best_leg;
  a.liftoff_s = now;
  a.soc_liftoff = a.soc;
  a.airspace_delay_s = 0.0;
  a.delay_energy_j = 0.0;
  a.hold_energy_j = 0.0;
  a.waiting = Waiting::none;
  a.pad_request = {};
  set_activity(a, Activity::flying);
  kernel::start(diversion(a.id));
}

// The diversion flight to the alternate's approach fix, then the usual arrival there.
kernel::Process DaySimulation::diversion(int id) {
  AircraftAgent& a = day_.agent(id);
  co_await day_.sim.delay(to_ticks(a.leg.duration_s - a.leg.duration(FlightPhase::hover_descent)));
  kernel::start(arrival(id));
}

// The battery ran empty in the air: the safety event, and the aircraft leaves the day with its
// passengers. Requests it waits for are withdrawn (ending its process); a pad it was assigned
// is given back.
void DaySimulation::exhaust(AircraftAgent& a, double soc, const std::string& where) {
  Vertiport& d = day_.port(a.destination);
  if (a.waiting == Waiting::pad && !d.pads->withdraw(a.pad_request)) return;  // granted now
  if (a.waiting == Waiting::fato && !d.fato->withdraw(a.fato_request)) return;
  if (a.pad_at >= 0) {
    day_.port(a.pad_at).pads->release();
    a.pad_at = -1;
  }
  const double now = day_.now_s();
  if (a.activity == Activity::holding) {
    const double hold = now - a.fix_s;
    a.hold_energy_j = a.hold_power_w * hold;
    day_.counters.hold_s += hold;
    day_.counters.hold_energy_j += a.hold_energy_j;
  }
  ++day_.counters.energy_exhausted;
  spdlog::warn(
      "t={:.0f}s aircraft {} ran out of energy {} (SoC {:.4f}), with {} passengers: it "
      "leaves the day",
      now, a.id, where, soc, a.on_board.size());
  a.soc = 0.0;
  a.waiting = Waiting::none;
  a.pad_request = {};
  a.fato_request = {};
  a.vertiport = -1;
  recorder_.energy_exhausted(
      a, where + ", short by " + fmt_double(std::max(0.0, -soc)) + " of capacity");
  set_activity(a, Activity::out_of_service);
}

}  // namespace vertisim::network
