#include "plugin/guarded_models.hpp"

#include <cmath>
#include <stdexcept>

namespace vertisim::plugin {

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
