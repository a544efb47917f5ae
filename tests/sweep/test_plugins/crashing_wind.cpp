// A deliberately broken wind plugin for the sweep's isolation tests: a calm wind that, on the
// seeds listed in `on_seeds`, ends its process at the first wind query — by a segmentation
// fault, abort() or exit(0) — the ways a plugin can take down the run it is part of.
//
// On the seeds of `hold_on_seeds` the first wind query instead waits until the file `hold_until`
// exists, having created `<hold_until>.held`: a sweep test can then stop the sweep while that run
// is certainly in flight, however slowly a loaded machine runs the others, and release it (the
// same parameters, so the same run ids) for the resumed sweep.
#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

#include "vertisim/sdk/wind_model.hpp"

namespace {

namespace sdk = vertisim::sdk;

bool listed(const std::vector<double>& seeds, std::uint64_t seed) {
  for (double s : seeds)
    if (static_cast<std::uint64_t>(s) == seed) return true;
  return false;
}

class CrashingWind final : public sdk::WindModel {
 public:
  static sdk::ParamSpecList parameters() {
    static constexpr sdk::ParamSpec specs[] = {
        {"crash", sdk::ParamKind::choice, "", "segfault", "segfault, abort, exit",
         "how the process ends"},
        {"on_seeds", sdk::ParamKind::list, "integers", "[]", "",
         "the scenario seeds whose runs crash"},
        {"hold_on_seeds", sdk::ParamKind::list, "integers", "[]", "",
         "the scenario seeds whose runs wait for hold_until at their first wind query"},
        {"hold_until", sdk::ParamKind::string, "", "", "",
         "the file whose existence lets held runs go on; <file>.held marks a waiting run"},
    };
    return sdk::param_list(specs);
  }
  void configure(const sdk::PluginContext& context) override {
    crash_ = context.params.choice("crash", {"segfault", "abort", "exit"}, "segfault");
    armed_ = listed(context.params.numbers("on_seeds"), context.scenario.seed);
    release_ = context.params.string("hold_until", "");
    held_.store(!release_.empty() &&
                listed(context.params.numbers("hold_on_seeds"), context.scenario.seed));
  }
  sdk::WindVector wind(const sdk::WindQuery&) const override {
    if (armed_) {
      if (crash_ == "abort") std::abort();
      if (crash_ == "exit") std::exit(0);
      std::raise(SIGSEGV);
    }
    if (held_.exchange(false)) {  // once per run: later queries go straight on
      if (!std::filesystem::exists(release_)) {
        std::ofstream(release_ + ".held") << "held\n";
        // Ends with the process: the sweep's SIGTERM, or SIGKILL when the sweep dies (PDEATHSIG).
        while (!std::filesystem::exists(release_))
          std::this_thread::sleep_for(std::chrono::milliseconds(10));
      }
    }
    return {0.0, 0.0};
  }

 private:
  std::string crash_;
  bool armed_ = false;
  std::string release_;
  mutable std::atomic<bool> held_{false};
};

}  // namespace

VERTISIM_PLUGINS(sdk::entry<CrashingWind>("wind.crashing", "0.1.0",
                                          "calm, but crashes or holds its process on chosen seeds"))
