# tests for app (the vca executable's subcommands, in-process)
vca_add_gtest(test_app_dynamics SOURCES test_cmd_dynamics.cpp
              DEPS vca_cmd_dynamics vca::dynamics nlohmann_json::nlohmann_json)
