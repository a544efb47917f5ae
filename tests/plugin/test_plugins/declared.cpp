// A test library whose plugins declare their parameters: wind.declared reads only what it
// declares (gust_speed only when gusty), wind.drifting reads a key its declaration lacks.
#include "vertisim/sdk/wind_model.hpp"

namespace {

namespace sdk = vertisim::sdk;

class DeclaredWind final : public sdk::WindModel {
 public:
  static sdk::ParamSpecList parameters() {
    static constexpr sdk::ParamSpec specs[] = {
        {"speed", sdk::ParamKind::quantity, "m/s", "10 m/s", ">= 0", "wind speed"},
        {"gusty", sdk::ParamKind::boolean, "", "false", "", "add gusts"},
        {"gust_speed", sdk::ParamKind::quantity, "m/s", "5 m/s", ">= 0", "with gusty: the gust"},
    };
    return sdk::param_list(specs);
  }
  void configure(const sdk::PluginContext& context) override {
    speed_ = context.params.quantity("speed", "10 m/s");
    if (context.params.boolean("gusty", false))
      speed_ += context.params.quantity("gust_speed", "5 m/s");
  }
  sdk::WindVector wind(const sdk::WindQuery&) const override { return {speed_, 0.0}; }

 private:
  double speed_ = 0.0;
};

class DriftingWind final : public sdk::WindModel {
 public:
  static sdk::ParamSpecList parameters() {
    static constexpr sdk::ParamSpec specs[] = {
        {"speed", sdk::ParamKind::quantity, "m/s", "10 m/s", ">= 0", "wind speed"},
    };
    return sdk::param_list(specs);
  }
  void configure(const sdk::PluginContext& context) override {
    speed_ = context.params.quantity("speed", "10 m/s");
    (void)context.params.quantity("direction", "0 deg");  // not declared: a bug
  }
  sdk::WindVector wind(const sdk::WindQuery&) const override { return {speed_, 0.0}; }

 private:
  double speed_ = 0.0;
};

}  // namespace

VERTISIM_PLUGINS(sdk::entry<DeclaredWind>("wind.declared", "0.1.0", "declares its parameters"),
                 sdk::entry<DriftingWind>("wind.drifting", "0.1.0", "reads an undeclared key"))
