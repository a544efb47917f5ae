#pragma once
// AircraftModel: mass, battery and electrical power demand of one eVTOL type, phase by phase.
// The host's flight-profile engine decides speeds and durations; the model says what power a
// given state of flight draws from the battery.

#include <cstdint>

#include "vertisim/sdk/plugin.hpp"

namespace vertisim::sdk {

enum class FlightPhase : std::uint8_t {
  hover_climb,
  climb_transition,
  climb,
  cruise,
  descent,
  descent_transition,
  hover_descent,
  hold,  // loiter at the approach fix while the FATO is busy
};

constexpr const char* to_string(FlightPhase phase) {
  switch (phase) {
    case FlightPhase::hover_climb: return "hover_climb";
    case FlightPhase::climb_transition: return "climb_transition";
    case FlightPhase::climb: return "climb";
    case FlightPhase::cruise: return "cruise";
    case FlightPhase::descent: return "descent";
    case FlightPhase::descent_transition: return "descent_transition";
    case FlightPhase::hover_descent: return "hover_descent";
    case FlightPhase::hold: return "hold";
  }
  return "unknown";
}

struct AircraftSpec {
  double empty_mass_kg = 0.0;      // airframe + battery, no passengers
  double passenger_mass_kg = 0.0;  // added per occupied seat
  int seats = 0;
  double battery_capacity_j = 0.0;   // usable energy from 0 % to 100 % SoC
  double reserve_soc = 0.0;          // fraction of capacity that must remain on landing
  double cruise_airspeed_mps = 0.0;  // true airspeed the profile cruises at
};

struct PowerQuery {
  FlightPhase phase = FlightPhase::cruise;
  double mass_kg = 0.0;
  double true_airspeed_mps = 0.0;   // magnitude of the velocity relative to the air
  double vertical_speed_mps = 0.0;  // positive climbing, negative descending
  double air_density_kgpm3 = 1.225;
};

class VERTISIM_SDK_EXPORT AircraftModel : public Plugin {
 public:
  static constexpr PluginKind kind = PluginKind::aircraft;
  virtual AircraftSpec spec() const = 0;
  // Electrical power drawn from the battery in W (>= 0). Const and thread-safe after configure.
  virtual double power_w(const PowerQuery& query) const = 0;
};

}  // namespace vertisim::sdk
