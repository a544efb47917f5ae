// A deliberately broken wind plugin for the sweep's isolation tests: a calm wind that, on the
// seeds listed in `on_seeds`, ends its process at the first wind query — by a segmentation
// fault, abort() or exit(0) — the ways a plugin can take down the run it is part of.
#include <csignal>
#include <cstdlib>
#include <vector>

#include "vertisim/sdk/wind_model.hpp"

namespace {

namespace sdk = vertisim::sdk;

class CrashingWind final : public sdk::WindModel {
 public:
  static sdk::ParamSpecList parameters() {
    static constexpr sdk::ParamSpec specs[] = {
        {"crash", sdk::ParamKind::choice, "", "segfault", "segfault, abort, exit",
         "how the process ends"},
        {"on_seeds", sdk::ParamKind::list, "integers", "[]", "",
         "the scenario seeds whose runs crash"},
    };
    return sdk::param_list(specs);
  }
  void configure(const sdk::PluginContext& context) override {
    crash_ = context.params.choice("crash", {"segfault", "abort", "exit"}, "segfault");
    for (double s : context.params.numbers("on_seeds"))
      armed_ = armed_ || static_cast<std::uint64_t>(s) == context.scenario.seed;
  }
  sdk::WindVector wind(const sdk::WindQuery&) const override {
    if (armed_) {
      if (crash_ == "abort") std::abort();
      if (crash_ == "exit") std::exit(0);
      std::raise(SIGSEGV);
    }
    return {0.0, 0.0};
  }

 private:
  std::string crash_;
  bool armed_ = false;
};

}  // namespace

VERTISIM_PLUGINS(sdk::entry<CrashingWind>("wind.crashing", "0.1.0",
                                          "calm, but crashes its process on chosen seeds"))
