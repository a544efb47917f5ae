// A deliberately broken library: its static constructor crashes the process that loads it, as a
// plugin with a bug in a global's initialisation would. The host must list it as refused (when
// it probes libraries in a child process) instead of going down with it.
#include <csignal>

#include "vertisim/sdk/wind_model.hpp"

namespace {

namespace sdk = vertisim::sdk;

struct CrashOnLoad {
  CrashOnLoad() { std::raise(SIGSEGV); }
} crash_on_load;

class CalmWind final : public sdk::WindModel {
 public:
  static sdk::ParamSpecList parameters() { return {}; }
  sdk::WindVector wind(const sdk::WindQuery&) const override { return {0.0, 0.0}; }
};

}  // namespace

VERTISIM_PLUGINS(sdk::entry<CalmWind>("wind.crash_on_load", "0.1.0", "crashes while loading"))
