#pragma once
// Helpers for the plugin tests: parameter trees written by hand, and configure() called the
// way the host calls it (then the unknown-key check). They are the SDK test kit's
// (vertisim/sdk/testing.hpp), which out-of-tree plugins use too.

#include <initializer_list>
#include <string>
#include <utility>

#include "vertisim/sdk/testing.hpp"

namespace vertisim::test {

// The SDK test kit's helpers (vertisim/sdk/testing.hpp), under the names the tests use.
inline sdk::ParamNode params_map(
    std::initializer_list<std::pair<std::string, std::string>> scalars = {}) {
  return sdk::testing::params(scalars);
}
using sdk::testing::configure;
using sdk::testing::maps_list;
using sdk::testing::network;
using sdk::testing::params_list;
inline sdk::ScenarioInfo test_scenario() {
  return sdk::testing::scenario();
}

}  // namespace vertisim::test
