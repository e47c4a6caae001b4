// vca mesh CASE [--x MM] [-o DIR]: mesh the case at coil position x and write mesh.vtu + mesh.json.
#include "commands.hpp"

#include <vca/common/output_dir.hpp>
#include <vca/common/units.hpp>
#include <vca/casefile/case.hpp>
#include <vca/mesh/mesher.hpp>
#include <vca/mesh/vtu.hpp>

#include <numbers>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "mesh_report.hpp"

namespace vca::app {

void register_mesh(CLI::App& app, Action& action) {
  auto* cmd = app.add_subcommand("mesh", "Mesh a case (CGAL) and write mesh.vtu and mesh.json");
  struct Opts {
    std::string case_file;
    std::string out = "out/mesh";
    std::optional<double> x_mm;
  };
  auto o = std::make_shared<Opts>();
  cmd->add_option("CASE", o->case_file, "Case file (TOML)")->required();
  cmd->add_option("--x", o->x_mm, "Coil position [mm] (default: the case's x_mm)");
  cmd->add_option("-o,--out", o->out, "Output directory")->capture_default_str();
  cmd->callback([o, &action] {
    action = [o] {
      const casefile::Case c = casefile::load_case(o->case_file);
      const double x = o->x_mm ? *o->x_mm * common::units::mm : c.default_x();
      if (o->x_mm) c.model.check_position(x, "--x");  // as the case's x_mm: finite, in the stroke
      const mesh::Problem pb = c.model.problem_at(x);
      mesh::MeshStats stats;
      const mesh::TriMesh m = mesh::generate_mesh(pb, &stats);
      common::OutputDir out(o->out);
      out.write("mesh.vtu", [&](std::ostream& s) { mesh::write_vtu(s, m); });
      nlohmann::ordered_json j = mesh_report(c, pb, m, stats, x);
      out.write_text("mesh.json", j.dump(2) + "\n");
      out.commit();
      fmt::print("mesh: {} triangles, {} nodes (order {}), min angle {:.2f} deg, {:.3f} s -> {}\n", stats.triangles,
                 stats.nodes, m.order, stats.min_angle_deg, stats.seconds, o->out);
      return 0;
    };
  });
}

}  // namespace vca::app
