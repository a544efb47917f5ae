# Fuzz targets of the readers of hostile input: one LLVMFuzzerTestOneInput per reader
# (<target>_fuzz.cpp), its seed corpus and the regressions fuzzing found in <target>/.
#   - In the normal build: fuzz_<target>_replay, the entry point with replay_main.cpp's driver,
#     and the test fuzz.<target>.replay feeding it every file of <target>/ (seeds and
#     regressions/) once; under -DVERTISIM_SANITIZE the replay runs under the sanitizers.
#   - With -DVERTISIM_FUZZ=ON (clang, cmake/Sanitizers.cmake): fuzz_<target> linked with
#     libFuzzer; scripts/fuzz.sh builds them into build-fuzz/ and runs each for a bounded time.
set(vertisim_fuzz_targets scenario units wind_csv demand_csv planning_inputs plan_json grib2)
set(vertisim_fuzz_libs_scenario vertisim_config)
set(vertisim_fuzz_libs_units vertisim_sdk)
set(vertisim_fuzz_libs_wind_csv vertisim_wind_gridded_impl)
set(vertisim_fuzz_libs_demand_csv vertisim_demand_csv_impl)
set(vertisim_fuzz_libs_planning_inputs vertisim_planning vertisim_config)
set(vertisim_fuzz_libs_plan_json vertisim_planning vertisim_config)
set(vertisim_fuzz_libs_grib2 vertisim_wind_grib2_impl)

if(VERTISIM_FUZZ)
  add_custom_target(vertisim_fuzzers)
endif()
foreach(target IN LISTS vertisim_fuzz_targets)
  if(VERTISIM_FUZZ)
    set(exe fuzz_${target})
    add_executable(${exe} ${target}_fuzz.cpp)
    target_link_options(${exe} PRIVATE -fsanitize=fuzzer)
    add_dependencies(vertisim_fuzzers ${exe})
  else()
    set(exe fuzz_${target}_replay)
    add_executable(${exe} ${target}_fuzz.cpp replay_main.cpp)
    add_test(NAME fuzz.${target}.replay COMMAND ${exe} "${CMAKE_CURRENT_SOURCE_DIR}/${target}")
    set_tests_properties(fuzz.${target}.replay PROPERTIES LABELS fuzz TIMEOUT 300)
  endif()
  target_link_libraries(${exe} PRIVATE ${vertisim_fuzz_libs_${target}})
  if(target STREQUAL "grib2")
    # The target counts the ecCodes handles the reader creates and deletes (grib2_fuzz.cpp).
    target_link_options(${exe} PRIVATE
      "LINKER:--wrap=codes_handle_new_from_message,--wrap=codes_handle_delete")
  endif()
  target_include_directories(${exe} PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
endforeach()
