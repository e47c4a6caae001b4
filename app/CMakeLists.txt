# The `vca` command line. Each subcommand is one src/cmd_<name>.cpp, declared in commands.hpp
# and registered in main.cpp.
find_package(CLI11 REQUIRED)
add_executable(vca src/main.cpp src/cmd_run.cpp src/cmd_mesh.cpp src/mesh_report.cpp src/cmd_optimize.cpp)
target_link_libraries(vca PRIVATE vca::mesh vca::design nlohmann_json::nlohmann_json CLI11::CLI11)
vca_set_warnings(vca)
