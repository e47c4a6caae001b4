# The `vca` command line. Each subcommand is one src/cmd_<name>.cpp, declared in commands.hpp
# and registered in main.cpp.
find_package(CLI11 REQUIRED)

# The time-domain subcommands (issue 7) as a library of their own, so that tests/app can drive
# them in-process as well as through the executable.
add_library(vca_cmd_dynamics STATIC src/cmd_simulate.cpp src/cmd_identify.cpp)
target_include_directories(vca_cmd_dynamics PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(vca_cmd_dynamics PUBLIC vca::dynamics CLI11::CLI11
                                       PRIVATE vca::mesh nlohmann_json::nlohmann_json)
vca_set_warnings(vca_cmd_dynamics)

add_executable(vca src/main.cpp src/cmd_run.cpp src/cmd_mesh.cpp src/mesh_report.cpp)
target_link_libraries(vca PRIVATE vca::mesh vca_cmd_dynamics nlohmann_json::nlohmann_json CLI11::CLI11)
vca_set_warnings(vca)
