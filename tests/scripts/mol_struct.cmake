# tessera mol info/select against MDAnalysis (and gemmi for mmCIF) on the real structure files.
add_test(NAME mol_struct_mdanalysis_oracle
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/scripts/mol_struct_oracle.py $<TARGET_FILE:tessera> ${TESSERA_SHARED_DATA})
set_tests_properties(mol_struct_mdanalysis_oracle PROPERTIES LABELS unit TIMEOUT 400)
