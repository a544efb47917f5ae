# Scenario loading: YAML -> sdk::ParamNode tree -> validated Scenario (plain structs), plus the
# `--set key.path=value` overrides (UTC times are parsed by the SDK, vertisim/sdk/utc_time.hpp).
add_library(vertisim_config STATIC
  content_hash.cpp
  overrides.cpp
  scenario.cpp
  yaml_tree.cpp)
target_include_directories(vertisim_config PUBLIC ${PROJECT_SOURCE_DIR}/core)
target_link_libraries(vertisim_config
  PUBLIC vertisim_sdk vertisim_geo
  PRIVATE yaml-cpp)
