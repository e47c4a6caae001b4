// vca run CASE [-o DIR]: the main job on a case. It runs every stage that exists, in data-flow
// order, into one output directory (README, "Main job"). For now: mesh.
#include "commands.hpp"

#include <vca/common/output_dir.hpp>
#include <vca/common/units.hpp>
#include <vca/mesh/case_file.hpp>
#include <vca/mesh/mesher.hpp>
#include <vca/mesh/vtu.hpp>

#include <fmt/format.h>

#include "mesh_report.hpp"

namespace vca::app {

void register_run(CLI::App& app, Action& action) {
  auto* cmd = app.add_subcommand("run", "The main job: every stage on a case, into one directory");
  struct Opts {
    std::string case_file;
    std::string out = "out/run";
  };
  auto o = std::make_shared<Opts>();
  cmd->add_option("CASE", o->case_file, "Case file (TOML)")->required();
  cmd->add_option("-o,--out", o->out, "Output directory")->capture_default_str();
  cmd->callback([o, &action] {
    action = [o] {
      const mesh::Case c = mesh::load_case(o->case_file);
      OutputDir out(o->out);
      const double x = c.default_x();
      const mesh::Problem pb = c.problem_at(x);
      mesh::MeshStats stats;
      const mesh::TriMesh m = mesh::generate_mesh(pb, &stats);
      out.write("mesh/mesh.vtu", [&](std::ostream& s) { mesh::write_vtu(s, m); });
      out.write_text("mesh/mesh.json", mesh_report(c, pb, m, stats, x).dump(2) + "\n");
      fmt::print("[1] mesh: {} triangles, {} nodes, min angle {:.2f} deg\n", stats.triangles, stats.nodes,
                 stats.min_angle_deg);
      out.commit();
      fmt::print("main job done -> {}\n", o->out);
      return 0;
    };
  });
}

}  // namespace vca::app
