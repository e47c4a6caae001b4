# MPI tests (issue 18), label mpi: the vca executable under mpirun -np 2 --oversubscribe
# --allow-run-as-root (CI runs as root), compared with one-process runs. Only with VCA_MPI.
if(VCA_MPI)
  vca_add_gtest(test_mpi SOURCES test_mpi.cpp DEPS nlohmann_json::nlohmann_json LABEL mpi)
  target_include_directories(test_mpi PRIVATE ${PROJECT_SOURCE_DIR}/tests/app)
  target_compile_definitions(test_mpi PRIVATE VCA_EXE="$<TARGET_FILE:vca>" VCA_MPIEXEC="${MPIEXEC_EXECUTABLE}")
  add_dependencies(test_mpi vca)
endif()

# The runner alone: results in order and complete, both ranks used, a failed item rethrown.
if(VCA_MPI)
  add_executable(mpi_runner_check mpi_runner_check.cpp)
  target_link_libraries(mpi_runner_check PRIVATE vca::parallel)
  vca_set_warnings(mpi_runner_check)
  add_test(NAME mpi.runner COMMAND ${MPIEXEC_EXECUTABLE} -np 2 --oversubscribe --allow-run-as-root
                                   $<TARGET_FILE:mpi_runner_check>)
  set_tests_properties(mpi.runner PROPERTIES LABELS mpi TIMEOUT 60)
endif()
