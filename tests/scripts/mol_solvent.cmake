# tessera mol pathlines against an independent MDAnalysis visit computation on TEM-1 (docs/pathlines.md).
add_test(NAME mol_solvent_pathline_oracle
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/scripts/mol_solvent_oracle.py $<TARGET_FILE:tessera> ${TESSERA_SHARED_DATA})
set_tests_properties(mol_solvent_pathline_oracle PROPERTIES LABELS unit TIMEOUT 400)
