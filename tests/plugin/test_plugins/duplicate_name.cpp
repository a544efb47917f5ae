// Declares a plugin name the good test library already provides.
#include "vertisim/sdk/wind_model.hpp"

namespace {
class Calm final : public vertisim::sdk::WindModel {
 public:
  vertisim::sdk::WindVector wind(const vertisim::sdk::WindQuery&) const override { return {}; }
};
}  // namespace

VERTISIM_PLUGINS(vertisim::sdk::entry<Calm>("wind.test", "9.9.9", "a second wind.test"))
