// Declares the same plugin name twice.
#include "vertisim/sdk/wind_model.hpp"

namespace {
class Calm final : public vertisim::sdk::WindModel {
 public:
  vertisim::sdk::WindVector wind(const vertisim::sdk::WindQuery&) const override { return {}; }
};
}  // namespace

VERTISIM_PLUGINS(vertisim::sdk::entry<Calm>("wind.twice", "1.0.0", "first"),
                 vertisim::sdk::entry<Calm>("wind.twice", "1.0.0", "second"))
