#include "network/airspace.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace vertisim::network {

using flight::FlightPhase;

Airspace::Airspace(int vertiports, const AirspaceSpec& spec) : n_(vertiports), spec_(spec) {
  if (!(spec_.waypoint_spacing_m > 0.0) || !std::isfinite(spec_.waypoint_spacing_m)) {
    throw std::invalid_argument("airspace: waypoint spacing must be positive, got " +
                                std::to_string(spec_.waypoint_spacing_m));
  }
  if (spec_.capacity < 1) {
    throw std::invalid_argument("airspace: waypoint capacity must be at least 1, got " +
                                std::to_string(spec_.capacity));
  }
  routes_.resize(static_cast<std::size_t>(n_) * static_cast<std::size_t>(n_));
}

void Airspace::build(Route& route, const FlightLeg& leg) const {
  route.built = true;
  const double start = leg.distance(FlightPhase::hover_climb) +
                       leg.distance(FlightPhase::climb_transition) +
                       leg.distance(FlightPhase::climb);
  const double end = start + leg.distance(FlightPhase::cruise);
  if (!(end > start)) return;  // no cruise geometry: nothing to separate
  const double sp = spec_.waypoint_spacing_m;
  const auto first = static_cast<int>(std::floor(start / sp));
  for (int k = first;; ++k) {
    const double a = std::max(start, k * sp);
    const double b = std::min(end, (k + 1) * sp);
    if (a >= end) break;
    if (b - a > 1e-9) {
      Piece p;
      p.segment = k;
      p.length_m = b - a;
      p.leaves_s.assign(static_cast<std::size_t>(spec_.capacity), 0.0);
      p.holders.assign(static_cast<std::size_t>(spec_.capacity), -1);
      route.pieces.push_back(std::move(p));
    }
  }
}

double Airspace::reserve(int origin, int destination, int aircraft, const FlightLeg& leg,
                         double cruise_entry_s) {
  if (!spec_.enabled) return 0.0;
  const double cruise_m = leg.distance(FlightPhase::cruise);
  const double cruise_s = leg.duration(FlightPhase::cruise);
  if (!(cruise_m > 0.0) || !(cruise_s > 0.0)) return 0.0;
  Route& route = routes_[static_cast<std::size_t>(origin) * static_cast<std::size_t>(n_) +
                         static_cast<std::size_t>(destination)];
  if (!route.built) build(route, leg);
  if (route.pieces.empty()) return 0.0;
  ++reservations_;
  const double speed = cruise_m / cruise_s;
  const int cap = spec_.capacity;
  double t = cruise_entry_s;
  double delay = 0.0;
  for (Piece& p : route.pieces) {
    const double own = p.length_m / speed;
    double earliest = std::max(t, p.last_entry_s);
    earliest = std::max(earliest, p.last_exit_s - own);  // do not leave before the one ahead
    if (p.count == cap) earliest = std::max(earliest, p.leaves_s[static_cast<std::size_t>(p.head)]);
    delay += earliest - t;
    t = earliest;
    const double exit = t + own;
    // Push into the ring (overwriting the oldest when full).
    const int slot = p.count < cap ? (p.head + p.count) % cap : p.head;
    p.leaves_s[static_cast<std::size_t>(slot)] = exit;
    p.holders[static_cast<std::size_t>(slot)] = aircraft;
    if (p.count < cap) {
      ++p.count;
    } else {
      p.head = (p.head + 1) % cap;
    }
    p.last_entry_s = t;
    p.last_exit_s = exit;
    t = exit;
  }
  if (delay > 0.0) {
    ++delayed_;
    total_delay_s_ += delay;
    max_delay_s_ = std::max(max_delay_s_, delay);
  }
  return delay;
}

void Airspace::held(double now_s, const std::function<void(int, int, int, int, double)>& f) const {
  for (int o = 0; o < n_; ++o) {
    for (int d = 0; d < n_; ++d) {
      const Route& r = routes_[static_cast<std::size_t>(o) * static_cast<std::size_t>(n_) +
                               static_cast<std::size_t>(d)];
      for (const Piece& p : r.pieces) {
        for (int k = 0; k < p.count; ++k) {
          const auto slot = static_cast<std::size_t>((p.head + k) % spec_.capacity);
          if (p.leaves_s[slot] > now_s) f(o, d, p.segment, p.holders[slot], p.leaves_s[slot]);
        }
      }
    }
  }
}

int Airspace::segments(int origin, int destination) const {
  const Route& r = routes_[static_cast<std::size_t>(origin) * static_cast<std::size_t>(n_) +
                           static_cast<std::size_t>(destination)];
  return static_cast<int>(r.pieces.size());
}

}  // namespace vertisim::network
