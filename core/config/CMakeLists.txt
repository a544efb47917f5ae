# Scenario loading: YAML -> sdk::ParamNode tree -> validated Scenario (plain structs), plus the
# `--set key.path=value` overrides and UTC time parsing.
add_library(vertisim_config STATIC
  overrides.cpp
  scenario.cpp
  time_parse.cpp
  yaml_tree.cpp)
target_include_directories(vertisim_config PUBLIC ${PROJECT_SOURCE_DIR}/core)
target_link_libraries(vertisim_config
  PUBLIC vertisim_sdk vertisim_geo
  PRIVATE yaml-cpp)
