# Installs VertiSim++ into a scratch prefix and, with the installed binary, scaffolds a plugin
# project of every kind (`vertisim new-plugin`); configures and builds each against the
# installed SDK (find_package(vertisim) through CMAKE_PREFIX_PATH), one after another with -j1,
# runs its unit test, checks the host loads all of them, and runs a shipped scenario with the
# scaffolded dispatch policy. Also: a non-empty folder and a bad kind or name are refused (exit 2).
include("${CMAKE_CURRENT_LIST_DIR}/script_test_support.cmake")
function(expect_bad_input pattern)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT code EQUAL 2 OR NOT err MATCHES "${pattern}")
    message(FATAL_ERROR "expected exit 2 and '${pattern}' from ${ARGN}, got ${code}:\n${out}\n${err}")
  endif()
endfunction()

file(REMOVE_RECURSE "${WORK_DIR}")
set(prefix "${WORK_DIR}/prefix")
run(${CMAKE_COMMAND} --install "${BUILD_DIR}" --prefix "${prefix}")
set(cli "${prefix}/bin/vertisim")
if(NOT EXISTS "${prefix}/include/vertisim/sdk/testing.hpp")
  message(FATAL_ERROR "the SDK test kit vertisim/sdk/testing.hpp is not installed")
endif()

set(kinds wind aircraft charger demand dispatch output planner)
set(plugin_paths "")
foreach(kind IN LISTS kinds)
  set(project "${WORK_DIR}/projects/${kind}")
  run("${cli}" new-plugin ${kind} ${kind}.my_${kind} "${project}")
  foreach(file CMakeLists.txt README.md scenario.yaml manifest.cpp my_${kind}.hpp my_${kind}.cpp
      my_${kind}_test.cpp)
    if(NOT EXISTS "${project}/${file}")
      message(FATAL_ERROR "new-plugin ${kind} did not write ${file}")
    endif()
  endforeach()
  file(READ "${project}/CMakeLists.txt" cmakelists)
  if(NOT cmakelists MATCHES "find_package\\(vertisim [0-9.]+ REQUIRED\\)")
    message(FATAL_ERROR "the ${kind} project does not find_package(vertisim):\n${cmakelists}")
  endif()
  run(${CMAKE_COMMAND} -S "${project}" -B "${project}/build" "-DCMAKE_PREFIX_PATH=${prefix}")
  run(${CMAKE_COMMAND} --build "${project}/build" -j1)
  run(${CMAKE_CTEST_COMMAND} --test-dir "${project}/build" --output-on-failure)
  if(NOT last_output MATCHES "100% tests passed")
    message(FATAL_ERROR "the ${kind} project's unit test did not pass:\n${last_output}")
  endif()
  list(APPEND plugin_paths --plugin-path "${project}/build")
endforeach()

# The host loads every scaffolded plugin, with its kind.
run("${cli}" plugins ${plugin_paths})
foreach(kind IN LISTS kinds)
  if(NOT last_output MATCHES "${kind}\\.my_${kind} +${kind} +0\\.1\\.0")
    message(FATAL_ERROR "${kind}.my_${kind} is not listed:\n${last_output}")
  endif()
endforeach()
if(last_output MATCHES "refused")
  message(FATAL_ERROR "a library was refused:\n${last_output}")
endif()

# A shipped scenario with the scaffolded dispatch policy; the model plugins pass validation.
set(scenario "${prefix}/share/vertisim/scenarios/monterey.yaml")
run("${cli}" run "${scenario}" --plugin-path "${WORK_DIR}/projects/dispatch/build"
    --set plugins.dispatch.plugin=dispatch.my_dispatch --set "plugins.dispatch.params={}"
    --no-outputs)
if(NOT last_output MATCHES "my_dispatch\\.rejected_commands")
  message(FATAL_ERROR "the run did not report the policy's metric:\n${last_output}")
endif()
set(model_overrides "")
foreach(kind wind aircraft charger demand)
  list(APPEND model_overrides --set plugins.${kind}.plugin=${kind}.my_${kind}
    --set "plugins.${kind}.params={}")
endforeach()
run("${cli}" validate "${scenario}" ${plugin_paths} ${model_overrides}
    --set "outputs.sinks=[{plugin: output.my_output}]")

# Refusals: a non-empty folder is never overwritten; unknown kinds and bad names.
file(READ "${WORK_DIR}/projects/dispatch/my_dispatch.cpp" before)
expect_bad_input("is not empty; refusing to overwrite"
  "${cli}" new-plugin dispatch dispatch.other "${WORK_DIR}/projects/dispatch")
file(READ "${WORK_DIR}/projects/dispatch/my_dispatch.cpp" after)
if(NOT before STREQUAL after OR EXISTS "${WORK_DIR}/projects/dispatch/other.cpp")
  message(FATAL_ERROR "new-plugin changed a non-empty folder")
endif()
expect_bad_input("unknown kind 'weather'" "${cli}" new-plugin weather weather.x "${WORK_DIR}/x")
expect_bad_input("must start with 'wind.'" "${cli}" new-plugin wind dispatch.x "${WORK_DIR}/x")
expect_bad_input("lower-case identifier" "${cli}" new-plugin wind wind.My-Wind "${WORK_DIR}/x")
if(EXISTS "${WORK_DIR}/x")
  message(FATAL_ERROR "a refused new-plugin created its folder")
endif()
message(STATUS "every kind scaffolded, built against the installed SDK, tested and loaded")
