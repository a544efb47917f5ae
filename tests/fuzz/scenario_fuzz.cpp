// Fuzz target: the scenario loader and --set overrides (core/config). The input is a YAML
// scenario, optionally followed by a line "%%" and one `key.path=value` override per line, as
// `vertisim run FILE --set ...` takes them; the tree is parsed, round-tripped through to_yaml
// (whose result must parse back to the same text), overridden and validated.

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

bool has_control(std::string_view s) {
  for (const char c : s)
    if ((static_cast<unsigned char>(c) < 0x20 && c != '\n' && c != '\t') || c == 0x7f ||
        static_cast<unsigned char>(c) >= 0x80)
      return true;
  return false;
}

// Whether a key or scalar of `node` holds a control character other than tab and newline, or a
// byte above 0x7f. yaml-cpp's emitter writes the former unquoted (a lone "\r" comes out as a
// plain "\r", which reads back as null) and rewrites invalid UTF-8, so to_yaml's round trip does
// not hold for them yet: the round-trip check below skips these trees (a known finding,
// tests/fuzz/README.md).
bool has_control(const sdk::ParamNode& node) {
  if (node.type == sdk::ParamNode::Type::scalar) return has_control(node.scalar);
  for (const auto& item : node.items)
    if (has_control(item)) return true;
  for (const auto& e : node.entries)
    if (has_control(e.key) || has_control(e.value)) return true;
  return false;
}

// to_yaml promises a text that parses back to the same tree.
void check_round_trip(const sdk::ParamNode& tree) {
  const std::string emitted = config::to_yaml(tree);
  std::string again;
  try {
    again = config::to_yaml(config::parse_yaml(emitted, "emitted.yaml"));
  } catch (const std::runtime_error& e) {
    std::fprintf(stderr, "to_yaml wrote YAML its parser refuses: %s\n--- emitted:\n%s\n", e.what(),
                 emitted.c_str());
    fuzz::check(false, "to_yaml(tree) parses");
  }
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
  if (!has_control(tree)) check_round_trip(tree);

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
