#include "network/engine_flights.hpp"

#include <cmath>
#include <stdexcept>

#include "flight/atmosphere.hpp"

namespace vertisim::network {

EngineFlights::EngineFlights(const sdk::NetworkInfo& network, const flight::ProfileSpec& profile,
                             const sdk::WindModel& wind, const sdk::AircraftModel& aircraft,
                             std::string models_label, double time_quantum_s)
    : n_(network.vertiports.size()),
      profile_(profile),
      wind_(wind),
      aircraft_(aircraft),
      label_(std::move(models_label)),
      quantum_s_(time_quantum_s) {
  if (!std::isfinite(quantum_s_) || quantum_s_ < 0.0)
    throw std::invalid_argument("EngineFlights: time quantum must be a finite time >= 0");
  spec_ = aircraft_.spec();
  fix_density_ = flight::isa_density(profile_.hover_fix_agl_m());
  for (const auto& v : network.vertiports) positions_.push_back(v.position);
  plans_.resize(n_ * n_);
  for (std::size_t i = 0; i < n_; ++i) {
    for (std::size_t j = 0; j < n_; ++j) {
      if (i == j) continue;
      const auto& a = network.vertiports[i];
      const auto& b = network.vertiports[j];
      try {
        plans_[i * n_ + j] = std::make_unique<flight::FlightPlan>(
            flight::Route(a.position, b.position, profile_.waypoint_spacing_m), profile_);
      } catch (const std::exception& e) {
        throw std::runtime_error("no flight profile fits the route " + a.id + " -> " + b.id + ": " +
                                 e.what());
      }
    }
  }
}

const flight::FlightPlan& EngineFlights::plan(int origin, int destination) const {
  const auto& p =
      plans_[static_cast<std::size_t>(origin) * n_ + static_cast<std::size_t>(destination)];
  if (!p) throw std::out_of_range("EngineFlights: no route between those vertiports");
  return *p;
}

FlightLeg EngineFlights::leg(int origin, int destination, int passengers, double departure_s) {
  double t = departure_s;
  std::uint64_t key = 0;
  if (quantum_s_ > 0.0) {
    const double q = std::floor(departure_s / quantum_s_);
    t = q * quantum_s_;
    const auto pair =
        static_cast<std::uint64_t>(origin) * n_ + static_cast<std::uint64_t>(destination);
    key = (pair << 48) ^ (static_cast<std::uint64_t>(passengers & 0xff) << 40) ^
          (static_cast<std::uint64_t>(static_cast<std::int64_t>(q)) & 0xffffffffffULL);
    if (auto it = cache_.find(key); it != cache_.end()) {
      ++hits_;
      return it->second;
    }
  }
  flight::FlightConditions conditions;
  conditions.departure_time_s = t;
  conditions.passengers = passengers;
  conditions.initial_soc = 1.0;
  const flight::FlightPlan& p = plan(origin, destination);
  flight::fly(p, conditions, wind_, aircraft_, scratch_);
  ++runs_;
  FlightLeg leg;
  leg.duration_s = scratch_.duration_s;
  leg.energy_j = scratch_.energy_j;
  leg.soc_used = scratch_.soc_used;
  for (std::size_t k = 0; k < kPhases; ++k) {
    leg.phase_duration_s[k] = scratch_.phases[k].duration_s;
    leg.phase_energy_j[k] = scratch_.phases[k].energy_j;
    leg.phase_distance_m[k] = scratch_.phases[k].distance_m;
    leg.phase_altitude_change_m[k] = std::abs(p.phase_altitude_change_m(flight::kProfilePhases[k]));
  }
  if (quantum_s_ > 0.0) cache_.emplace(key, leg);
  return leg;
}

double EngineFlights::hold_power_w(int vertiport, int passengers, double time_s) const {
  const sdk::WindVector w = wind_.wind(
      {positions_[static_cast<std::size_t>(vertiport)], profile_.hover_fix_agl_m(), time_s});
  sdk::PowerQuery q;
  q.phase = sdk::FlightPhase::hold;
  q.mass_kg = spec_.empty_mass_kg + passengers * spec_.passenger_mass_kg;
  q.true_airspeed_mps = std::hypot(w.east, w.north);
  q.vertical_speed_mps = 0.0;
  q.air_density_kgpm3 = fix_density_;
  const double power = aircraft_.power_w(q);
  if (!std::isfinite(power) || power < 0.0) {
    throw std::runtime_error("aircraft model returned hold power " + std::to_string(power) + " W" +
                             (label_.empty() ? std::string() : " (" + label_ + ")"));
  }
  return power;
}

FlightCalculator EngineFlights::calculator() {
  return FlightCalculator([this](int o, int d, int p, double t) { return leg(o, d, p, t); },
                          [this](int v, int p, double t) { return hold_power_w(v, p, t); });
}

}  // namespace vertisim::network
