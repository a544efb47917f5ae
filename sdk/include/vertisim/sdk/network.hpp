#pragma once
// The static description of the vertiport network that demand and dispatch plugins see.

#include <string>
#include <vector>

#include "vertisim/sdk/geo.hpp"

namespace vertisim::sdk {

struct VertiportInfo {
  std::string id;    // short name used in YAML and outputs, e.g. "A"
  std::string name;  // human name, e.g. "Monterey"
  GeoPoint position;
  int fato_pads = 1;
  int parking_pads = 0;
  int chargers = 0;
};

// Vertiports are addressed by their index in this list everywhere in the SDK.
struct NetworkInfo {
  std::vector<VertiportInfo> vertiports;
};

}  // namespace vertisim::sdk
