// vca report DIR: DIR/report.html, one self-contained design-review document built from the
// files a run left in DIR (a `vca run`, `vca sweep`, `vca verify` or `vca simulate` directory;
// vca::report, issue 16). Reads files only: no solve, no case file. `vca run` calls it last.
#include "commands.hpp"

#include <vca/report/report.hpp>

#include <fmt/format.h>

namespace vca::app {

void register_report(CLI::App& app, Action& action) {
  auto* cmd = app.add_subcommand("report", "report.html from a run directory (vca run, sweep, verify, simulate)");
  auto dir = std::make_shared<std::string>();
  cmd->add_option("DIR", *dir, "Output directory of a vca command")->required();
  cmd->callback([dir, &action] {
    action = [dir] {
      const report::ReportResult r = report::write_report(*dir);
      fmt::print("report: {} ({:.1f} MB, {} images from {} files) in {:.2f} s\n", r.file.string(),
                 static_cast<double>(r.html.size()) / 1e6, r.images.size(), r.found.size(), r.wall_s);
      return 0;
    };
  });
}

}  // namespace vca::app
