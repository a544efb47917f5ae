// A wind model registered under a charger name.
#include "vertisim/sdk/wind_model.hpp"

namespace {
class Calm final : public vertisim::sdk::WindModel {
 public:
  vertisim::sdk::WindVector wind(const vertisim::sdk::WindQuery&) const override { return {}; }
};
}  // namespace

VERTISIM_PLUGINS(vertisim::sdk::entry<Calm>("charger.misnamed", "1.0.0", "wrong prefix"))
