# Runs check_layering.cmake on a twin tree and passes only when the check fails AND prints the
# expected message (a check that fails for another reason, or not at all, fails this test).
# White space is folded on both sides: CMake wraps long FATAL_ERROR lines.
if(NOT CMAKE_SCRIPT_MODE_FILE)
  return()  # tests/CMakeLists.txt includes every scripts/*.cmake; the twin runner runs only with cmake -P
endif()
execute_process(COMMAND ${CMAKE_COMMAND} -DROOT=${TWIN} -DREQUIRE=${REQUIRE} -P ${CHECK}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
string(REGEX REPLACE "[ \t\r\n]+" " " got "${out}${err}")
string(REGEX REPLACE "[ \t\r\n]+" " " want "${EXPECT}")
if(rc EQUAL 0)
  message(FATAL_ERROR "layering twin ${TWIN}: the check passed; it must fail with: ${want}")
endif()
string(FIND "${got}" "${want}" at)
if(at EQUAL -1)
  message(FATAL_ERROR "layering twin ${TWIN}: the check failed without the expected message\n  expected: ${want}\n  got: ${got}")
endif()
message(STATUS "layering twin ${TWIN}: failed as expected with: ${want}")
