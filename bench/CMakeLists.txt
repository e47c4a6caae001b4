# Benchmarks (not tests): run them by hand, record results in docs/performance.md.
#   ./build/bench/bench_mesh
#   ./build/bench/bench_optimize [quick]
#   ./build/bench/bench_dynamics [table.csv]   (plain timed driver)
#   ./build/bench/bench_render [--out DIR] [--size WxH]
find_package(benchmark REQUIRED)

function(vca_add_bench name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS} benchmark::benchmark)
  target_compile_definitions(${name} PRIVATE VCA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  vca_set_warnings(${name})
endfunction()

vca_add_bench(bench_mesh SOURCES bench_mesh.cpp DEPS vca::mesh vca::casefile)

# Solver (issue 3): the timed nonlinear solve of the paper case (plain driver: phases, DOFs,
# Newton iterations, memory) and the mesh refinement study behind the CVCA mesh defaults.
#   ./build/bench/bench_solve [repeats]
#   ./build/bench/solve_study conforming|band ORDER x_mm,... scale...
foreach(b bench_solve solve_study)
  add_executable(${b} ${b}.cpp)
  target_link_libraries(${b} PRIVATE vca::solver vca::postproc vca::casefile)
  target_compile_definitions(${b} PRIVATE VCA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  vca_set_warnings(${b})
endforeach()

# NSGA-II on the paper's problem; pagmo 2 only here, as an independent cross-check on ZDT.
#   ./build/bench/bench_optimize [quick]
find_package(pagmo REQUIRED)
vca_add_bench(bench_optimize SOURCES bench_optimize.cpp DEPS vca::design Pagmo::pagmo)
add_executable(bench_dynamics bench_dynamics.cpp)
target_link_libraries(bench_dynamics PRIVATE vca::dynamics)
vca_set_warnings(bench_dynamics)

# Rendering (issue 5): plain timed driver (docs/performance.md "Rendering"); with --out it also
# writes the example images of docs/images/. demo_field.cpp: analytic field (default); --solve:
# the case's solution as `vca render` draws it.
find_package(Boost 1.74 REQUIRED)
add_executable(bench_render bench_render.cpp demo_field.cpp)
target_link_libraries(bench_render PRIVATE vca_cli vca::render vca::mesh vca::common Boost::headers)
target_compile_definitions(bench_render PRIVATE VCA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
vca_set_warnings(bench_render)

# Post-processing and the sweep (issue 4): the timed 131-position sweep of the paper case, and
# the mesh refinement study of every post-processed quantity.
#   ./build/bench/bench_sweep [repeats]
#   ./build/bench/sweep_study band|conforming "x_mm,..." SCALE [stress_band_mm]
foreach(b bench_sweep sweep_study)
  add_executable(${b} ${b}.cpp)
  target_link_libraries(${b} PRIVATE vca::postproc vca::casefile)
  target_compile_definitions(${b} PRIVATE VCA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  vca_set_warnings(${b})
endforeach()

# vca verify (issue 12): K candidates x P screening positions, the cost per candidate split.
#   ./build/bench/bench_verify [K = 50] [P = 14] [threads]
add_executable(bench_verify bench_verify.cpp)
target_link_libraries(bench_verify PRIVATE vca::design vca::casefile)
target_compile_definitions(bench_verify PRIVATE VCA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
vca_set_warnings(bench_verify)

# report.html (issue 16): build + write for a run directory, target < 1 s for the main job.
#   ./build/bench/bench_report [DIR] [repeats]
add_executable(bench_report bench_report.cpp)
target_link_libraries(bench_report PRIVATE vca::report)
vca_set_warnings(bench_report)
