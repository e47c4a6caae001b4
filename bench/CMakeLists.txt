# bench: see the issue that builds this module.

# Rendering (issue 5): timed driver (docs/performance.md "Rendering"); with --out it also writes
# the example images of docs/images/. demo_field.cpp: analytic field until the solver lands.
find_package(Boost 1.74 REQUIRED)
add_executable(bench_render bench_render.cpp demo_field.cpp)
target_link_libraries(bench_render PRIVATE vca::render vca::mesh vca::common Boost::headers)
vca_set_warnings(bench_render)
