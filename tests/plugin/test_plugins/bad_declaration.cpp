// A test library whose plugin declares the same parameter twice: the library is refused.
#include "vertisim/sdk/wind_model.hpp"

namespace {

class Twice final : public vertisim::sdk::WindModel {
 public:
  static vertisim::sdk::ParamSpecList parameters() {
    static constexpr vertisim::sdk::ParamSpec specs[] = {
        {"speed", vertisim::sdk::ParamKind::quantity, "m/s", "1 m/s", "", "first"},
        {"speed", vertisim::sdk::ParamKind::quantity, "m/s", "2 m/s", "", "second"},
    };
    return vertisim::sdk::param_list(specs);
  }
  vertisim::sdk::WindVector wind(const vertisim::sdk::WindQuery&) const override { return {}; }
};

}  // namespace

VERTISIM_PLUGINS(vertisim::sdk::entry<Twice>("wind.twice_declared", "1.0.0", "declares twice"))
