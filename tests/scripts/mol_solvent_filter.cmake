# tessera mol filter --distance against an independent MDAnalysis computation on TEM-1 in water.
add_test(NAME mol_solvent_filter_mdanalysis_oracle
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/scripts/mol_solvent_filter_oracle.py $<TARGET_FILE:tessera> ${TESSERA_SHARED_DATA})
set_tests_properties(mol_solvent_filter_mdanalysis_oracle PROPERTIES LABELS unit TIMEOUT 300)
