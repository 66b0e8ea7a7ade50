#pragma once
// The ProcessGroup of an mpirun job (OpenMPI). Compiled into the tessera executable only.
#include <memory>

#include "tessera/app/process_group.hpp"

namespace tessera::mpi {

/// Joins MPI when mpirun (or another MPI launcher) started this process, else returns null and
/// touches nothing: ordinary runs pay no MPI start-up. MPI_Finalize runs when the group is destroyed.
std::unique_ptr<cli::ProcessGroup> join_if_launched(int& argc, char**& argv);

}  // namespace tessera::mpi
