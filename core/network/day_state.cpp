#include "network/day_state.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace vertisim::network {

using flight::FlightPhase;

std::string fmt_double(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

DayState::DayState(DayInputs in, const sdk::ChargerModel& charger_model, FlightCalculator calc)
    : inputs(std::move(in)),
      charger(charger_model),
      flights(std::move(calc)),
      airspace(static_cast<int>(inputs.network.vertiports.size()), inputs.airspace) {
  if (!flights.leg) throw std::invalid_argument("DaySimulation: the flight calculator is empty");
  const std::size_t n = inputs.network.vertiports.size();
  vertiports.reserve(n);
  for (std::size_t v = 0; v < n; ++v) {
    const VertiportLayout& layout = v < inputs.layouts.size() ? inputs.layouts[v] : inputs.layout;
    vertiports.emplace_back(sim, inputs.network.vertiports[v], layout,
                            inputs.operations.arrivals_first);
  }
  queues.resize(n * n);
}

const std::string& DayState::port_id(int v) const {
  static const std::string none;
  if (v < 0 || v >= static_cast<int>(inputs.network.vertiports.size())) return none;
  return inputs.network.vertiports[static_cast<std::size_t>(v)].id;
}

FlightLeg DayState::leg(int origin, int destination, int passengers, double departure_s) const {
  FlightLeg l = flights.leg(origin, destination, passengers, departure_s);
  bool ok = std::isfinite(l.soc_used) && std::isfinite(l.energy_j) && l.energy_j >= 0.0;
  for (std::size_t k = 0; k < kPhases; ++k) {
    ok = ok && std::isfinite(l.phase_duration_s[k]) && l.phase_duration_s[k] >= 0.0 &&
         std::isfinite(l.phase_energy_j[k]) && l.phase_energy_j[k] >= 0.0;
  }
  if (!ok) {
    throw std::runtime_error("flight calculator returned an invalid leg " + port_id(origin) +
                             " -> " + port_id(destination) + " at " + fmt_double(departure_s) +
                             " s: negative or non-finite duration or energy");
  }
  return l;
}

namespace {

// The plan's level of a SoC value: the highest level whose SoC it holds (within rounding).
int level_of(const sdk::PlanningInputs& in, double soc) {
  if (soc >= 1.0 - 1e-9) return in.soc_levels;
  const double k = std::floor((soc - in.reserve_soc) / in.level_soc + 1e-6);
  return static_cast<int>(std::clamp(k, 0.0, static_cast<double>(in.soc_levels)));
}

}  // namespace

FlightLeg DayState::flight_leg(int origin, int destination, int passengers, double command_s,
                               double liftoff_s) const {
  FlightLeg l = leg(origin, destination, passengers, liftoff_s);
  if (!replaying()) return l;
  const sdk::PlanningInputs& in = inputs.plan->inputs;
  const long long step =
      static_cast<long long>(std::floor(command_s / in.step_s + 1e-9)) % std::max(1, in.steps);
  const std::size_t cell = in.index(origin, destination, static_cast<int>(step));
  if (cell >= in.flight_steps.size()) return l;
  // The leg starts at the real lift-off, or — asked at the command — after the boarding and
  // the taxi out; it leaves the taxi in and the deboarding before the plan's free time.
  const double start_s =
      std::max(liftoff_s, command_s + inputs.operations.boarding_s +
                              vertiports[static_cast<std::size_t>(origin)].layout.taxi_out_s);
  const double after_s = vertiports[static_cast<std::size_t>(destination)].layout.taxi_in_s +
                         inputs.operations.deboarding_s;
  // Free at the destination by the end of the plan's τ steps from the command's step (an arc
  // of step t ends at step t + τ, also when commanded late in its step): the engine's leg when it
  // fits (the rest of the rounded-up τ is waited out there, as the plan does), else the leg that
  // fits.
  const double free_s =
      (std::floor(command_s / in.step_s + 1e-9) + in.flight_steps[cell]) * in.step_s;
  const double duration = std::min(l.duration_s, std::max(0.0, free_s - start_s - after_s));
  const double energy = in.flight_levels[cell] * in.level_soc * inputs.aircraft.battery_capacity_j;
  // The engine's phases keep their shape; their times and energies are scaled to the plan's.
  const double t_scale = l.duration_s > 0.0 ? duration / l.duration_s : 0.0;
  const double e_scale = l.energy_j > 0.0 ? energy / l.energy_j : 0.0;
  for (std::size_t k = 0; k < kPhases; ++k) {
    l.phase_duration_s[k] *= t_scale;
    l.phase_energy_j[k] *= e_scale;
  }
  if (l.duration_s <= 0.0) l.phase_duration_s[flight::phase_index(FlightPhase::cruise)] = duration;
  if (l.energy_j <= 0.0) l.phase_energy_j[flight::phase_index(FlightPhase::cruise)] = energy;
  l.duration_s = duration;
  l.energy_j = energy;
  l.soc_used = in.flight_levels[cell] * in.level_soc;
  return l;
}

double DayState::session_s(double soc_from, double soc_to, double request_s) const {
  if (!replaying()) return charge_time_s(soc_from, soc_to);
  const sdk::PlanningInputs& in = inputs.plan->inputs;
  const int from = level_of(in, soc_from), to = level_of(in, soc_to);
  if (to <= from) return 0.0;
  const int steps = in.charge_steps(from, to);
  if (steps < 0) return charge_time_s(soc_from, soc_to);
  if (!std::isfinite(request_s)) return steps * in.step_s;
  // A session asked for in step t ends at step t + d, as in the plan.
  const double end = (std::floor(request_s / in.step_s + 1e-9) + steps) * in.step_s;
  return std::max(0.0, end - now_s());
}

double DayState::hold_power_w(int vertiport, int passengers, double time_s) const {
  if (replaying()) return 0.0;  // the plan's κ covers the whole flight
  const double w = flights.hold_power_w ? flights.hold_power_w(vertiport, passengers, time_s) : 0.0;
  if (!std::isfinite(w) || w < 0.0) {
    throw std::runtime_error("flight calculator returned hold power " + fmt_double(w) + " W");
  }
  return w;
}

double DayState::charge_time_s(double soc_from, double soc_to) const {
  return charger.time_to_charge_s(soc_from, soc_to, inputs.aircraft.battery_capacity_j);
}

double DayState::flight_energy_until(const AircraftAgent& a, double t) {
  double e = 0.0;
  double left = t;
  const auto step = [&](double duration, double energy) {
    if (left <= 0.0) return;
    if (left >= duration) {
      e += energy;
      left -= duration;
    } else {
      e += energy * (left / duration);
      left = 0.0;
    }
  };
  step(a.leg.duration(FlightPhase::hover_climb), a.leg.energy(FlightPhase::hover_climb));
  step(a.leg.duration(FlightPhase::climb_transition), a.leg.energy(FlightPhase::climb_transition));
  step(a.leg.duration(FlightPhase::climb), a.leg.energy(FlightPhase::climb));
  step(a.leg.duration(FlightPhase::cruise) + a.airspace_delay_s,
       a.leg.energy(FlightPhase::cruise) + a.delay_energy_j);
  step(a.leg.duration(FlightPhase::descent), a.leg.energy(FlightPhase::descent));
  step(a.leg.duration(FlightPhase::descent_transition),
       a.leg.energy(FlightPhase::descent_transition));
  return e;
}

double DayState::soc_now(const AircraftAgent& a) const {
  const double cap = inputs.aircraft.battery_capacity_j;
  if (!(cap > 0.0)) return a.soc;
  switch (a.activity) {
    case Activity::takeoff:
    case Activity::flying:
      return a.soc_liftoff - flight_energy_until(a, now_s() - a.liftoff_s) / cap;
    case Activity::holding:
      return a.soc - std::max(0.0, a.hold_power_w) * (now_s() - a.fix_s) / cap;
    case Activity::landing: {
      const double d = a.leg.duration(FlightPhase::hover_descent);
      const double f = d > 0.0 ? std::min(1.0, (now_s() - a.landing_s) / d) : 0.0;
      return a.soc - f * a.leg.energy(FlightPhase::hover_descent) / cap;
    }
    default: return a.soc;
  }
}

}  // namespace vertisim::network
