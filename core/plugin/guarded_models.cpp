#include "plugin/guarded_models.hpp"

#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace vertisim::plugin {

namespace {

std::string number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

[[noreturn]] void returned(const std::string& name, const std::string& instance,
                           const std::string& call, const std::string& what) {
  throw PluginError("plugin '" + name + "' (" + instance + ") returned from " + call + " " + what);
}

}  // namespace

sdk::WindVector GuardedWind::wind(const sdk::WindQuery& q) const {
  const sdk::WindVector w = guarded_call(name_, instance_, "wind", [&] { return wind_.wind(q); });
  if (!std::isfinite(w.east) || !std::isfinite(w.north) ||
      std::hypot(w.east, w.north) > kMaxWindSpeed)
    returned(name_, instance_, "wind",
             "the wind (east " + number(w.east) + ", north " + number(w.north) + ") m/s at lat " +
                 number(q.position.lat_deg) + " deg, lon " + number(q.position.lon_deg) + " deg, " +
                 number(q.altitude_m) + " m, t = " + number(q.time_s) +
                 " s; expected finite components and a speed up to " + number(kMaxWindSpeed) +
                 " m/s");
  return w;
}

sdk::AircraftSpec GuardedAircraft::spec() const {
  const sdk::AircraftSpec a =
      guarded_call(name_, instance_, "spec", [&] { return aircraft_.spec(); });
  const auto check = [&](const char* field, double v, bool ok, const char* expected) {
    if (!std::isfinite(v) || !ok)
      returned(name_, instance_, "spec",
               std::string(field) + " = " + number(v) + "; expected " + expected);
  };
  check("empty_mass_kg", a.empty_mass_kg, a.empty_mass_kg > 0, "a mass above 0 kg");
  check("passenger_mass_kg", a.passenger_mass_kg, a.passenger_mass_kg >= 0,
        "a mass of 0 kg or more");
  check("seats", a.seats, a.seats >= 1 && a.seats <= 1000, "1 to 1000 seats");
  check("battery_capacity_j", a.battery_capacity_j, a.battery_capacity_j > 0,
        "an energy above 0 J");
  check("reserve_soc", a.reserve_soc, a.reserve_soc >= 0 && a.reserve_soc < 1, "a share in [0, 1)");
  check("cruise_airspeed_mps", a.cruise_airspeed_mps, a.cruise_airspeed_mps > 0,
        "a speed above 0 m/s");
  return a;
}

double GuardedAircraft::power_w(const sdk::PowerQuery& q) const {
  const double p = guarded_call(name_, instance_, "power_w", [&] { return aircraft_.power_w(q); });
  if (!std::isfinite(p))
    returned(name_, instance_, "power_w",
             "the power " + number(p) + " W at " + number(q.true_airspeed_mps) + " m/s airspeed, " +
                 number(q.vertical_speed_mps) + " m/s vertical speed, " + number(q.mass_kg) +
                 " kg; expected a finite power");
  return p;
}

double GuardedCharger::battery_power_w(double soc, double capacity_j) const {
  const double p = guarded_call(name_, instance_, "battery_power_w",
                                [&] { return charger_.battery_power_w(soc, capacity_j); });
  if (!std::isfinite(p) || p < 0.0)
    returned(name_, instance_, "battery_power_w",
             "the power " + number(p) + " W at SoC " + number(soc) +
                 "; expected a finite power of 0 W or more");
  return p;
}

double GuardedCharger::soc_after(double soc_from, double duration_s, double capacity_j) const {
  const double soc = guarded_call(name_, instance_, "soc_after", [&] {
    return charger_.soc_after(soc_from, duration_s, capacity_j);
  });
  constexpr double tolerance = 1e-9;
  if (!std::isfinite(soc) || soc < soc_from - tolerance || soc > 1.0 + tolerance)
    returned(name_, instance_, "soc_after",
             "SoC " + number(soc) + " after charging " + number(duration_s) + " s from SoC " +
                 number(soc_from) + "; expected a SoC from " + number(soc_from) + " to 1");
  return soc;
}

double GuardedCharger::time_to_charge_s(double soc_from, double soc_to, double capacity_j) const {
  const double t = guarded_call(name_, instance_, "time_to_charge_s", [&] {
    return charger_.time_to_charge_s(soc_from, soc_to, capacity_j);
  });
  if (!std::isfinite(t) || t < 0.0) {
    throw PluginError("plugin '" + name_ + "' (" + instance_ + ") returned charging time " +
                      std::to_string(t) + " s from SoC " + std::to_string(soc_from) + " to " +
                      std::to_string(soc_to));
  }
  return t;
}

void rethrow_with_context(const std::string& when) {
  try {
    throw;
  } catch (const sdk::ParamError&) {
    throw;
  } catch (const PluginError& e) {
    throw PluginError(when + e.what());
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(when + e.what());
  } catch (const std::logic_error& e) {
    throw std::logic_error(when + e.what());
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(when + e.what());
  }
}

}  // namespace vertisim::plugin
