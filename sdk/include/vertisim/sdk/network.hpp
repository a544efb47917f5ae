#pragma once
// The static description of the vertiport network that demand and dispatch plugins see.

#include <string>
#include <string_view>
#include <vector>

#include "vertisim/sdk/abi.hpp"
#include "vertisim/sdk/geo.hpp"
#include "vertisim/sdk/params.hpp"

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

// The index of the vertiport whose id is `id`, or -1 when there is none.
VERTISIM_SDK_EXPORT int find_vertiport(const NetworkInfo& network, std::string_view id);

// The index of the vertiport whose id is `id`; else throws a ParamError at `where` / `key_path`:
//   "unknown vertiport 'X'; did you mean 'A'? (vertiports: A, B)"
// (the suggestion only when an id is close; "(there are no vertiports)" for an empty network).
VERTISIM_SDK_EXPORT int require_vertiport(const NetworkInfo& network, std::string_view id,
                                          const SourceMark& where, const std::string& key_path);

}  // namespace vertisim::sdk
