# The `vca` command line. Each subcommand is one src/cmd_<name>.cpp, declared in commands.hpp and
# registered in main.cpp. The subcommands form the library vca_cli, so that tests can drive them
# in-process through CLI11 as well as through the executable.
find_package(CLI11 REQUIRED)
add_library(vca_cli STATIC
  src/cmd_run.cpp src/cmd_mesh.cpp src/mesh_report.cpp
  src/cmd_solve.cpp src/solve_report.cpp src/cmd_probe.cpp
  src/cmd_optimize.cpp
  src/cmd_simulate.cpp src/cmd_identify.cpp
  src/cmd_render.cpp src/render_stage.cpp
  src/cmd_sweep.cpp src/sweep_frames.cpp
  src/cmd_verify.cpp src/verify_stage.cpp src/parse_options.cpp
  src/cmd_report.cpp src/cmd_refine.cpp src/refine_stage.cpp
  src/cmd_tolerance.cpp)
target_include_directories(vca_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(vca_cli PUBLIC vca::casefile vca::mesh vca::solver vca::postproc vca::render vca::design vca::uncertainty vca::dynamics CLI11::CLI11
                                     nlohmann_json::nlohmann_json)
target_link_libraries(vca_cli PUBLIC vca::plot)  # fit.png of vca identify
target_link_libraries(vca_cli PUBLIC vca::report)  # vca report, and vca run's last stage
vca_set_warnings(vca_cli)

add_executable(vca src/main.cpp)
target_link_libraries(vca PRIVATE vca_cli vca::parallel)
vca_set_warnings(vca)

# Installed layout: bin/vca, lib/vca/libvca_render_gl.so (graphics/render/CMakeLists.txt), which
# vca finds as ../lib/vca/ from its own directory.
install(TARGETS vca RUNTIME DESTINATION bin)
