# -DVERTISIM_SANITIZE=address,undefined (any list -fsanitize= accepts, e.g. address or
# undefined alone) builds every target with those sanitizers: the host, the SDK, every plugin,
# the test plugins and the tests. A finding stops the process (-fno-sanitize-recover=all), so a
# UBSan report fails its test as an ASan one does. The flags are also usage requirements of the
# SDK target (sdk/CMakeLists.txt), so that a plugin built out of tree against an installed,
# sanitized SDK (find_package(vertisim)) is compiled and linked with them too.
# scripts/test-sanitizers.sh builds such a tree into build-sanitize/ and runs the suite with the
# runtime options and the LeakSanitizer suppressions of tests/sanitizers/.
set(VERTISIM_SANITIZE "" CACHE STRING
  "Sanitizers for every target, as -fsanitize= takes them (e.g. address,undefined); empty: none")
set(VERTISIM_SANITIZER_FLAGS "")
if(VERTISIM_SANITIZE)
  set(VERTISIM_SANITIZER_FLAGS
    "-fsanitize=${VERTISIM_SANITIZE}" -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_compile_options(${VERTISIM_SANITIZER_FLAGS})
  add_link_options("-fsanitize=${VERTISIM_SANITIZE}")
  if(VERTISIM_SANITIZE MATCHES "address|leak")
    # ecCodes (in wind.grib2) and libgomp (which ecCodes loads) keep allocations in their own
    # data: libgomp 8 bytes from its constructor, ecCodes what it builds for a malformed message.
    # Unloaded with the plugin, those blocks become unreachable and LeakSanitizer reports them at
    # exit from "<unknown module>" or a wrong one (the library is gone), which no suppression can
    # name without also hiding the leaks of every unloaded plugin. Sanitized executables therefore
    # load both themselves, so they stay loaded to the end: libgomp's block stays reachable, and
    # ecCodes' leaks carry its name for tests/sanitizers/lsan.supp. (Checked: dlopen + dlclose of
    # libgomp.so.1 alone leaks those 8 bytes.)
    add_link_options("$<$<STREQUAL:$<TARGET_PROPERTY:TYPE>,EXECUTABLE>:LINKER:--push-state,--no-as-needed,-leccodes,-lgomp,--pop-state>")
  endif()
  message(STATUS "VertiSim++: sanitizers ${VERTISIM_SANITIZE} on every target")
endif()

# -DVERTISIM_FUZZ=ON (clang only, with VERTISIM_SANITIZE, tests off): instruments every target
# for libFuzzer's coverage (-fsanitize=fuzzer-no-link) and builds the fuzz targets of tests/fuzz
# (target vertisim_fuzzers). scripts/fuzz.sh configures such a tree in build-fuzz/ and runs them.
option(VERTISIM_FUZZ "Build the libFuzzer targets of tests/fuzz (clang)" OFF)
if(VERTISIM_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "VERTISIM_FUZZ needs clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++-14")
  endif()
  if(VERTISIM_BUILD_TESTS)
    message(FATAL_ERROR "VERTISIM_FUZZ builds the fuzz targets alone: add -DVERTISIM_BUILD_TESTS=OFF "
      "(the normal build replays their corpora as the fuzz.* tests)")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()
