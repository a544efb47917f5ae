#pragma once
// Command-line overrides of a scenario tree: `--set key.path=value`.
//
//   network.vertiports.1.from.distance=100 mi   numeric components index lists (0-based)
//   fleet.placement={A: 3, B: 5}                the value is parsed as YAML (here a flow map)
//   plugins.wind.params.speed=30 mph            ... so this is the scalar "30 mph"
//   plugins.wind.params.gust=                   an empty value is null, i.e. "not set"
//
// Missing map keys along the path are created (a typo thus becomes a new key, which scenario
// validation reports as unknown with a suggestion). A list index may be the list's size, which
// appends. Errors (no '=', an empty path or path component, an index out of range, indexing into
// a scalar, YAML syntax in the value) are sdk::ParamError with file label "--set", the column in
// the assignment, and the key path up to the failing component. Values keep marks into the
// assignment ("--set:1:<column>"), so later validation errors point at the override. A caller
// that applies overrides from elsewhere (a `vertisim compare` variant) passes its own `label`,
// which then replaces "--set" in every mark and error (and the "in --set '...'" hint is left out:
// the label names the assignment).

#include <string_view>

#include "vertisim/sdk/params.hpp"

namespace vertisim::config {

void apply_override(sdk::ParamNode& root, std::string_view assignment,
                    std::string_view label = "--set");

}  // namespace vertisim::config
