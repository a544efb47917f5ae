# The host. One folder per module, each a small static library; app/ links them into `vertisim`.
# Listed in their layering order: a module may include only the modules its CMakeLists.txt links
# and scripts/check_layering.py allows (docs/architecture.md §2.1), which CTest checks on every
# #include (`layering`), together with the check's own test on planted bad includes.
foreach(module kernel geo storage config plugin flight network planning study sweep app)
  if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${module}/CMakeLists.txt")
    add_subdirectory(${module})
  endif()
endforeach()

if(VERTISIM_BUILD_TESTS)
  enable_testing()  # this folder is added before the top level enables testing
  add_test(NAME layering
    COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/scripts/check_layering.py
      --root ${PROJECT_SOURCE_DIR})
  add_test(NAME layering_catches_a_bad_include
    COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/scripts/check_layering.py --self-test)
endif()
