# Installs VertiSim++ into a scratch prefix, builds tests/app/external_plugin against it with
# find_package(vertisim), and checks that the host finds, loads and configures the plugin.
include("${CMAKE_CURRENT_LIST_DIR}/script_test_support.cmake")

file(REMOVE_RECURSE "${WORK_DIR}")
run(${CMAKE_COMMAND} --install "${BUILD_DIR}" --prefix "${WORK_DIR}/prefix")
run(${CMAKE_COMMAND} -S "${SOURCE_DIR}/tests/app/external_plugin" -B "${WORK_DIR}/build"
    "-DCMAKE_PREFIX_PATH=${WORK_DIR}/prefix" -DCMAKE_BUILD_TYPE=Release)
run(${CMAKE_COMMAND} --build "${WORK_DIR}/build")

run("${CLI}" plugins --plugin-path "${WORK_DIR}/build")
if(NOT last_output MATCHES "wind.external_gust +wind +0.1.0")
  message(FATAL_ERROR "the external plugin is not listed:\n${last_output}")
endif()
if(last_output MATCHES "refused")
  message(FATAL_ERROR "a library was refused:\n${last_output}")
endif()

run("${CLI}" validate "${SOURCE_DIR}/scenarios/monterey.yaml" --plugin-path "${WORK_DIR}/build"
    --set plugins.wind.plugin=wind.external_gust --set "plugins.wind.params={speed: 15 mph, gust: 3 mph}")

# `cmake --install` puts the plugin into the prefix's plugin folder, where the prefix's own
# binary finds it with no --plugin-path (this prefix lies inside the build tree: the install
# layout still wins over the build tree).
run(${CMAKE_COMMAND} --install "${WORK_DIR}/build")
if(NOT EXISTS "${WORK_DIR}/prefix/lib/vertisim/plugins/libexternal_gust_wind.so")
  message(FATAL_ERROR "the external plugin was not installed into the prefix's plugin folder")
endif()
run("${WORK_DIR}/prefix/bin/vertisim" plugins)
if(NOT last_output MATCHES "wind.external_gust +wind +0.1.0 +[^\n]*/prefix/lib/vertisim/plugins/libexternal_gust_wind.so")
  message(FATAL_ERROR "the installed external plugin is not listed by the installed binary:\n${last_output}")
endif()
if(last_output MATCHES "build tree")
  message(FATAL_ERROR "the installed binary searched the build tree:\n${last_output}")
endif()
run("${WORK_DIR}/prefix/bin/vertisim" validate "${SOURCE_DIR}/scenarios/monterey.yaml"
    --set plugins.wind.plugin=wind.external_gust --set "plugins.wind.params={speed: 15 mph, gust: 3 mph}")
message(STATUS "external plugin built against the installed SDK and accepted by the host")
