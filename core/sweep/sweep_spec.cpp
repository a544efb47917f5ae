#include "sweep/sweep_spec.hpp"

#include <algorithm>
#include <set>

#include "config/overrides.hpp"
#include "config/yaml_tree.hpp"
#include "vertisim/sdk/params.hpp"

namespace vertisim::sweep {
namespace {

namespace fs = std::filesystem;
using sdk::ParamError;
using sdk::ParamNode;
using sdk::Params;

bool is_name(const std::string& s) {
  return !s.empty() && s.find_first_not_of(
                           "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz"
                           "0123456789_.-") == std::string::npos;
}

// A value as YAML text that `--set key=<text>` reads back as the same tree.
std::string yaml_text(const ParamNode& value) {
  if (value.type == ParamNode::Type::null) return "";
  std::string text = config::to_yaml(value);
  while (!text.empty() && text.back() == '\n') text.pop_back();
  return text;
}

// The same on one line, for labels.
std::string one_line(const ParamNode& value) {
  if (value.type == ParamNode::Type::scalar) return value.scalar;
  std::string text = yaml_text(value), out;
  for (char c : text) {
    if (c == '\n') {
      out += "; ";
    } else if (c != ' ' || out.empty() || out.back() != ' ') {
      out += c;
    }
  }
  return out;
}

// The entries of a map `{key.path: value, ...}` as assignments; a key path must be non-empty
// and its components too (the scenario's own loader checks that the keys exist).
std::vector<Assignment> assignments_of(const ParamNode& map, const std::string& path) {
  if (map.type == ParamNode::Type::null) return {};
  if (map.type != ParamNode::Type::map)
    throw ParamError(
        map.mark, path,
        std::string("expected a map of key.path: value, found a ") + sdk::to_string(map.type),
        "write {plugins.dispatch.plugin: dispatch.optimized}");
  std::vector<Assignment> out;
  for (const auto& e : map.entries) {
    if (e.key.empty() || e.key.front() == '.' || e.key.back() == '.' ||
        e.key.find("..") != std::string::npos)
      throw ParamError(e.key_mark, path + "." + e.key, "not a key path",
                       "write dotted keys, e.g. plugins.dispatch.params.max_wait");
    out.push_back({e.key + "=" + yaml_text(e.value), path + "." + e.key, e.value.mark.file,
                   e.value.mark.line, e.value.mark.column});
  }
  return out;
}

}  // namespace

std::size_t SweepSpec::cells() const {
  std::size_t n = 1;
  for (const GridAxis& a : axes) n *= a.values.size();
  return n;
}

std::vector<std::size_t> SweepSpec::levels(std::size_t cell) const {
  std::vector<std::size_t> out(axes.size());
  for (std::size_t i = axes.size(); i-- > 0;) {
    out[i] = cell % axes[i].values.size();
    cell /= axes[i].values.size();
  }
  return out;
}

std::string SweepSpec::cell_label(std::size_t cell) const {
  if (axes.empty()) return "all";
  const auto level = levels(cell);
  std::string out;
  for (std::size_t i = 0; i < axes.size(); ++i)
    out += (i ? ", " : "") + axes[i].key_path + "=" + axes[i].labels[level[i]];
  return out;
}

SweepSpec load_sweep(const fs::path& file, const std::vector<std::string>& overrides) {
  ParamNode document = config::load_yaml_file(file);
  for (const auto& assignment : overrides) config::apply_override(document, assignment);
  if (document.type != ParamNode::Type::map)
    throw ParamError({file.string(), 1, 1}, "", "expected a sweep (a map of keys)",
                     "see docs/sweep.md");
  SweepSpec s;
  s.source_file = fs::absolute(file).lexically_normal();
  const Params root(document, "");

  s.name = root.require_string("name");
  if (!is_name(s.name)) root.fail("name", "expected [A-Za-z0-9_.-]+, found '" + s.name + "'");
  const std::string scenario = root.require_string("scenario");
  s.scenario_file = (s.source_file.parent_path() / scenario).lexically_normal();
  if (!fs::is_regular_file(s.scenario_file))
    root.fail("scenario", "no scenario file '" + s.scenario_file.string() + "'",
              "the path is relative to the sweep file");

  root.allow({"set", "variants", "grid"});
  if (const ParamNode* set = document.find("set")) s.set = assignments_of(*set, "set");

  const ParamNode* variants = document.find("variants");
  if (!variants || variants->type != ParamNode::Type::map || variants->entries.empty())
    throw ParamError(variants ? variants->mark : root.mark(), "variants",
                     "expected a map of at least one variant, NAME: {key.path: value}",
                     "e.g. variants: {on_demand: {plugins.dispatch.plugin: dispatch.on_demand}}");
  for (const auto& e : variants->entries) {
    if (!is_name(e.key))
      throw ParamError(e.key_mark, "variants." + e.key,
                       "a variant's name must be letters, digits, '_', '.' or '-'");
    s.variants.push_back({e.key, assignments_of(e.value, "variants." + e.key)});
  }

  s.baseline = root.string("baseline", s.variants.front().name);
  std::vector<std::string> names;
  for (const auto& v : s.variants) names.push_back(v.name);
  if (std::find(names.begin(), names.end(), s.baseline) == names.end()) {
    const auto near = sdk::closest_match(s.baseline, names);
    root.fail("baseline", "no variant named '" + s.baseline + "'",
              near ? "did you mean '" + *near + "'?" : "name one of the variants");
  }

  if (const ParamNode* grid = document.find("grid"); grid && grid->type != ParamNode::Type::null) {
    if (grid->type != ParamNode::Type::map)
      throw ParamError(grid->mark, "grid", "expected a map of key.path: [values]",
                       "e.g. grid: {fleet.size: [24, 32]}");
    std::set<std::string> seen;
    for (const auto& e : grid->entries) {
      const std::string path = "grid." + e.key;
      if (e.value.type != ParamNode::Type::sequence || e.value.items.empty())
        throw ParamError(e.value.mark, path, "expected a non-empty list of values",
                         "e.g. " + e.key + ": [24, 32]");
      GridAxis axis{e.key, {}, {}};
      for (const ParamNode& v : e.value.items) {
        axis.values.push_back(yaml_text(v));
        axis.labels.push_back(one_line(v));
        if (!seen.insert(e.key + "\n" + axis.values.back()).second)
          throw ParamError(v.mark, path, "the value '" + axis.labels.back() + "' is listed twice");
      }
      s.axes.push_back(std::move(axis));
    }
  }

  s.replications = static_cast<int>(root.integer("replications", 1, {1, 100000}));
  s.first_seed = static_cast<std::uint64_t>(root.integer("first_seed", 1, {0, 9.0e15}));
  s.metrics = root.strings("metrics");
  s.jobs = static_cast<unsigned>(root.integer("jobs", 0, {0, 4096}));
  s.tables = root.boolean("tables", false);
  s.output_dir = root.string("output", "out/" + s.name);
  if (s.output_dir.empty()) root.fail("output", "expected a folder, found ''");

  if (auto slurm = root.optional_child("slurm")) {
    s.slurm.shards = static_cast<int>(slurm->integer("shards", 0, {0, 100000}));
    s.slurm.partition = slurm->string("partition", "");
    s.slurm.time = slurm->string("time", "");
    s.slurm.mem = slurm->string("mem", "");
    s.slurm.account = slurm->string("account", "");
    s.slurm.cpus_per_task = static_cast<int>(slurm->integer("cpus_per_task", 1, {1, 4096}));
    s.slurm.options = slurm->strings("options");
    for (const std::string& o : s.slurm.options)
      if (o.rfind("--", 0) != 0)
        slurm->fail("options", "'" + o + "' is not an sbatch option", "write --key=value");
  }
  root.check_no_unknown_keys();

  const std::size_t runs = s.variants.size() * s.cells() * static_cast<std::size_t>(s.replications);
  if (runs > 1000000)
    root.fail("replications",
              "the sweep expands to " + std::to_string(runs) + " runs, more than 1000000",
              "split it into several sweeps");
  return s;
}

}  // namespace vertisim::sweep
