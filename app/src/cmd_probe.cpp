// vca probe CASE [--x MM] [--point R,Z]... [--line R0,Z0,R1,Z1,N]... [-o DIR]: the field at points
// and along lines (issue 19), as FEMM's point values and line plots: one solve as `vca solve`
// poses it, the case's [[probe]]/[[line]] plus the command line's, probes.csv, line_<name>.csv,
// line_<name>.png and probe.json.
#include "commands.hpp"

#include <optional>

#include <fmt/format.h>

#include <vca/casefile/case.hpp>
#include <vca/common/error.hpp>
#include <vca/common/output_dir.hpp>
#include <vca/common/units.hpp>

#include "parse_options.hpp"
#include "solve_report.hpp"

namespace vca::app {

namespace {
using common::units::mm;

/// The command line's probes appended to the case's: --point r,z [mm] named p<k>, --line
/// r0,z0,r1,z1,N [mm] named line<k> (k after the case's own count, so names stay unique).
postproc::ProbeSet command_line_probes(postproc::ProbeSet set, const std::vector<std::string>& points,
                                       const std::vector<std::string>& lines) {
  auto taken = [&](const std::string& n) {
    for (const auto& p : set.points)
      if (p.name == n) return true;
    for (const auto& l : set.lines)
      if (l.name == n) return true;
    return false;
  };
  auto fresh = [&](const std::string& stem) {
    for (std::size_t k = 1;; ++k)
      if (!taken(fmt::format("{}{}", stem, k))) return fmt::format("{}{}", stem, k);
  };
  for (const auto& text : points) {
    const std::vector<double> v = parse_number_list(text, "--point");
    if (v.size() != 2) throw common::InputError("", "--point", 0, fmt::format("expected r,z in mm, got '{}'", text));
    if (v[0] < 0) throw common::InputError("", "--point", 0, fmt::format("r = {} mm is negative in '{}'", v[0], text));
    set.points.push_back({fresh("p"), {v[0] * mm, v[1] * mm}});
  }
  for (const auto& text : lines) {
    const std::vector<double> v = parse_number_list(text, "--line");
    if (v.size() != 5)
      throw common::InputError("", "--line", 0, fmt::format("expected r0,z0,r1,z1,N (mm, points), got '{}'", text));
    if (v[0] < 0 || v[2] < 0)
      throw common::InputError("", "--line", 0, fmt::format("a negative r in '{}' (the model is r >= 0)", text));
    if (!(v[4] >= 2 && v[4] <= static_cast<double>(postproc::kMaxLinePoints)) || v[4] != static_cast<double>(static_cast<long long>(v[4])))
      throw common::InputError("", "--line", 0,
                               fmt::format("N = {} must be a whole number in 2..{}", v[4], postproc::kMaxLinePoints));
    postproc::ProbeLine l{fresh("line"), {v[0] * mm, v[1] * mm}, {v[2] * mm, v[3] * mm}, static_cast<std::size_t>(v[4])};
    if ((l.b - l.a).norm() == 0) throw common::InputError("", "--line", 0, fmt::format("zero length in '{}'", text));
    set.lines.push_back(std::move(l));
  }
  return set;
}
}  // namespace

void register_probe(CLI::App& app, Action& action) {
  auto* cmd = app.add_subcommand(
      "probe", "Field at points and along lines (B, H, A from the element's own field): probes.csv, line_<name>.csv, "
               "line_<name>.png, probe.json");
  struct Opts {
    std::string case_file;
    std::string out = "out/probe";
    std::optional<double> x_mm;
    std::vector<std::string> points, lines;
  };
  auto o = std::make_shared<Opts>();
  cmd->add_option("CASE", o->case_file, "Case file (TOML); its [[probe]] and [[line]] tables are evaluated too")
      ->required();
  cmd->add_option("--x", o->x_mm, "Coil position [mm] (default: the case's x_mm)");
  cmd->add_option("--point", o->points, "A probe point r,z [mm] (repeatable)")->expected(1)->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  cmd->add_option("--line", o->lines, "A line r0,z0,r1,z1,N: N points from (r0, z0) to (r1, z1) [mm] (repeatable)")
      ->expected(1)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  cmd->add_option("-o,--out", o->out, "Output directory")->capture_default_str();
  cmd->callback([o, &action] {
    action = [o] {
      const casefile::Case c = casefile::load_case(o->case_file);
      const postproc::ProbeSet set = command_line_probes(c.probes, o->points, o->lines);
      if (set.empty())
        throw common::InputError(o->case_file, "probe", 0,
                                 "nothing to probe: give --point r,z or --line r0,z0,r1,z1,N, or [[probe]] / "
                                 "[[line]] tables in the case (docs/case-format.md)");
      const double x = o->x_mm ? *o->x_mm * mm : c.default_x();
      if (o->x_mm) c.model.check_position(x, "--x");
      const SolveRun run = run_solve(c, x);
      common::OutputDir out(o->out);
      nlohmann::ordered_json j;
      j["case"] = c.name();
      j["x_mm"] = x / mm;
      j["probes"] = write_probes(out, "", set, run, c.name());
      out.write_text("probe.json", j.dump(2) + "\n");
      out.commit();
      for (std::size_t k = 0; k < set.points.size(); ++k) {
        const auto& v = j["probes"]["values"][k];
        if (v["status"] == "ok")
          fmt::print("{:>10} (r {:g}, z {:g}) mm  B_r {:+.6f} T  B_z {:+.6f} T  |B| {:.6f} T  [{}]\n",
                     set.points[k].name, v["r_mm"].get<double>(), v["z_mm"].get<double>(), v["B_r_T"].get<double>(),
                     v["B_z_T"].get<double>(), v["B_T"].get<double>(), v["region"].get<std::string>());
        else
          fmt::print("{:>10} (r {:g}, z {:g}) mm  outside the model\n", set.points[k].name, v["r_mm"].get<double>(),
                     v["z_mm"].get<double>());
      }
      fmt::print("probe: {} points, {} lines at x = {:g} mm -> {}\n", set.points.size(), set.lines.size(), x / mm,
                 o->out);
      return common::exit_ok;
    };
  });
}

}  // namespace vca::app
