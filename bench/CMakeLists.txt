# Each bench/*.cpp is one Google Benchmark binary bench_<name>; figures go to docs/performance.md.
file(GLOB bench_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
foreach(s ${bench_srcs})
  get_filename_component(n ${s} NAME_WE)
  add_executable(bench_${n} ${s})
  target_link_libraries(bench_${n} PRIVATE tessera_app benchmark::benchmark)
  target_compile_definitions(bench_${n} PRIVATE TESSERA_SHARED_DATA_DIR="${TESSERA_SHARED_DATA}")
endforeach()

# CGAL side by side (docs/performance.md): optional, off by default so CI time does not grow.
option(TESSERA_BENCH_CGAL "Build bench_cgal_compare (CGAL tangential_relaxation / angle_and_area_smoothing) and bench_cgal_fill (triangulate_refine_and_fair_hole)" OFF)
if(TESSERA_BENCH_CGAL)
  find_package(CGAL REQUIRED)
  add_executable(bench_cgal_compare ${CMAKE_CURRENT_SOURCE_DIR}/cgal/cgal_compare.cpp)
  target_link_libraries(bench_cgal_compare PRIVATE tessera_app CGAL::CGAL)
  # Hole filling side by side (docs/holes_cgal.md): triangulate_refine_and_fair_hole; fairing needs Eigen.
  include(CGAL_Eigen3_support)
  add_executable(bench_cgal_fill ${CMAKE_CURRENT_SOURCE_DIR}/cgal/cgal_fill_compare.cpp)
  target_link_libraries(bench_cgal_fill PRIVATE tessera_app CGAL::CGAL CGAL::Eigen3_support)
endif()
