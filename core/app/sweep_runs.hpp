#pragma once
// A sweep's expansion into runs: every variant × grid cell × replication, in this order, each
// with the scenario it runs and a stable id (docs/sweep.md). Expanding checks everything a run
// could fail on before it starts: each (variant, cell) scenario is loaded and its plugins
// configured, so bad input costs no runs.

#include <vector>

#include "config/scenario.hpp"
#include "plugin/catalog.hpp"
#include "sweep/sweep_database.hpp"
#include "sweep/sweep_spec.hpp"

namespace vertisim::app {

struct SweepExpansion {
  std::vector<sweep::SweepRun> runs;
  // The overrides of the scenario file of each (variant, cell), seed excluded, in the order
  // applied; index variant * cells + cell. What a run's process gets as --set.
  std::vector<std::vector<config::LabelledOverride>> overrides;

  const std::vector<config::LabelledOverride>& overrides_of(const sweep::SweepRun& run,
                                                            std::size_t cells) const {
    return overrides[run.variant * cells + run.cell];
  }
};

// Throws sdk::ParamError (located in the sweep file or the scenario) on bad input and
// plugin::PluginError when a plugin refuses its configuration.
SweepExpansion expand_sweep(const sweep::SweepSpec& spec, const plugin::PluginCatalog& catalog);

// The runs of shard `k` of `n` (1-based): positions p with p mod n = k - 1, so that every shard
// gets a share of every variant.
std::vector<sweep::SweepRun> shard_of(const std::vector<sweep::SweepRun>& runs, int k, int n);

}  // namespace vertisim::app
