#pragma once
// International Standard Atmosphere (ISA, ICAO Doc 7488 / ISO 2533), dry air, sea-level standard
// day: 288.15 K, 101325 Pa, 1.225 kg/m³. Covered: the troposphere (lapse rate −6.5 K/km up to
// 11 km geopotential) and the isothermal lower stratosphere (216.65 K up to 20 km). Altitudes
// outside [−610 m, 20 km] are clamped to that range: eVTOL flight stays far inside it.

namespace vertisim::flight {

struct AtmosphereState {
  double temperature_k = 0.0;
  double pressure_pa = 0.0;
  double density_kgpm3 = 0.0;
};

inline constexpr double kStandardGravity = 9.80665;      // m/s²
inline constexpr double kSeaLevelTemperatureK = 288.15;  // K
inline constexpr double kSeaLevelPressurePa = 101325.0;  // Pa
inline constexpr double kSeaLevelDensity = 1.225;        // kg/m³
inline constexpr double kAirGasConstant = 287.05287;     // J/(kg K), specific, dry air
inline constexpr double kIsaEarthRadiusM = 6356766.0;    // radius used for geopotential height

// Geopotential altitude (m') of a geometric altitude above mean sea level (m), and back.
double geopotential_altitude_m(double geometric_altitude_m);
double geometric_altitude_m(double geopotential_altitude_m);

// ISA state at a geopotential altitude above mean sea level.
AtmosphereState isa_at_geopotential(double geopotential_altitude_m);
// ISA state at a geometric altitude above mean sea level (what GPS and the profile use).
AtmosphereState isa(double geometric_altitude_m);
// Shorthand: ISA density at a geometric altitude above mean sea level, kg/m³.
double isa_density(double geometric_altitude_m);

}  // namespace vertisim::flight
