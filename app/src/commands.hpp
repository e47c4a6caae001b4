#pragma once
// Subcommands of the `vca` executable. Each lives in its own cmd_<name>.cpp and registers itself
// with CLI11; main() dispatches and turns exceptions into exit codes (common/error.hpp).
#include <functional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

namespace vca::app {

/// What a subcommand leaves for main(): the action to run after parsing.
using Action = std::function<int()>;

// One registration function per subcommand. Each adds its subcommand to @p app and returns a
// pointer to the action slot that main() runs if that subcommand was chosen.
void register_mesh(CLI::App& app, Action& action);
void register_run(CLI::App& app, Action& action);
void register_solve(CLI::App& app, Action& action);
void register_probe(CLI::App& app, Action& action);     // cmd_probe.cpp (issue 19)
void register_optimize(CLI::App& app, Action& action);
void register_simulate(CLI::App& app, Action& action);  // cmd_simulate.cpp (issue 7)
void register_identify(CLI::App& app, Action& action);  // cmd_identify.cpp (issue 7)
void register_render(CLI::App& app, Action& action);    // cmd_render.cpp (issue 5)
void register_sweep(CLI::App& app, Action& action);     // cmd_sweep.cpp (issue 4)
void register_verify(CLI::App& app, Action& action);    // cmd_verify.cpp (issue 12)
void register_report(CLI::App& app, Action& action);    // cmd_report.cpp (issue 16)
void register_refine(CLI::App& app, Action& action);    // cmd_refine.cpp (issue 17)
void register_tolerance(CLI::App& app, Action& action); // cmd_tolerance.cpp (issue 18)

}  // namespace vca::app
