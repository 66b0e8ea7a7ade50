# Each bench/*.cpp is one Google Benchmark binary bench_<name>; figures go to docs/performance.md.
file(GLOB bench_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
foreach(s ${bench_srcs})
  get_filename_component(n ${s} NAME_WE)
  add_executable(bench_${n} ${s})
  target_link_libraries(bench_${n} PRIVATE tessera_app benchmark::benchmark)
  target_compile_definitions(bench_${n} PRIVATE TESSERA_SHARED_DATA_DIR="${TESSERA_SHARED_DATA}" TESSERA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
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

# OpenVDB side by side for quad remeshing (docs/remesh_openvdb.md): meshToLevelSet /
# meshToUnsignedDistanceField + volumeToMesh, measured by tessera's measure_remesh. Optional,
# off by default so CI does not build it; needs libopenvdb-dev (scripts/install-deps.sh).
option(TESSERA_BENCH_OPENVDB "Build bench_openvdb_remesh (OpenVDB meshToLevelSet + volumeToMesh, measured like fe remesh)" OFF)
if(TESSERA_BENCH_OPENVDB)
  # Plain find_library rather than Debian's FindOpenVDB.cmake: that module also wants the
  # Boost.Iostreams CMake config (libboost-iostreams-dev), which the headers used here never include.
  find_path(OPENVDB_INCLUDE_DIR openvdb/openvdb.h REQUIRED)
  find_library(OPENVDB_LIBRARY openvdb REQUIRED)
  find_library(OPENVDB_TBB_LIBRARY tbb REQUIRED)
  find_library(OPENVDB_IMATH_LIBRARY NAMES Imath Imath-3_1 REQUIRED)
  find_path(OPENVDB_IMATH_INCLUDE_DIR Imath/half.h REQUIRED)
  add_executable(bench_openvdb_remesh ${CMAKE_CURRENT_SOURCE_DIR}/openvdb/openvdb_remesh_compare.cpp)
  target_include_directories(bench_openvdb_remesh SYSTEM PRIVATE ${OPENVDB_INCLUDE_DIR} ${OPENVDB_IMATH_INCLUDE_DIR})
  target_link_libraries(bench_openvdb_remesh PRIVATE tessera_app ${OPENVDB_LIBRARY} ${OPENVDB_TBB_LIBRARY} ${OPENVDB_IMATH_LIBRARY})
endif()
