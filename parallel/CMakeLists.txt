# vca_parallel: vca as one rank of an MPI job (issue 18). The only target that includes <mpi.h>
# (PRIVATE); its public header speaks common::ItemRunner. With VCA_MPI=OFF the same API is a
# stub that refuses to run as one of several ranks.
if(VCA_MPI)
  vca_add_module(parallel SOURCES src/launch_common.cpp src/mpi_runner.cpp
                 PUBLIC_DEPS vca::common PRIVATE_DEPS MPI::MPI_C)
else()
  vca_add_module(parallel SOURCES src/launch_common.cpp src/launch_serial.cpp PUBLIC_DEPS vca::common)
endif()
if(VCA_MPI)
  # The C API from C++: keep OpenMPI's / MPICH's deprecated C++ bindings out (they need libmpi_cxx).
  target_compile_definitions(vca_parallel PRIVATE OMPI_SKIP_MPICXX=1 MPICH_SKIP_MPICXX=1)
endif()
