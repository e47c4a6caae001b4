# MPI tests (issue 18), label mpi: the vca executable under mpirun -np 2 --oversubscribe
# --allow-run-as-root (CI runs as root), compared with one-process runs. Only with VCA_MPI.
if(VCA_MPI)
  vca_add_gtest(test_mpi SOURCES test_mpi.cpp DEPS nlohmann_json::nlohmann_json LABEL mpi)
  target_include_directories(test_mpi PRIVATE ${PROJECT_SOURCE_DIR}/tests/app)
  target_compile_definitions(test_mpi PRIVATE VCA_EXE="$<TARGET_FILE:vca>" VCA_MPIEXEC="${MPIEXEC_EXECUTABLE}")
  add_dependencies(test_mpi vca)
endif()
