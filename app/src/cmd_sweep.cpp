// vca sweep CASE [-o DIR] [--currents A,...] [--threads N]: the K(x)/L(x) sweep (issue 4):
// force three ways, flux linkage, inductance two ways, k_B, saturation and the magnet's operating
// point at every position (and current); table.csv and sweep.json.
#include "commands.hpp"

#include <vca/common/output_dir.hpp>
#include <vca/common/units.hpp>
#include <vca/mesh/case_file.hpp>
#include <vca/postproc/sweep.hpp>

#include <fmt/format.h>

namespace vca::app {

void register_sweep(CLI::App& app, Action& action) {
  auto* cmd = app.add_subcommand("sweep", "K(x)/L(x) sweep over the stroke: table.csv, sweep.json");
  struct Opts {
    std::string case_file;
    std::string out = "out/sweep";
    std::vector<double> currents;
    unsigned threads = 0;
  };
  auto o = std::make_shared<Opts>();
  cmd->add_option("CASE", o->case_file, "Case file (TOML)")->required();
  cmd->add_option("-o,--out", o->out, "Output directory")->capture_default_str();
  cmd->add_option("--currents", o->currents, "Currents per turn [A], comma-separated (default: the case's [sweep])")
      ->delimiter(',');
  cmd->add_option("--threads", o->threads, "Worker threads (default: [postproc] threads, VCA_THREADS or the cores)");
  cmd->callback([o, &action] {
    action = [o] {
      const mesh::Case c = mesh::load_case(o->case_file);
      postproc::SweepOptions so;
      so.currents = o->currents;
      so.threads = o->threads;
      const postproc::SweepResult r = postproc::run_sweep(c, so);
      OutputDir out(o->out);
      postproc::write_sweep_outputs(out, "", r);
      out.commit();
      double Kmin = 1e300, Kmax = -1e300;
      for (const auto& row : r.rows) Kmin = std::min(Kmin, row.K), Kmax = std::max(Kmax, row.K);
      fmt::print("sweep: {} positions x {} currents, {} unknowns (P{}), K {:.4g}..{:.4g} N/A, {:.2f} s on {} threads -> {}\n",
                 r.x.size(), r.currents.size(), r.dofs, r.mesh->order, Kmin, Kmax, r.timings.wall, r.threads, o->out);
      return 0;
    };
  });
}

}  // namespace vca::app
