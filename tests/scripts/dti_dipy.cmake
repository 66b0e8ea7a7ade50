# dipy oracle for the dti module (docs/dti_tracking.md): the script writes dipy 1.6's WLS tensors,
# FA and LocalTracking streamlines for small_64D; test_dti's DipyOracle cases run it themselves
# (skipping when dipy is missing) and compare. This entry checks the script on its own.
add_test(NAME dti_dipy_oracle
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/scripts/dti_dipy_oracle.py
          ${TESSERA_SHARED_DATA}/dti/dipy_small_64D ${CMAKE_BINARY_DIR}/test-out/dti_dipy_script)
set_tests_properties(dti_dipy_oracle PROPERTIES LABELS unit TIMEOUT 120
  PASS_REGULAR_EXPRESSION "\"streamlines\": 595")
