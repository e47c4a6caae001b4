# bench: timed drivers (not tests; results in docs/performance.md).
add_executable(bench_dynamics bench_dynamics.cpp)
target_link_libraries(bench_dynamics PRIVATE vca::dynamics)
vca_set_warnings(bench_dynamics)
