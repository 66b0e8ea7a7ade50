# libFuzzer targets for the FE deck parsers (configure with clang and -DTESSERA_FUZZ=ON; see
# scripts/fuzz.sh). They compile the FE model and I/O sources directly so that a fuzz build needs
# no other module.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "TESSERA_FUZZ needs clang (CC=clang CXX=clang++)")
endif()
file(GLOB fuzz_fe_srcs CONFIGURE_DEPENDS
  ${CMAKE_SOURCE_DIR}/src/io/fe/*.cpp ${CMAKE_SOURCE_DIR}/src/fe/model*.cpp ${CMAKE_SOURCE_DIR}/src/fe/topology*.cpp)
set(fuzz_support_srcs ${CMAKE_SOURCE_DIR}/src/core/status.cpp ${CMAKE_SOURCE_DIR}/src/core/progress.cpp ${CMAKE_SOURCE_DIR}/src/io/atomic_file.cpp)
add_library(fuzz_fe_objs OBJECT ${fuzz_fe_srcs} ${fuzz_support_srcs})
target_compile_definitions(fuzz_fe_objs PUBLIC GLM_FORCE_XYZW_ONLY GLM_ENABLE_EXPERIMENTAL _USE_MATH_DEFINES)
target_include_directories(fuzz_fe_objs PUBLIC ${CMAKE_SOURCE_DIR}/include ${CMAKE_SOURCE_DIR}/src ${CMAKE_SOURCE_DIR}/src/io/fe)
target_compile_options(fuzz_fe_objs PUBLIC -fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer)
target_link_libraries(fuzz_fe_objs PUBLIC OpenMeshCore glm::glm Threads::Threads)
# FeFormat values: nastran = 1, lsdyna = 2, abaqus = 3 (include/tessera/io/fe/fe_io.hpp).
foreach(pair nastran:1 lsdyna:2 abaqus:3)
  string(REPLACE ":" ";" p ${pair})
  list(GET p 0 fmt)
  list(GET p 1 value)
  add_executable(fuzz_${fmt} fuzz_fe.cpp)
  target_compile_definitions(fuzz_${fmt} PRIVATE FUZZ_FORMAT=${value})
  target_compile_options(fuzz_${fmt} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_options(fuzz_${fmt} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_libraries(fuzz_${fmt} PRIVATE fuzz_fe_objs)
endforeach()

# --- Molecular readers and the selection language ------------------------------------------------
# fuzz_mol_<format> (structures), fuzz_traj_<format> (trajectories, through a temporary file) and
# fuzz_sel, each with its seed corpus in corpus/<name>/. They compile the mol and I/O sources they
# reach directly, under the same sanitizers.
file(GLOB fuzz_mol_srcs CONFIGURE_DEPENDS
  ${CMAKE_SOURCE_DIR}/src/io/mol/*.cpp ${CMAKE_SOURCE_DIR}/src/io/traj/*.cpp
  ${CMAKE_SOURCE_DIR}/src/mol/*/*.cpp)
add_library(fuzz_mol_objs OBJECT ${fuzz_mol_srcs}
  ${CMAKE_SOURCE_DIR}/src/core/status.cpp ${CMAKE_SOURCE_DIR}/src/core/progress.cpp
  ${CMAKE_SOURCE_DIR}/src/core/spatial_grid.cpp ${CMAKE_SOURCE_DIR}/src/core/palette.cpp
  ${CMAKE_SOURCE_DIR}/src/io/atomic_file.cpp ${CMAKE_SOURCE_DIR}/src/io/input_file.cpp)
target_compile_definitions(fuzz_mol_objs PUBLIC GLM_FORCE_XYZW_ONLY GLM_ENABLE_EXPERIMENTAL _USE_MATH_DEFINES)
target_include_directories(fuzz_mol_objs PUBLIC ${CMAKE_SOURCE_DIR}/include ${CMAKE_SOURCE_DIR}/src)
target_compile_options(fuzz_mol_objs PUBLIC -fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer)
target_link_libraries(fuzz_mol_objs PUBLIC glm::glm Threads::Threads ZLIB::ZLIB nlohmann_json::nlohmann_json Eigen3::Eigen)
foreach(name mol_pdb mol_cif mol_pqr mol_gro mol_psf traj_dcd traj_xtc traj_trr traj_pdb traj_gro sel)
  add_executable(fuzz_${name} fuzz_${name}.cpp)
  target_compile_options(fuzz_${name} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_libraries(fuzz_${name} PRIVATE fuzz_mol_objs)
endforeach()
# clang 14 with libstdc++ 12 rejects gemmi's recursive cif::Item vector under C++20 (constexpr
# vector destructor on an incomplete type); the file needs nothing newer than C++17.
set_source_files_properties(${CMAKE_SOURCE_DIR}/src/io/mol/structure_gemmi.cpp TARGET_DIRECTORY fuzz_mol_objs
  PROPERTIES COMPILE_OPTIONS -std=c++17)
