#pragma once
// Positions and horizontal vectors, plain values.

namespace vertisim::sdk {

// WGS-84 latitude/longitude in degrees (north and east positive).
struct GeoPoint {
  double lat_deg = 0.0;
  double lon_deg = 0.0;
};

// A horizontal vector in a local east/north frame, e.g. a velocity in m/s.
struct EastNorth {
  double east = 0.0;
  double north = 0.0;
};

}  // namespace vertisim::sdk
