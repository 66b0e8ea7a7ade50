find_package(GTest REQUIRED)
include(GoogleTest)

add_library(tessera_test_support INTERFACE)
target_include_directories(tessera_test_support INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/support)
target_compile_definitions(tessera_test_support INTERFACE
  TESSERA_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
  TESSERA_SHARED_DATA_DIR="${TESSERA_SHARED_DATA}"
  TESSERA_BINARY_DIR="${CMAKE_BINARY_DIR}"
  TESSERA_EXE="$<TARGET_FILE:tessera>")
target_link_libraries(tessera_test_support INTERFACE tessera_app GTest::gtest GTest::gtest_main GTest::gmock)

# Every folder tests/<kind>/<name>/ with .cpp files becomes one GoogleTest binary test_<name>,
# labelled <kind> (unit, render or e2e), so a new test file needs no CMake edit.
foreach(kind unit render e2e)
  file(GLOB dirs LIST_DIRECTORIES true CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${kind}/*)
  foreach(d ${dirs})
    if(IS_DIRECTORY ${d})
      get_filename_component(n ${d} NAME)
      file(GLOB srcs CONFIGURE_DEPENDS ${d}/*.cpp)
      if(srcs)
        add_executable(test_${n} ${srcs})
        target_link_libraries(test_${n} PRIVATE tessera_test_support)
        # A cold build (CI) is dominated by parsing gtest and the std headers once per test file:
        # unity batches parse them once per batch, and test code needs no -O3.
        set_target_properties(test_${n} PROPERTIES UNITY_BUILD ${TESSERA_UNITY_TESTS} UNITY_BUILD_BATCH_SIZE 6)
        target_compile_options(test_${n} PRIVATE -O1)
        add_dependencies(test_${n} tessera)
        gtest_discover_tests(test_${n} DISCOVERY_MODE PRE_TEST
          PROPERTIES LABELS ${kind} ENVIRONMENT "TESSERA_TEST_OUT=${CMAKE_BINARY_DIR}/test-out")
      endif()
    endif()
  endforeach()
endforeach()

# Shell/python driven checks live in tests/scripts and register themselves here.
file(GLOB script_cmake CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/scripts/*.cmake)
foreach(f ${script_cmake})
  include(${f})
endforeach()
