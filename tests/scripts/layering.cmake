add_test(NAME layering_algorithms_have_no_gl
         COMMAND ${CMAKE_COMMAND} -DROOT=${CMAKE_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/scripts/check_layering.cmake)
set_tests_properties(layering_algorithms_have_no_gl PROPERTIES LABELS unit)
# The check itself must be able to fail: run it on a tree with one offending file.
add_test(NAME layering_check_catches_violation
         COMMAND ${CMAKE_COMMAND} -DROOT=${CMAKE_CURRENT_SOURCE_DIR}/scripts/layering_bad_tree -P ${CMAKE_CURRENT_SOURCE_DIR}/scripts/check_layering.cmake)
set_tests_properties(layering_check_catches_violation PROPERTIES LABELS unit WILL_FAIL TRUE)
