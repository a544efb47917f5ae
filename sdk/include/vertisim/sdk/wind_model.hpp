#pragma once
// WindModel: the horizontal wind an aircraft meets at a place, altitude and time.
//
// Convention: data and YAML give meteorological speed and direction the wind blows FROM,
// clockwise from true north ("226 deg" = from the south-west). Plugins convert once, at their
// boundary, with wind_from(); inside VertiSim++ wind is the east/north vector the air moves TO.

#include <cmath>

#include "vertisim/sdk/geo.hpp"
#include "vertisim/sdk/plugin.hpp"

namespace vertisim::sdk {

struct WindQuery {
  GeoPoint position;
  double altitude_m = 0.0;  // above mean sea level
  double time_s = 0.0;      // seconds since ScenarioInfo::start_unix_s (may exceed the horizon)
};

// Air velocity in m/s, east/north components of where the air moves to.
using WindVector = EastNorth;

// Meteorological (speed, from-direction in radians) to the vector the air moves to.
inline WindVector wind_from(double speed_mps, double from_rad) {
  return WindVector{-speed_mps * std::sin(from_rad), -speed_mps * std::cos(from_rad)};
}

class VERTISIM_SDK_EXPORT WindModel : public Plugin {
 public:
  static constexpr PluginKind kind = PluginKind::wind;
  // Must be safe to call concurrently from several threads after configure (flight tables are
  // computed in parallel): keep it const and free of shared mutable state.
  virtual WindVector wind(const WindQuery& query) const = 0;
};

}  // namespace vertisim::sdk
