# tessera mol pathlines under mpirun (1, 2, 3 ranks) against the plain run, and errors on ranks (docs/pathlines_mpi.md).
add_test(NAME mol_pathlines_mpi_ranks_match_one_process
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/scripts/mol_pathlines_mpi.py $<TARGET_FILE:tessera> ${TESSERA_SHARED_DATA})
set_tests_properties(mol_pathlines_mpi_ranks_match_one_process PROPERTIES LABELS e2e TIMEOUT 300 SKIP_RETURN_CODE 77)
