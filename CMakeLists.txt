cmake_minimum_required(VERSION 3.25)
project(tessera VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "" FORCE)
endif()

# ccache, when present, makes rebuilds in fresh build trees (CI, worktrees) cheap.
find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_C_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

option(TESSERA_TESTS "Build the test suite" ON)
option(TESSERA_BENCH "Build the Google Benchmark binaries" ON)
option(TESSERA_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(TESSERA_FUZZ "Build libFuzzer targets (needs clang)" OFF)
option(TESSERA_UNITY_TESTS "Compile each test binary in unity batches (faster cold builds)" ON)

if(TESSERA_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# Where the shared real data lives (a sibling of the checkout, see README.md).
set(TESSERA_SHARED_DATA "${CMAKE_SOURCE_DIR}/../shared/data" CACHE PATH "shared real test data")

find_package(PkgConfig REQUIRED)
find_package(Threads REQUIRED)
find_package(OpenMesh REQUIRED)
find_package(embree 3 REQUIRED)
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(glm REQUIRED)
find_package(glfw3 REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(CLI11 REQUIRED)
find_package(ZLIB REQUIRED)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
pkg_check_modules(EGL REQUIRED IMPORTED_TARGET egl)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
pkg_check_modules(HIDAPI REQUIRED IMPORTED_TARGET hidapi-hidraw)
# io/dti: nifticlib (NIfTI-1/2, .nii.gz through znzlib), teem's nrrd (NRRD), libzip (TRX).
# nifticlib and teem ship no pkg-config file on Debian, so they are found by name; found here so
# that src/ and tests/fuzz/ both see them.
pkg_check_modules(LIBZIP REQUIRED IMPORTED_TARGET libzip)
find_library(NIFTI2_LIBRARY nifti2 REQUIRED)
find_library(ZNZ_LIBRARY znz REQUIRED)
find_library(TEEM_LIBRARY teem PATHS /usr/lib REQUIRED)
find_path(NIFTI_INCLUDE_DIR nifti2_io.h PATH_SUFFIXES nifti REQUIRED)
find_path(TEEM_INCLUDE_DIR nrrd.h PATH_SUFFIXES teem REQUIRED)

# Designated initialisers that leave members at their defaults are the house style for Params.
add_compile_options(-Wall -Wextra -Wno-unused-parameter -Wno-missing-field-initializers)

# One static library per module: tessera_<module> from src/<module>/**.cpp, public headers in
# include/tessera/<module>/. Sources are globbed so a new file needs no CMake edit.
function(tessera_module name)
  cmake_parse_arguments(M "" "" "DEPS;PRIVATE_DEPS" ${ARGN})
  file(GLOB_RECURSE srcs CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/${name}/*.cpp ${CMAKE_SOURCE_DIR}/src/${name}/*.c)
  add_library(tessera_${name} STATIC ${srcs})
  target_include_directories(tessera_${name} PUBLIC ${CMAKE_SOURCE_DIR}/include PRIVATE ${CMAKE_SOURCE_DIR}/src)
  target_link_libraries(tessera_${name} PUBLIC ${M_DEPS} PRIVATE ${M_PRIVATE_DEPS})
endfunction()

add_subdirectory(src)
add_subdirectory(shaders)

if(TESSERA_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(TESSERA_FUZZ)
  add_subdirectory(tests/fuzz)
  find_package(GTest REQUIRED)
  add_subdirectory(tests/tsan)
endif()
if(TESSERA_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
