#pragma once
// vca as one rank of an MPI job (issue 18): the only door to MPI. Nothing here exposes MPI
// types; the rest of vca sees a common::ItemRunner (common/item_runner.hpp).
#include <memory>

#include <vca/common/item_runner.hpp>

namespace vca::parallel {

/// True when this build has MPI (CMake option VCA_MPI).
bool built_with_mpi();

/// When the process was started by an MPI launcher (mpirun, mpiexec, srun: the environment has
/// OMPI_COMM_WORLD_SIZE, PMI_SIZE or PMIX_RANK) into a job of more than one rank, initialise
/// MPI (thread level FUNNELED: only the main thread calls MPI) and return the job's runner
/// (rank 0 hands out the items and gathers their results; MPI_Finalize when it is destroyed).
/// Otherwise return nullptr and leave MPI alone. Throws std::runtime_error when launched into a
/// job of several ranks by a build without MPI (every rank would do the whole job).
std::unique_ptr<common::ItemRunner> launch(int& argc, char**& argv);

/// Threads per rank when none are asked for: VCA_THREADS, else the cores of the node divided
/// among the ranks on it (at least 1).
unsigned threads_per_rank(int ranks_on_node);

}  // namespace vca::parallel
