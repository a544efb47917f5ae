// Fuzz target: the scenario loader and --set overrides (core/config). The input is a YAML
// scenario, optionally followed by a line "%%" and one `key.path=value` override per line, as
// `vertisim run FILE --set ...` takes them; the tree is parsed, round-tripped through to_yaml
// (whose result must parse back to the same tree and be written again the same), overridden and
// validated.

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "config/overrides.hpp"
#include "config/scenario.hpp"
#include "config/yaml_tree.hpp"
#include "fuzz_support.hpp"

namespace {

using namespace vertisim;

struct Input {
  std::string_view yaml;
  std::vector<std::string_view> overrides;
};

Input split(std::string_view text) {
  Input input{text, {}};
  const std::string_view marker = "\n%%\n";
  const std::size_t at = text.find(marker);
  if (at == std::string_view::npos) return input;
  input.yaml = text.substr(0, at + 1);
  std::string_view rest = text.substr(at + marker.size());
  while (!rest.empty()) {
    const std::size_t end = rest.find('\n');
    input.overrides.push_back(rest.substr(0, end));
    if (end == std::string_view::npos) break;
    rest.remove_prefix(end + 1);
  }
  return input;
}

bool same_tree(const sdk::ParamNode& a, const sdk::ParamNode& b) {
  if (a.type != b.type || a.scalar != b.scalar || a.items.size() != b.items.size() ||
      a.entries.size() != b.entries.size())
    return false;
  for (std::size_t i = 0; i < a.items.size(); ++i)
    if (!same_tree(a.items[i], b.items[i])) return false;
  for (std::size_t i = 0; i < a.entries.size(); ++i)
    if (a.entries[i].key != b.entries[i].key || !same_tree(a.entries[i].value, b.entries[i].value))
      return false;
  return true;
}

// to_yaml promises, for every tree parse_yaml gives (whose strings it has checked to be UTF-8),
// a text that parses back to the same tree (marks aside) and is written again the same.
void check_round_trip(const sdk::ParamNode& tree) {
  std::string emitted;
  try {
    emitted = config::to_yaml(tree);
  } catch (const std::runtime_error& e) {
    std::fprintf(stderr, "to_yaml refused a parsed tree: %s\n", e.what());
    fuzz::check(false, "to_yaml(tree) writes the tree");
  }
  sdk::ParamNode back;
  try {
    back = config::parse_yaml(emitted, "emitted.yaml");
  } catch (const std::runtime_error& e) {
    std::fprintf(stderr, "to_yaml wrote YAML its parser refuses: %s\n--- emitted:\n%s\n", e.what(),
                 emitted.c_str());
    fuzz::check(false, "to_yaml(tree) parses");
  }
  if (!same_tree(back, tree)) {
    std::fprintf(stderr, "--- to_yaml(tree):\n%s\n--- reads back as:\n%s\n", emitted.c_str(),
                 config::to_yaml(back).c_str());
    fuzz::check(false, "parse_yaml(to_yaml(tree)) == tree");
  }
  const std::string again = config::to_yaml(back);
  if (again != emitted) {
    std::fprintf(stderr, "--- to_yaml(tree):\n%s\n--- to_yaml(parse_yaml(to_yaml(tree))):\n%s\n",
                 emitted.c_str(), again.c_str());
    fuzz::check(false, "to_yaml(parse_yaml(to_yaml(tree))) == to_yaml(tree)");
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const Input input = split(fuzz::as_text(data, size));
  sdk::ParamNode tree;
  try {
    tree = config::parse_yaml(input.yaml, "fuzz.yaml");
  } catch (const std::runtime_error&) {
    return 0;
  }
  check_round_trip(tree);

  fuzz::expect_accept_or_reject([&] {
    for (const std::string_view assignment : input.overrides)
      config::apply_override(tree, assignment);
    const config::Scenario scenario =
        config::parse_scenario(std::move(tree), "fuzz.yaml", "/nonexistent/vertisim-fuzz");
    (void)scenario.as_yaml();
    (void)scenario.info();
  });
  return 0;
}
