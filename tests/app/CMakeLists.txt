# End-to-end tests of the `vca` executable: exit codes, outputs, no half-written output on error.
vca_add_gtest(test_app SOURCES test_cli.cpp test_cli_solve.cpp test_cli_optimize.cpp test_cli_render.cpp test_cli_sweep.cpp test_cli_verify.cpp
              test_cli_probe.cpp test_cli_refine.cpp test_cli_tolerance.cpp
              DEPS vca::common vca::render vca::report nlohmann_json::nlohmann_json LABEL case)
target_compile_definitions(test_app PRIVATE VCA_EXE="$<TARGET_FILE:vca>")
add_dependencies(test_app vca)

# vca simulate / vca identify driven in-process through CLI11 (issue 7).
vca_add_gtest(test_app_dynamics SOURCES test_cmd_dynamics.cpp test_parse_options.cpp
              DEPS vca_cli nlohmann_json::nlohmann_json)

# vca refine on the paper case, then vca verify of its cvca.toml (issue 17, ~20 s): label slow.
vca_add_gtest(test_app_refine SOURCES test_cli_refine_paper.cpp
              DEPS vca::common nlohmann_json::nlohmann_json LABEL slow)
target_compile_definitions(test_app_refine PRIVATE VCA_EXE="$<TARGET_FILE:vca>")
add_dependencies(test_app_refine vca)
