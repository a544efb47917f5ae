# Google Benchmark programs; figures go to docs/performance.md. One file per subject.
file(GLOB bench_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cmake")
foreach(f ${bench_sources})
  include(${f})
endforeach()
