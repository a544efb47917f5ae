// A well-formed test library with two plugins: one that reads a parameter and one that throws
// on demand, in configure or in a call.
#include <stdexcept>

#include "vertisim/sdk/charger_model.hpp"
#include "vertisim/sdk/wind_model.hpp"

namespace {

class TestWind final : public vertisim::sdk::WindModel {
 public:
  void configure(const vertisim::sdk::PluginContext& context) override {
    speed_ = context.params.quantity("speed", "10 m/s");
    if (context.params.boolean("throw_in_configure", false))
      throw std::runtime_error("configure was told to fail");
    throw_in_call_ = context.params.boolean("throw_in_call", false);
    context.log.info("test wind configured");
  }
  vertisim::sdk::WindVector wind(const vertisim::sdk::WindQuery&) const override {
    if (throw_in_call_) throw std::domain_error("wind was told to fail");
    return {speed_, 0.0};
  }

 private:
  double speed_ = 0.0;
  bool throw_in_call_ = false;
};

class TestCharger final : public vertisim::sdk::ChargerModel {
 public:
  double battery_power_w(double, double) const override { return 1000.0; }
  double time_to_charge_s(double a, double b, double capacity) const override {
    return (b - a) * capacity / 1000.0;
  }
  double soc_after(double a, double t, double capacity) const override {
    return a + t * 1000.0 / capacity;
  }
};

}  // namespace

VERTISIM_PLUGINS(vertisim::sdk::entry<TestWind>("wind.test", "0.1.0", "test wind"),
                 vertisim::sdk::entry<TestCharger>("charger.test", "0.1.0", "test charger"))
