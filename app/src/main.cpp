// vca: magnetostatic FEA and design verification for cylindrical voice-coil actuators.
// Exit codes: 0 ok, 2 bad input (case file, table, option), 3 solver failure, 4 internal error.
#include <csignal>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <memory>
#include <new>
#include <string>
#include <unistd.h>

#include <vca/casefile/case.hpp>
#include <vca/common/error.hpp>
#include <vca/common/item_runner.hpp>
#include <vca/common/log.hpp>
#include <vca/common/output_dir.hpp>
#include <vca/parallel/launch.hpp>
#include <vca/report/report.hpp>

#include <fmt/format.h>

#include "commands.hpp"

namespace {
extern "C" void on_signal(int sig) {
  // Ctrl-C during a long sweep, or the MPI launcher ending the job because a rank was lost:
  // leave no half-written output behind, and say so (write(2) is async-signal-safe).
  static const char msg[] = "vca: stopped by a signal (Ctrl-C, a cancelled job, or a lost MPI rank): nothing was written\n";
  ssize_t ignored = ::write(2, msg, sizeof msg - 1);
  (void)ignored;
  vca::common::remove_all_staging_dirs();
  std::signal(sig, SIG_DFL);
  std::raise(sig);
}
}  // namespace

/// Subcommands that distribute their items over the ranks of an MPI job (the others would run
/// whole on every rank and race for the same outputs: refused).
bool distributes(const std::string& name) { return name == "verify" || name == "tolerance" || name == "sweep"; }

int main(int argc, char** argv) {
  // One rank of an MPI job (mpirun / srun): the job's item runner; otherwise threads only.
  std::unique_ptr<vca::common::ItemRunner> mpi;
  try {
    mpi = vca::parallel::launch(argc, argv);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return vca::common::exit_input_error;
  }
  if (mpi) vca::common::set_item_runner(mpi.get());
  const bool root = vca::common::item_runner().root();
  CLI::App app{"vca: axisymmetric magnetostatic FEA and design verification for cylindrical "
               "voice-coil actuators"};
  app.require_subcommand(1);
  app.set_version_flag("--version", fmt::format("vca {} ({})", vca::report::vca_version(), vca::report::git_hash()));
  bool quiet = false, verbose = false;
  app.add_flag("-q,--quiet", quiet, "Only print errors");
  app.add_flag("-v,--verbose", verbose, "Print debug messages");
  std::vector<std::string> overrides;
  app.add_option("--set", overrides,
                 "Override a case-file key: --set section.key=value (repeatable; e.g. --set cvca.g_mm=6 "
                 "--set mesh.size_mm=0.5); applied to every case file the command reads")
      ->expected(1)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  // -q, -v and --set are accepted after the subcommand too (issue 13.8).
  app.fallthrough(true);

  vca::app::Action action;
  vca::app::register_run(app, action);
  vca::app::register_mesh(app, action);
  vca::app::register_solve(app, action);
  vca::app::register_probe(app, action);
  vca::app::register_sweep(app, action);
  vca::app::register_verify(app, action);
  vca::app::register_refine(app, action);
  vca::app::register_tolerance(app, action);
  vca::app::register_optimize(app, action);
  vca::app::register_simulate(app, action);
  vca::app::register_identify(app, action);
  vca::app::register_render(app, action);
  vca::app::register_report(app, action);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : vca::common::exit_input_error;
  }
  // -q: only errors, also no summary lines of the commands (their stdout; errors go to stderr).
  if (quiet) {
    std::fflush(stdout);
    if (std::freopen("/dev/null", "w", stdout) == nullptr) std::fprintf(stderr, "warning: -q: cannot silence stdout\n");
  }
  // The ranks other than 0 only work: warnings and errors, no progress messages.
  vca::common::log::set_level(quiet ? vca::common::log::Level::Error
                            : (verbose ? vca::common::log::Level::Debug
                                       : (root ? vca::common::log::Level::Info : vca::common::log::Level::Warn)));
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  try {
    // The output directory is checked before any work (issue 13: `-o ''` or `-o FILE` failed
    // with an internal error after the whole run).
    vca::casefile::set_default_overrides(overrides);
    // Each command's outputs are listed in its own manifest (.vca-<command>.files, issue 13.6).
    for (const CLI::App* sub : app.get_subcommands()) vca::common::OutputDir::set_default_owner(sub->get_name());
    for (const CLI::App* sub : app.get_subcommands()) {
      if (vca::common::item_runner().ranks() > 1 && !distributes(sub->get_name()))
        throw vca::common::InputError("", sub->get_name(), 0,
                                      "vca " + sub->get_name() + " runs in one process: start it without mpirun/srun "
                                      "(verify, tolerance and sweep distribute over MPI ranks)");
      if (const CLI::Option* out = sub->get_option_no_throw("--out"))
        vca::common::check_output_target(out->results().empty() ? out->get_default_str() : out->results().back());
    }
    return action ? action() : vca::common::exit_ok;
  } catch (const vca::common::InputError& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return vca::common::exit_input_error;
  } catch (const vca::common::SolverError& e) {
    std::fprintf(stderr, "solver error: %s\n", e.what());
    return vca::common::exit_solver_error;
  } catch (const std::filesystem::filesystem_error& e) {
    // A path the user gave cannot be read or written (permissions, a full disk, a symlink loop):
    // the environment, not a bug.
    std::fprintf(stderr, "error: %s\n", e.what());
    return vca::common::exit_input_error;
  } catch (const std::bad_alloc&) {
    std::fprintf(stderr, "error: out of memory: the problem is too large for this machine (see [mesh] "
                         "max_elements and docs/case-format.md)\n");
    return vca::common::exit_input_error;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "internal error: %s\n", e.what());
    return vca::common::exit_internal_error;
  }
}
