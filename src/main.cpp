#include "tessera/app/cli.hpp"
#ifdef TESSERA_WITH_MPI
#include "mpi/mpi_process_group.hpp"
#endif

int main(int argc, char** argv) {
#ifdef TESSERA_WITH_MPI
  // Only a process that mpirun started joins MPI; an ordinary run pays nothing (docs/pathlines_mpi.md).
  const auto group = tessera::mpi::join_if_launched(argc, argv);
  tessera::cli::set_process_group(group.get());
#endif
  return tessera::cli::run(argc, argv);
}
