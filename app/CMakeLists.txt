# The `vca` command line. Each subcommand is one src/cmd_<name>.cpp, registered in commands.hpp
# and main.cpp. (The target is enabled once `vca mesh` lands; see issue 2.)

# The time-domain subcommands (issue 7) as a library of their own, so that they build and are
# tested (tests/app) before the `vca` executable is enabled; the vca target links it.
find_package(CLI11 REQUIRED)
add_library(vca_cmd_dynamics STATIC src/cmd_simulate.cpp src/cmd_identify.cpp)
target_include_directories(vca_cmd_dynamics PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(vca_cmd_dynamics PUBLIC vca::dynamics CLI11::CLI11
                                       PRIVATE nlohmann_json::nlohmann_json)
vca_set_warnings(vca_cmd_dynamics)
