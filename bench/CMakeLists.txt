# Each bench/*.cpp is one Google Benchmark binary bench_<name>; figures go to docs/performance.md.
file(GLOB bench_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
foreach(s ${bench_srcs})
  get_filename_component(n ${s} NAME_WE)
  add_executable(bench_${n} ${s})
  target_link_libraries(bench_${n} PRIVATE tessera_app benchmark::benchmark)
  target_compile_definitions(bench_${n} PRIVATE TESSERA_SHARED_DATA_DIR="${TESSERA_SHARED_DATA}")
endforeach()
