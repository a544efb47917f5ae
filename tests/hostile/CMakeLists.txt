# The hostile-input corpus (issue 14): one folder per reader, one folder per case, each run as
# its own CTest test `hostile.<reader>.<case>` by run_case.cmake through the real
# `vertisim` binary. README.md describes a case's files.
file(GLOB hostile_readers LIST_DIRECTORIES true RELATIVE "${CMAKE_CURRENT_SOURCE_DIR}"
     "${CMAKE_CURRENT_SOURCE_DIR}/*")
list(SORT hostile_readers)
foreach(reader IN LISTS hostile_readers)
  if(NOT IS_DIRECTORY "${CMAKE_CURRENT_SOURCE_DIR}/${reader}")
    continue()
  endif()
  file(GLOB cases LIST_DIRECTORIES true RELATIVE "${CMAKE_CURRENT_SOURCE_DIR}/${reader}"
       "${CMAKE_CURRENT_SOURCE_DIR}/${reader}/*")
  list(SORT cases)
  foreach(case IN LISTS cases)
    set(dir "${CMAKE_CURRENT_SOURCE_DIR}/${reader}/${case}")
    if(NOT EXISTS "${dir}/expect")
      continue()
    endif()
    add_test(NAME "hostile.${reader}.${case}"
      COMMAND ${CMAKE_COMMAND}
        -DCLI=$<TARGET_FILE:vertisim>
        -DCASE=${dir}
        -DSRC=${PROJECT_SOURCE_DIR}
        -DWORK=${CMAKE_CURRENT_BINARY_DIR}/${reader}/${case}
        -P ${CMAKE_CURRENT_SOURCE_DIR}/run_case.cmake)
    # A safety net only: every case fails fast, and what it checks is exit code and message.
    set_tests_properties("hostile.${reader}.${case}" PROPERTIES
      TIMEOUT 300 ENVIRONMENT "VERTISIM_PLUGIN_PATH=" LABELS hostile)
  endforeach()
endforeach()
