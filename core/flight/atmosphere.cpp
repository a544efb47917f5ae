#include "flight/atmosphere.hpp"

#include <algorithm>
#include <cmath>

namespace vertisim::flight {
namespace {

constexpr double kLapseRate = -0.0065;    // K/m' in the troposphere
constexpr double kTropopauseH = 11000.0;  // m'
constexpr double kStratosphereTopH = 20000.0;
constexpr double kMinH = -610.0;
constexpr double kTropopauseT = kSeaLevelTemperatureK + kLapseRate * kTropopauseH;  // 216.65 K

double tropopause_pressure() {
  return kSeaLevelPressurePa * std::pow(kTropopauseT / kSeaLevelTemperatureK,
                                        -kStandardGravity / (kLapseRate * kAirGasConstant));
}

}  // namespace

double geopotential_altitude_m(double geometric_altitude_m) {
  return kIsaEarthRadiusM * geometric_altitude_m / (kIsaEarthRadiusM + geometric_altitude_m);
}

double geometric_altitude_m(double geopotential_altitude_m) {
  return kIsaEarthRadiusM * geopotential_altitude_m / (kIsaEarthRadiusM - geopotential_altitude_m);
}

AtmosphereState isa_at_geopotential(double h) {
  h = std::clamp(h, kMinH, kStratosphereTopH);
  AtmosphereState s;
  if (h <= kTropopauseH) {
    s.temperature_k = kSeaLevelTemperatureK + kLapseRate * h;
    s.pressure_pa =
        kSeaLevelPressurePa * std::pow(s.temperature_k / kSeaLevelTemperatureK,
                                       -kStandardGravity / (kLapseRate * kAirGasConstant));
  } else {
    s.temperature_k = kTropopauseT;
    s.pressure_pa = tropopause_pressure() * std::exp(-kStandardGravity * (h - kTropopauseH) /
                                                     (kAirGasConstant * kTropopauseT));
  }
  s.density_kgpm3 = s.pressure_pa / (kAirGasConstant * s.temperature_k);
  return s;
}

AtmosphereState isa(double geometric_altitude_m) {
  return isa_at_geopotential(geopotential_altitude_m(geometric_altitude_m));
}

double isa_density(double geometric_altitude_m) {
  return isa(geometric_altitude_m).density_kgpm3;
}

}  // namespace vertisim::flight
