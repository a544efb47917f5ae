#pragma once
// What the day simulation needs to know about flying: one flight's time and energy phase by
// phase (a FlightLeg), and the power an aircraft draws while it holds at an approach fix.
//
// The day simulation asks for a leg twice per flight: when the policy commands it (to validate
// the energy against the reserve, departure time = the command time) and at lift-off (the real
// departure time after boarding, taxi and any FATO queue); the energy drawn is the lift-off one.
// EngineFlights (engine_flights.hpp) answers from the seven-phase flight engine under a wind
// model; tests supply simpler functions.

#include <array>
#include <functional>
#include <type_traits>
#include <utility>

#include "flight/flight_profile.hpp"
#include "vertisim/sdk/dispatch_policy.hpp"

namespace vertisim::network {

inline constexpr std::size_t kPhases = flight::kPhaseCount;  // the seven profile phases

// One flight from lift-off (start of the hover climb on the origin FATO) to touchdown (end of the
// hover descent on the destination FATO), without holding or airspace delays.
struct FlightLeg {
  double duration_s = 0.0;
  double energy_j = 0.0;
  double soc_used = 0.0;  // energy_j / battery capacity
  // Per phase, indexed by flight::phase_index (hover_climb .. hover_descent).
  std::array<double, kPhases> phase_duration_s{};
  std::array<double, kPhases> phase_energy_j{};
  std::array<double, kPhases> phase_distance_m{};         // horizontal ground distance
  std::array<double, kPhases> phase_altitude_change_m{};  // |ΔAGL| of the phase

  double duration(flight::FlightPhase p) const { return phase_duration_s[flight::phase_index(p)]; }
  double energy(flight::FlightPhase p) const { return phase_energy_j[flight::phase_index(p)]; }
  double distance(flight::FlightPhase p) const { return phase_distance_m[flight::phase_index(p)]; }
  double route_distance_m() const;
  // Mean power of a phase in W (0 for a phase of no duration).
  double mean_power_w(flight::FlightPhase p) const;

  // A leg with the whole flight in cruise (no take-off or landing time, no geometry): what a
  // simple FlightEstimate-only model gives.
  static FlightLeg cruise_only(const sdk::FlightEstimate& estimate);
  // Duration, energy and SoC used, as the SDK's FlightEstimate.
  sdk::FlightEstimate estimate() const { return {duration_s, energy_j, soc_used}; }
};

// The flight model the day simulation runs on.
struct FlightCalculator {
  // Leg of a flight `origin` -> `destination` with `passengers` on board lifting off at
  // `departure_s` (seconds since the scenario start). Required.
  std::function<FlightLeg(int origin, int destination, int passengers, double departure_s)> leg;
  // Battery power in W while holding (hovering/loitering) at the approach fix of `vertiport` with
  // `passengers` on board, at `time_s`. Empty: holding draws no energy (then it is still timed
  // and counted).
  std::function<double(int vertiport, int passengers, double time_s)> hold_power_w;

  FlightCalculator() = default;
  FlightCalculator(std::function<FlightLeg(int, int, int, double)> leg_fn,
                   std::function<double(int, int, double)> hold_fn = {})
      : leg(std::move(leg_fn)), hold_power_w(std::move(hold_fn)) {}
  // Compatibility with the first day simulation: a function giving a FlightEstimate. The whole
  // flight counts as cruise (FlightLeg::cruise_only); holding draws `hold_w`.
  template <class F>
  requires(std::is_invocable_r_v<sdk::FlightEstimate, F&, int, int, int, double> &&
           !std::is_invocable_r_v<FlightLeg, F&, int, int, int, double>)
      FlightCalculator(F estimate, double hold_w = 0.0)  // NOLINT(google-explicit-constructor)
      : leg([f = std::move(estimate)](int o, int d, int p, double t) mutable {
          return FlightLeg::cruise_only(f(o, d, p, t));
        }) {
    if (hold_w > 0.0) hold_power_w = [hold_w](int, int, double) { return hold_w; };
  }
};

}  // namespace vertisim::network
