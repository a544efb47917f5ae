// vertisim new-plugin KIND NAME [DIR]: scaffolds an out-of-tree plugin project from the
// templates embedded in the binary (core/app/templates/, see templates.hpp).

#include <algorithm>
#include <array>
#include <cctype>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "app/commands.hpp"
#include "app/templates.hpp"

namespace vertisim::app {
namespace {

namespace fs = std::filesystem;

// What differs between the kinds beyond their template folder.
struct KindFacts {
  std::string_view kind;
  std::string_view header;   // the interface's SDK header
  std::string_view summary;  // the manifest's one line
  std::string_view usage;    // a command line that uses the plugin (README)
};

constexpr std::string_view kScenario = "<prefix>/share/vertisim/scenarios/monterey.yaml";

const std::array<KindFacts, 7>& kinds() {
  static const std::array<KindFacts, 7> facts{{
      {"wind", "wind_model.hpp", "steady uniform wind (scaffolded)",
       "vertisim run SCENARIO --plugin-path build --set plugins.wind.plugin=@NAME@ \\\n  --set "
       "'plugins.wind.params={}'"},
      {"aircraft", "aircraft_model.hpp", "constant power per flight phase (scaffolded)",
       "vertisim run SCENARIO --plugin-path build --set plugins.aircraft.plugin=@NAME@ \\\n  --set "
       "'plugins.aircraft.params={}'"},
      {"charger", "charger_model.hpp", "constant charging power (scaffolded)",
       "vertisim run SCENARIO --plugin-path build --set plugins.charger.plugin=@NAME@ \\\n  --set "
       "'plugins.charger.params={}'"},
      {"demand", "demand_model.hpp", "uniform random arrivals per direction (scaffolded)",
       "vertisim run SCENARIO --plugin-path build --set plugins.demand.plugin=@NAME@ \\\n  --set "
       "'plugins.demand.params={}'"},
      {"dispatch", "dispatch_policy.hpp", "fly waiting passengers, charge when short (scaffolded)",
       "vertisim run SCENARIO --plugin-path build --set plugins.dispatch.plugin=@NAME@ \\\n  --set "
       "'plugins.dispatch.params={}'\n"
       "vertisim compare SCENARIO --plugin-path build \\\n"
       "  --variant 'on_demand: plugins.dispatch.plugin=dispatch.on_demand' \\\n"
       "  --variant '@MODEL@: plugins.dispatch.plugin=@NAME@'"},
      {"output", "output_sink.hpp", "row counts and metrics as text (scaffolded)",
       "vertisim run SCENARIO --plugin-path build --set 'outputs.sinks=[{plugin: @NAME@}]'"},
      {"planner", "fleet_planner.hpp", "fleet planner starting point (scaffolded)",
       "vertisim plan SCENARIO --plugin-path build --set plugins.planner.plugin=@NAME@ \\\n  --set "
       "'plugins.planner.params={}'"},
  }};
  return facts;
}

std::string kind_list() {
  std::string out;
  for (const auto& k : kinds()) out += (out.empty() ? "" : ", ") + std::string(k.kind);
  return out;
}

void replace_all(std::string& text, std::string_view from, std::string_view to) {
  for (std::size_t at = text.find(from); at != std::string::npos;
       at = text.find(from, at + to.size()))
    text.replace(at, from.size(), to);
}

bool valid_model(std::string_view model) {
  if (model.empty() || !std::islower(static_cast<unsigned char>(model.front()))) return false;
  return std::all_of(model.begin(), model.end(), [](char c) {
    return std::islower(static_cast<unsigned char>(c)) ||
           std::isdigit(static_cast<unsigned char>(c)) || c == '_';
  });
}

// my_policy -> MyPolicy
std::string class_name(std::string_view model) {
  std::string out;
  bool upper = true;
  for (char c : model) {
    if (c == '_') {
      upper = true;
      continue;
    }
    out += upper ? static_cast<char>(std::toupper(static_cast<unsigned char>(c))) : c;
    upper = false;
  }
  return out;
}

// "0.1.0" -> "0.1": the project asks for the SDK's major.minor (SameMinorVersion).
std::string major_minor(std::string_view version) {
  const auto first = version.find('.');
  const auto second = first == std::string_view::npos ? first : version.find('.', first + 1);
  return std::string(version.substr(0, second));
}

int bad_input(const std::string& message) {
  std::fflush(stdout);
  std::fprintf(stderr, "vertisim: error: new-plugin: %s\n", message.c_str());
  return 2;
}

}  // namespace

int new_plugin_command(const NewPluginOptions& options) {
  const auto facts = std::find_if(kinds().begin(), kinds().end(),
                                  [&](const KindFacts& k) { return k.kind == options.kind; });
  if (facts == kinds().end())
    return bad_input("unknown kind '" + options.kind + "' (kinds: " + kind_list() + ")");

  std::string name = options.name;
  const std::string prefix = options.kind + ".";
  if (name.find('.') == std::string::npos) name = prefix + name;
  if (name.rfind(prefix, 0) != 0)
    return bad_input("the name '" + options.name + "' of a " + options.kind +
                     " plugin must start with '" + prefix + "' (e.g. " + prefix + "my_model)");
  const std::string model = name.substr(prefix.size());
  if (!valid_model(model))
    return bad_input("the name '" + options.name + "': after '" + prefix +
                     "' give a lower-case identifier: a letter, then letters, digits or '_'");

  const fs::path dir = options.dir.empty() ? fs::path(model) : options.dir;
  std::error_code ec;
  if (fs::exists(dir, ec)) {
    if (!fs::is_directory(dir, ec))
      return bad_input("'" + dir.string() + "' exists and is not a folder");
    if (!fs::is_empty(dir, ec))
      return bad_input("'" + dir.string() +
                       "' is not empty; refusing to overwrite it (give a new or empty folder)");
  }

  std::string usage(facts->usage);
  replace_all(usage, "SCENARIO", kScenario);
  const std::vector<std::pair<std::string_view, std::string>> values{
      {"@USAGE@", usage},  // first: it holds placeholders itself
      {"@NAME@", name},
      {"@KIND@", options.kind},
      {"@MODEL@", model},
      {"@CLASS@", class_name(model)},
      {"@TARGET@", options.kind + "_" + model},
      {"@VERSION@", major_minor(VERTISIM_VERSION)},
      {"@HEADER@", std::string(facts->header)},
      {"@SUMMARY@", std::string(facts->summary)},
  };
  auto fill = [&](std::string text) {
    for (const auto& [key, value] : values) replace_all(text, key, value);
    return text;
  };

  fs::create_directories(dir);
  std::vector<fs::path> written;
  for (const TemplateFile& file : plugin_templates()) {
    const std::string_view path = file.path;
    const auto slash = path.find('/');
    const std::string_view folder = path.substr(0, slash);
    if (folder != "common" && folder != options.kind) continue;
    std::string target(path.substr(slash + 1));
    if (target.rfind("plugin", 0) == 0) target = model + target.substr(6);
    const fs::path out_path = dir / target;
    std::ofstream out(out_path, std::ios::binary);
    out << fill(std::string(file.text));
    out.close();
    if (!out) throw std::runtime_error("cannot write " + out_path.string());
    written.push_back(out_path);
  }

  std::printf("created the %s plugin %s in %s:\n", options.kind.c_str(), name.c_str(),
              dir.string().c_str());
  for (const auto& path : written) std::printf("  %s\n", path.string().c_str());
  std::printf(
      "next:\n"
      "  cmake -S %s -B %s/build -DCMAKE_PREFIX_PATH=<prefix where VertiSim++ is installed>\n"
      "  cmake --build %s/build && ctest --test-dir %s/build\n"
      "  vertisim --plugin-path %s/build plugins\n",
      dir.string().c_str(), dir.string().c_str(), dir.string().c_str(), dir.string().c_str(),
      dir.string().c_str());
  return 0;
}

}  // namespace vertisim::app
