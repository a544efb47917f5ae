#include "network/flight_model.hpp"

namespace vertisim::network {

double FlightLeg::route_distance_m() const {
  double d = 0.0;
  for (const double x : phase_distance_m) d += x;
  return d;
}

double FlightLeg::mean_power_w(flight::FlightPhase p) const {
  const double t = duration(p);
  return t > 0.0 ? energy(p) / t : 0.0;
}

FlightLeg FlightLeg::cruise_only(const sdk::FlightEstimate& e) {
  FlightLeg leg;
  leg.duration_s = e.duration_s;
  leg.energy_j = e.energy_j;
  leg.soc_used = e.soc_used;
  const auto c = flight::phase_index(flight::FlightPhase::cruise);
  leg.phase_duration_s[c] = e.duration_s;
  leg.phase_energy_j[c] = e.energy_j;
  return leg;
}

}  // namespace vertisim::network
