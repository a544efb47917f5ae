#pragma once
// Plugin instances seen through their plain SDK interfaces, every call guarded: an exception
// becomes a PluginError naming the plugin, its scenario key and the call (guarded_call). This is
// how the app hands plugins to the domain layers (core/network, core/flight), which know only
// the SDK's interfaces. The wrapped object must outlive the wrapper.

#include <string>
#include <utility>
#include <vector>

#include "plugin/catalog.hpp"
#include "vertisim/sdk/aircraft_model.hpp"
#include "vertisim/sdk/charger_model.hpp"
#include "vertisim/sdk/dispatch_policy.hpp"
#include "vertisim/sdk/wind_model.hpp"

namespace vertisim::plugin {

class GuardedDispatch final : public sdk::DispatchPolicy {
 public:
  GuardedDispatch(sdk::DispatchPolicy& policy, std::string name, std::string instance)
      : policy_(policy), name_(std::move(name)), instance_(std::move(instance)) {}
  template <class I>
  explicit GuardedDispatch(const PluginInstance<I>& p)
      : GuardedDispatch(*p, p.name(), p.instance()) {}

  void on_event(const sdk::NetworkEvent& event, const sdk::NetworkView& view,
                sdk::CommandSink& commands) override {
    guarded_call(name_, instance_, "on_event", [&] { policy_.on_event(event, view, commands); });
  }
  bool needs_plan() const override {
    return guarded_call(name_, instance_, "needs_plan", [&] { return policy_.needs_plan(); });
  }
  std::vector<sdk::Metric> metrics() const override {
    return guarded_call(name_, instance_, "metrics", [&] { return policy_.metrics(); });
  }

 private:
  sdk::DispatchPolicy& policy_;
  std::string name_, instance_;
};

// Every value a plugin returns is checked at this boundary (finite, in its range); a value out
// of range is a PluginError naming the plugin, its instance, the call and the value.
inline constexpr double kMaxWindSpeed = 150.0;  // m/s; stronger than any wind on record

// Also refuses a negative or non-finite charging time, naming the plugin.
class GuardedCharger final : public sdk::ChargerModel {
 public:
  GuardedCharger(const sdk::ChargerModel& charger, std::string name, std::string instance)
      : charger_(charger), name_(std::move(name)), instance_(std::move(instance)) {}
  template <class I>
  explicit GuardedCharger(const PluginInstance<I>& p)
      : GuardedCharger(*p, p.name(), p.instance()) {}

  // Also refuse a negative or non-finite power, and a SoC after charging that is not finite or
  // lies below the SoC charged from or above full.
  double battery_power_w(double soc, double capacity_j) const override;
  double time_to_charge_s(double soc_from, double soc_to, double capacity_j) const override;
  double soc_after(double soc_from, double duration_s, double capacity_j) const override;

 private:
  const sdk::ChargerModel& charger_;
  std::string name_, instance_;
};

class GuardedWind final : public sdk::WindModel {
 public:
  GuardedWind(const sdk::WindModel& wind, std::string name, std::string instance)
      : wind_(wind), name_(std::move(name)), instance_(std::move(instance)) {}
  // Also refuses a non-finite wind or one faster than kMaxWindSpeed, naming the plugin and the
  // query: a NaN would otherwise fly as calm air.
  sdk::WindVector wind(const sdk::WindQuery& query) const override;

 private:
  const sdk::WindModel& wind_;
  std::string name_, instance_;
};

class GuardedAircraft final : public sdk::AircraftModel {
 public:
  GuardedAircraft(const sdk::AircraftModel& aircraft, std::string name, std::string instance)
      : aircraft_(aircraft), name_(std::move(name)), instance_(std::move(instance)) {}
  template <class I>
  explicit GuardedAircraft(const PluginInstance<I>& p)
      : GuardedAircraft(*p, p.name(), p.instance()) {}
  // Also refuse a specification outside its physical ranges and a non-finite power.
  sdk::AircraftSpec spec() const override;
  double power_w(const sdk::PowerQuery& query) const override;

 private:
  const sdk::AircraftModel& aircraft_;
  std::string name_, instance_;
};

// For network::ErrorContext: inside a catch block, rethrows the current exception with `when`
// in front of its message, keeping its type (PluginError, the standard logic and runtime
// errors); a ParamError and any other exception are rethrown unchanged.
[[noreturn]] void rethrow_with_context(const std::string& when);

}  // namespace vertisim::plugin
