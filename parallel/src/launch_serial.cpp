// A build without MPI (VCA_MPI=OFF): every run is one process; a launch into a job of several
// ranks is refused, since each rank would do the whole job and write the same outputs.
#include <vca/parallel/launch.hpp>

#include <cstdlib>
#include <stdexcept>

namespace vca::parallel {

bool built_with_mpi() { return false; }

std::unique_ptr<common::ItemRunner> launch(int&, char**&) {
  for (const char* var : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE"})
    if (const char* v = std::getenv(var); v && std::atoi(v) > 1)
      throw std::runtime_error("this vca was built without MPI (VCA_MPI=OFF) but started as one of several ranks: "
                               "run it without mpirun/srun, or rebuild with libopenmpi-dev installed");
  return nullptr;
}

}  // namespace vca::parallel
