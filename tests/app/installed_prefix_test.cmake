# Installs VertiSim++ into a scratch prefix, moves the prefix out of the build tree, and checks
# that the moved `vertisim` finds its own plugins and data there alone: `vertisim plugins` lists
# the prefix's plugin folder and every shipped plugin from it, a scenario installed under
# share/vertisim/scenarios runs, an unknown plugin names the folders searched, --plugin-path and
# VERTISIM_PLUGIN_PATH still come first; and the build-tree binary still uses the build tree.
#
# -DBUILD_DIR, -DWORK_DIR, -DCLI (the build-tree binary), -DSHIPPED_PLUGINS (library file names,
# separated by ',').
include("${CMAKE_CURRENT_LIST_DIR}/script_test_support.cmake")

unset(ENV{VERTISIM_PLUGIN_PATH})
string(REPLACE "," ";" shipped "${SHIPPED_PLUGINS}")
list(FILTER shipped EXCLUDE REGEX "^$")
if(NOT shipped)
  message(FATAL_ERROR "no shipped plugin libraries given")
endif()

# Install, then move the prefix outside the build tree (a temporary folder named after this
# build tree, so two build trees do not collide), so that neither the build tree nor the prefix
# known at configure time can be what the moved binary finds.
file(REMOVE_RECURSE "${WORK_DIR}")
run(${CMAKE_COMMAND} --install "${BUILD_DIR}" --prefix "${WORK_DIR}/prefix")
set(tmp "$ENV{TMPDIR}")
if(NOT tmp OR NOT IS_DIRECTORY "${tmp}")
  set(tmp "/tmp")
endif()
file(REAL_PATH "${tmp}" tmp)  # the path the moved binary will see for itself
string(MD5 tag "${BUILD_DIR}")
string(SUBSTRING "${tag}" 0 12 tag)
set(moved "${tmp}/vertisim-moved-prefix-${tag}")
file(REMOVE_RECURSE "${moved}")
file(RENAME "${WORK_DIR}/prefix" "${moved}" RESULT renamed)
if(NOT renamed EQUAL 0)  # another file system: copy, then drop the original
  file(COPY "${WORK_DIR}/prefix/" DESTINATION "${moved}")
  file(REMOVE_RECURSE "${WORK_DIR}/prefix")
endif()
if(EXISTS "${WORK_DIR}/prefix")
  message(FATAL_ERROR "the original prefix is still there")
endif()
set(exe "${moved}/bin/vertisim")
set(plugin_dir "${moved}/lib/vertisim/plugins")

# The moved binary lists its own plugin folder and every shipped plugin from it, nothing else.
run("${exe}" plugins)
expect_in("search path:\n  ${plugin_dir} (install prefix)\n" "the prefix's plugin folder")
foreach(library IN LISTS shipped)
  expect_in(" ${plugin_dir}/${library}\n" "a shipped plugin from the moved prefix")
endforeach()
expect_not_in("(build tree)" "the build tree")
expect_not_in("${BUILD_DIR}" "the build tree")
expect_not_in("missing" "a missing folder")
expect_not_in("refused" "a refused library")

# A shipped scenario, from the installed share/vertisim/scenarios, runs on the prefix alone.
set(scenario "${moved}/share/vertisim/scenarios/monterey.yaml")
run("${exe}" run "${scenario}" --no-outputs)
expect_in("scenario monterey-80mi" "the run summary")
expect_in("passengers.delivered" "the run summary")

# An unknown plugin names the folders searched.
run_expecting(2 "${exe}" validate "${scenario}" --set plugins.demand.plugin=demand.poison)
expect_in("unknown plugin 'demand.poison'" "the unknown plugin")
expect_in("folders searched: ${plugin_dir} (install prefix)" "the folders searched")

# --plugin-path, then VERTISIM_PLUGIN_PATH, then the prefix: the build tree's libraries on
# --plugin-path shadow the prefix's of the same name.
set(ENV{VERTISIM_PLUGIN_PATH} "${moved}/no-such-folder")
run("${exe}" plugins --plugin-path "${BUILD_DIR}/plugins")
unset(ENV{VERTISIM_PLUGIN_PATH})
expect_in("search path:\n  ${BUILD_DIR}/plugins (--plugin-path)\n  ${moved}/no-such-folder "
          "(VERTISIM_PLUGIN_PATH, missing)\n  ${plugin_dir} (install prefix)\n" "the order")
list(GET shipped 0 first)
expect_in(" ${BUILD_DIR}/plugins/${first}\n" "a --plugin-path library")
expect_in("shadowed by a library of the same name earlier in the search path:\n  ${plugin_dir}/"
          "the prefix's libraries shadowed")

# The build-tree binary still uses the build tree's plugins, and not the prefix's.
run("${CLI}" plugins)
expect_in("search path:\n  ${BUILD_DIR}/plugins (build tree)\n" "the build tree")
expect_not_in("${moved}" "the moved prefix")
expect_not_in("(install prefix)" "an install prefix")

file(REMOVE_RECURSE "${moved}" "${WORK_DIR}")
message(STATUS "the moved prefix found its own plugins and ran ${scenario}")
