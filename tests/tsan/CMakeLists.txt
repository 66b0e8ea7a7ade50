# ThreadSanitizer build of the threaded tests (scripts/tsan.sh): the haptic servo loop and its
# lock-free buffers, the read-ahead trajectory reader; compiled from source with
# -fsanitize=thread so a data race fails the run.
# Lives in the clang build dir of the fuzzers (TESSERA_FUZZ) to share its configure step.
set(tsan_flags -fsanitize=thread -fno-omit-frame-pointer -g)
set(S ${CMAKE_SOURCE_DIR}/src)
file(GLOB tsan_sources CONFIGURE_DEPENDS
  ${S}/core/status.cpp ${S}/core/params.cpp ${S}/core/progress.cpp ${S}/core/color.cpp ${S}/core/palette.cpp
  ${S}/haptics/servo_loop.cpp ${S}/haptics/virtual_device.cpp ${S}/haptics/haptic_controller.cpp ${S}/haptics/device.cpp
  ${S}/mol/haptics/*.cpp ${S}/mol/surface/rs_*.cpp ${S}/mol/traj/frame.cpp ${S}/core/spatial_grid.cpp ${S}/core/parallel.cpp)
add_executable(tsan_haptics EXCLUDE_FROM_ALL ${CMAKE_SOURCE_DIR}/tests/unit/haptics_servo/handover_test.cpp
  ${CMAKE_SOURCE_DIR}/tests/unit/mol_traj/read_ahead_test.cpp ${tsan_sources} ${S}/mol/traj/read_ahead.cpp)
target_compile_definitions(tsan_haptics PRIVATE GLM_FORCE_XYZW_ONLY GLM_ENABLE_EXPERIMENTAL TESSERA_VERSION="tsan")
target_include_directories(tsan_haptics PRIVATE ${CMAKE_SOURCE_DIR}/include ${S})
target_compile_options(tsan_haptics PRIVATE ${tsan_flags})
target_link_options(tsan_haptics PRIVATE -fsanitize=thread)
target_link_libraries(tsan_haptics PRIVATE GTest::gtest GTest::gtest_main glm::glm Threads::Threads)
