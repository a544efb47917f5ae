#include "app/sweep_runs.hpp"

#include "app/scenario_run.hpp"
#include "app/variant_scenario.hpp"
#include "config/content_hash.hpp"

#include <map>
#include <optional>

namespace vertisim::app {

namespace {

std::vector<config::LabelledOverride> labelled(const std::vector<sweep::Assignment>& list) {
  std::vector<config::LabelledOverride> out;
  for (const auto& a : list) out.push_back({a.text, a.label});
  return out;
}

}  // namespace

SweepExpansion expand_sweep(const sweep::SweepSpec& spec, const plugin::PluginCatalog& catalog) {
  const std::vector<config::LabelledOverride> before = labelled(spec.set);
  config::Scenario base;
  try {
    base = config::load_scenario_labelled(spec.scenario_file, before);
  } catch (const sdk::ParamError& e) {
    for (const sweep::Assignment& a : spec.set)
      if (e.mark().file == a.label)
        throw sdk::ParamError({a.file, a.line, a.column}, e.key_path(), e.problem(), e.hint());
    throw;
  }
  SweepExpansion out;
  const std::size_t cells = spec.cells();
  for (std::size_t v = 0; v < spec.variants.size(); ++v) {
    const sweep::SweepVariant& variant = spec.variants[v];
    for (std::size_t c = 0; c < cells; ++c) {
      // The variant's assignments and the cell's values may both swap plugins.
      std::vector<config::LabelledOverride> swapping = labelled(variant.assignments);
      const auto levels = spec.levels(c);
      for (std::size_t a = 0; a < spec.axes.size(); ++a)
        swapping.push_back({spec.axes[a].key_path + "=" + spec.axes[a].values[levels[a]],
                            spec.source_file.filename().string() + ": grid." +
                                spec.axes[a].key_path + "[" + std::to_string(levels[a]) + "]"});
      // An error in one of the sweep's own assignments points at it in the sweep file.
      const auto located = [&](const sdk::ParamError& e) {
        for (const auto* list : {&spec.set, &variant.assignments})
          for (const sweep::Assignment& a : *list)
            if (e.mark().file == a.label)
              return sdk::ParamError(
                  {a.file, a.line, a.column}, e.key_path(), e.problem(),
                  e.hint().empty() ? "in " + a.label : e.hint() + "; in " + a.label);
        return sdk::ParamError(e.mark(), e.key_path(), e.problem(),
                               (e.hint().empty() ? "" : e.hint() + "; ") + "in variant '" +
                                   variant.name + "', cell " + spec.cell_label(c));
      };
      std::optional<VariantScenario> loaded;
      try {
        loaded = load_variant_scenario(spec.scenario_file, base, before, swapping, {},
                                       "variants." + variant.name + " (reset)");
        load_plugins(catalog, loaded->scenario);  // every parameter checked before any run
      } catch (const sdk::ParamError& e) {
        throw located(e);
      }
      const config::Scenario& s = loaded->scenario;
      std::vector<std::string> plugins;
      for (const config::PluginChoice* slot : plugin_slots(s)) {
        const plugin::PluginInfo* info = catalog.find(slot->name);
        plugins.push_back(slot->name + "@" + (info ? info->version : std::string("?")));
      }
      // The scenario as run, but for its seed, which each replication sets.
      const std::string yaml = s.as_yaml();
      for (int r = 0; r < spec.replications; ++r) {
        sweep::SweepRun run;
        run.position = out.runs.size();
        run.variant = v;
        run.cell = c;
        run.seed = spec.first_seed + static_cast<std::uint64_t>(r);
        run.plugins = plugins;
        config::ContentHash h;
        h.add("vertisim run").add(yaml).add(std::to_string(run.seed));
        for (const auto& p : plugins) h.add(p);
        run.id = h.hex();
        out.runs.push_back(std::move(run));
      }
      out.overrides.push_back(std::move(loaded->overrides));
    }
  }
  // Two variants (or cells) that resolve to the same scenario would share their runs' ids.
  std::map<std::string, std::size_t> first;
  for (const auto& r : out.runs)
    if (const auto [it, fresh] = first.emplace(r.id, r.position); !fresh) {
      const auto& other = out.runs[it->second];
      throw sdk::ParamError({spec.source_file.string(), 0, 0}, "variants",
                            "variant '" + spec.variants[other.variant].name + "' in cell '" +
                                spec.cell_label(other.cell) + "' and variant '" +
                                spec.variants[r.variant].name + "' in cell '" +
                                spec.cell_label(r.cell) + "' run the same scenario",
                            "make them differ, or drop one");
    }
  return out;
}

std::vector<sweep::SweepRun> shard_of(const std::vector<sweep::SweepRun>& runs, int k, int n) {
  std::vector<sweep::SweepRun> out;
  for (const auto& r : runs)
    if (static_cast<int>(r.position % static_cast<std::size_t>(n)) == k - 1) out.push_back(r);
  return out;
}

}  // namespace vertisim::app
