# libFuzzer targets (configure with clang and -DTESSERA_FUZZ=ON; scripts/fuzz.sh does it). Every
# tests/fuzz/fuzz_<name>.cpp becomes the target fuzz_<name>, linked with only the sources its
# prefix needs, all compiled with ASan + UBSan + fuzzer coverage; its seeds are
# tests/fuzz/corpus/<name>/. fuzz_fe.cpp is the one exception: it becomes fuzz_nastran,
# fuzz_lsdyna and fuzz_abaqus (corpus/<format>/).
#   fuzz_fe, fuzz_mesh*          FE model + FE I/O
#   fuzz_session*                session reader + the selection language
#   fuzz_mol*, fuzz_traj*, fuzz_sel*   molecules + structure and trajectory I/O
#   fuzz_hid*                    haptics: report streams, HID descriptors, SpaceMouse decoder (no hidapi)
#   fuzz_dti*                    dti volumes and tracks: NRRD (teem), NIfTI (nifticlib), TrackVis .trk
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "TESSERA_FUZZ needs clang (CC=clang CXX=clang++)")
endif()
set(fuzz_cflags -fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
set(fuzz_lflags -fsanitize=fuzzer,address,undefined)
set(S ${CMAKE_SOURCE_DIR}/src)

function(fuzz_library name)
  cmake_parse_arguments(L "" "" "GLOBS;DEPS;EXCLUDE" ${ARGN})
  file(GLOB srcs CONFIGURE_DEPENDS ${L_GLOBS})
  foreach(x ${L_EXCLUDE})
    list(FILTER srcs EXCLUDE REGEX "${x}")
  endforeach()
  add_library(${name} STATIC EXCLUDE_FROM_ALL ${srcs})
  target_compile_definitions(${name} PUBLIC GLM_FORCE_XYZW_ONLY GLM_ENABLE_EXPERIMENTAL _USE_MATH_DEFINES TESSERA_VERSION="fuzz")
  target_include_directories(${name} PUBLIC ${CMAKE_SOURCE_DIR}/include PRIVATE ${S} ${S}/io/fe)
  target_compile_options(${name} PUBLIC ${fuzz_cflags})
  target_link_libraries(${name} PUBLIC ${L_DEPS})
endfunction()

fuzz_library(fuzz_core GLOBS ${S}/core/status.cpp ${S}/core/params.cpp ${S}/core/message.cpp ${S}/core/progress.cpp ${S}/core/spatial_grid.cpp ${S}/core/palette.cpp
  DEPS glm::glm Threads::Threads Eigen3::Eigen)
fuzz_library(fuzz_fe_lib GLOBS ${S}/fe/model/*.cpp ${S}/io/fe/*.cpp ${S}/io/input_file.cpp ${S}/io/atomic_file.cpp
  DEPS fuzz_core nlohmann_json::nlohmann_json)
fuzz_library(fuzz_molcore_lib GLOBS ${S}/mol/structure/*.cpp ${S}/mol/selection/*.cpp ${S}/mol/traj/*.cpp ${S}/mol/surface/*.cpp DEPS fuzz_core)
fuzz_library(fuzz_mol_lib GLOBS ${S}/mol/analysis/*.cpp ${S}/io/mol/*.cpp ${S}/io/traj/*.cpp ${S}/io/input_file.cpp
  ${S}/io/atomic_file.cpp DEPS fuzz_molcore_lib nlohmann_json::nlohmann_json ZLIB::ZLIB)
fuzz_library(fuzz_session_lib GLOBS ${S}/io/session_file.cpp ${S}/io/input_file.cpp ${S}/io/atomic_file.cpp
  DEPS fuzz_molcore_lib nlohmann_json::nlohmann_json)
# The files that call hidapi stay out: the fuzzer drives the parsers and decoders only.
fuzz_library(fuzz_haptics_lib GLOBS ${S}/haptics/*.cpp EXCLUDE "/hidapi_transport\\.cpp$" "/hid_enumerate\\.cpp$"
  DEPS fuzz_core)

# io/dti with the libraries it reads through (teem, nifticlib, libzip: not instrumented, their
# allocations still go through ASan).
fuzz_library(fuzz_dti_lib GLOBS ${S}/dti/*.cpp ${S}/io/dti/*.cpp ${S}/io/traj/binary_file.cpp ${S}/io/input_file.cpp
  ${S}/io/atomic_file.cpp DEPS fuzz_core nlohmann_json::nlohmann_json ${NIFTI2_LIBRARY} ${ZNZ_LIBRARY} ${TEEM_LIBRARY}
  PkgConfig::LIBZIP ZLIB::ZLIB m)
target_include_directories(fuzz_dti_lib SYSTEM PRIVATE ${NIFTI_INCLUDE_DIR} ${TEEM_INCLUDE_DIR})

file(GLOB fuzz_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_*.cpp)
set(fuzz_targets "")
foreach(src ${fuzz_sources})
  get_filename_component(name ${src} NAME_WE)
  if(name STREQUAL "fuzz_fe")
    # FeFormat values: nastran = 1, lsdyna = 2, abaqus = 3 (include/tessera/io/fe/fe_io.hpp).
    set(targets fuzz_nastran:1 fuzz_lsdyna:2 fuzz_abaqus:3)
  else()
    set(targets ${name}:0)
  endif()
  if(name MATCHES "^fuzz_(fe|mesh)")
    set(lib fuzz_fe_lib)
  elseif(name MATCHES "^fuzz_session")
    set(lib fuzz_session_lib)
  elseif(name MATCHES "^fuzz_hid")
    set(lib fuzz_haptics_lib)
  elseif(name MATCHES "^fuzz_dti")
    set(lib fuzz_dti_lib)
  else()
    set(lib fuzz_mol_lib)
  endif()
  foreach(pair ${targets})
    string(REPLACE ":" ";" p ${pair})
    list(GET p 0 target)
    list(GET p 1 value)
    add_executable(${target} ${src})
    target_compile_definitions(${target} PRIVATE FUZZ_FORMAT=${value})
    target_link_options(${target} PRIVATE ${fuzz_lflags})
    target_link_libraries(${target} PRIVATE ${lib})
    list(APPEND fuzz_targets ${target})
  endforeach()
endforeach()
# clang 14 with libstdc++ 12 rejects gemmi's recursive cif::Item vector under C++20 (constexpr
# vector destructor on an incomplete type); the file needs nothing newer than C++17.
set_source_files_properties(${S}/io/mol/structure_gemmi.cpp TARGET_DIRECTORY fuzz_mol_lib PROPERTIES COMPILE_OPTIONS "-std=c++17;-fno-sanitize=shift")
# scripts/fuzz.sh builds and runs exactly these.
file(WRITE ${CMAKE_BINARY_DIR}/fuzz_targets.txt "${fuzz_targets}")
add_custom_target(fuzz_all DEPENDS ${fuzz_targets})
