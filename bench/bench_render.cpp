// Timed driver for the renderer (issue 5): a 1920x1080 flux-density map of the paper case's
// CGAL P2 mesh (cases/paper_cvca.toml; field: the analytic air-core demo field of
// demo_field.hpp until the solver lands), cold (new OSMesa context, shaders compiled on first
// use) and warm (context reused), plus the saturation map, the mirrored view and PNG encoding.
// Also writes the images when given --out.
//   bench_render [--out DIR] [--size WxH] [--x MM] [--repeat N] [--case FILE] [--mesh-size MM]
//                [--tensor H_MM] [--knee T] [--solve]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include <sys/resource.h>

#include <vca/common/log.hpp>
#include <vca/casefile/case.hpp>
#include <vca/mesh/mesher.hpp>
#include <vca/common/units.hpp>
#include <vca/render/image.hpp>
#include <vca/render/plot.hpp>

#include "bench_args.hpp"
#include "demo_field.hpp"
#include "render_stage.hpp"
#include "solve_report.hpp"

namespace {
using Clock = std::chrono::steady_clock;
double ms_since(Clock::time_point t0) { return std::chrono::duration<double, std::milli>(Clock::now() - t0).count(); }
long minor_faults() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_minflt;
}
double cpu_ms() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return 1e3 * (u.ru_utime.tv_sec + u.ru_stime.tv_sec) + 1e-3 * (u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}
double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0 : v[v.size() / 2];
}
}  // namespace

int main(int argc, char** argv) {
  std::string out_dir, case_file = std::string(VCA_SOURCE_DIR) + "/cases/paper_cvca.toml";
  int W = 1920, H = 1080, repeat = 5;
  double h_mm = 0, x_mm = 20.0, knee = 0, mesh_mm = 0;
  bool solve = false;
  const vca::bench::Args args(argc, argv,
                              "bench_render [--out DIR] [--size WxH] [--x MM] [--repeat N] [--case FILE] "
                              "[--mesh-size MM] [--tensor H_MM] [--knee T] [--solve]");
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto next = [&]() -> int {
      if (!args.has(i + 1)) args.fail("missing value after {}", a);
      return ++i;
    };
    if (a == "--out") out_dir = args.str(next());
    else if (a == "--size") {
      const std::string v = args.str(next());
      char x = 0, extra = 0;
      if (std::sscanf(v.c_str(), "%d%c%d%c", &W, &x, &H, &extra) != 3 || x != 'x' || W < 1 || H < 1)
        args.fail("'{}' is not WIDTHxHEIGHT", v);
    } else if (a == "--tensor") h_mm = args.number(next());
    else if (a == "--case") case_file = args.str(next());
    else if (a == "--knee") knee = args.number(next());
    else if (a == "--mesh-size") mesh_mm = args.number(next());
    else if (a == "--solve") solve = true;
    else if (a == "--x") x_mm = args.number(next());
    else if (a == "--repeat") repeat = static_cast<int>(args.integer(next(), 1));
    else args.fail("unknown argument '{}'", a);
  }
  if (std::getenv("VCA_RENDER_DEBUG")) vca::common::log::set_level(vca::common::log::Level::Debug);
  using vca::common::units::mm;
  auto t0 = Clock::now();
  vca::demo::DemoCase d;
  if (h_mm > 0) {
    d = vca::demo::cvca_demo(h_mm * mm, x_mm * mm);
  } else {
    const auto c = vca::casefile::load_case(case_file);
    if (!c.model.cvca) {
      std::fprintf(stderr, "%s is not a [cvca] case\n", case_file.c_str());
      return 2;
    }
    auto pb = c.model.problem_at(x_mm * mm);
    if (mesh_mm > 0) {  // finer than the case's own mesh: global size and every region size
      pb.mesh.size = mesh_mm * mm;
      for (auto& [name, size] : pb.mesh.region_size) size = std::min(size, mesh_mm * mm);
    }
    d = vca::demo::cvca_demo_on(vca::mesh::generate_mesh(pb), *c.model.cvca, x_mm * mm, c.model.cvca->core_material, c.model.name);
  }
  // --solve: the real solution of the case (vca_cli's run_solve) and its per-region recovered |B|
  // as an ElementField, as `vca render` draws it.
  std::vector<double> B_elem;
  if (solve) {
    const auto c = vca::casefile::load_case(case_file);
    auto run = vca::app::run_solve(c, x_mm * mm);
    d.mesh = run.mesh;
    auto fields = vca::app::image_fields(d.mesh, run.solution.A);
    d.psi = std::move(fields.psi);
    B_elem = std::move(fields.B_abs);
    d.saturation = vca::render::saturation_regions(d.mesh, run.problem.materials);
    d.title = vca::render::plot_title(c.model.name, x_mm * mm, run.problem.coils.front().current);
  }
  if (knee > 0)
    for (auto& r : d.saturation) r.knee = knee;
  const double t_field = ms_since(t0);
  std::printf("%s mesh: %zu P2 triangles, %zu nodes, %s (meshing + field %.0f ms, not part of rendering)\n",
              h_mm > 0 ? "tensor" : "CGAL", d.mesh.num_triangles(), d.mesh.nodes.size(),
              solve ? "solved field, |B| per element node" : "demo field", t_field);
  // Both field forms through one call site.
  const vca::render::ElementField Be{B_elem};
  auto flux = [&](vca::render::Renderer& rr, const vca::render::PlotOptions& o) {
    return solve ? rr.flux_density(d.mesh, d.psi, Be, o) : rr.flux_density(d.mesh, d.psi, d.B, o);
  };
  auto satur = [&](vca::render::Renderer& rr, const vca::render::PlotOptions& o) {
    return solve ? rr.saturation(d.mesh, d.psi, Be, d.saturation, o) : rr.saturation(d.mesh, d.psi, d.B, d.saturation, o);
  };

  vca::render::PlotOptions opt;
  opt.width = W;
  opt.height = H;
  opt.title = d.title;

  long pf0 = minor_faults();
  double cpu0 = cpu_ms();
  t0 = Clock::now();
  vca::render::Renderer renderer;
  const double t_ctx = ms_since(t0);
  t0 = Clock::now();
  auto fd = flux(renderer, opt);
  const double t_cold = ms_since(t0);
  std::printf("flux_density %dx%d cold: %.0f ms (+ %.0f ms context creation) = %.0f ms wall, %.0f ms CPU, %ld page faults;"
              " %zu sub-triangles (level <= %d), %zu flux lines\n",
              W, H, t_cold, t_ctx, t_cold + t_ctx, cpu_ms() - cpu0, minor_faults() - pf0, fd.sub_triangles, fd.subdivision,
              fd.psi_levels.size());
  pf0 = minor_faults();
  cpu0 = cpu_ms();
  std::vector<double> warm, sat, mir, png;
  vca::render::SaturationImage si;
  vca::render::FluxDensityImage mi;
  vca::render::PlotOptions mopt = opt;
  mopt.mirror = true;
  for (int k = 0; k < repeat; ++k) {
    t0 = Clock::now();
    fd = flux(renderer, opt);
    warm.push_back(ms_since(t0));
    t0 = Clock::now();
    si = satur(renderer, opt);
    sat.push_back(ms_since(t0));
    t0 = Clock::now();
    mi = flux(renderer, mopt);
    mir.push_back(ms_since(t0));
    t0 = Clock::now();
    const auto tmp = std::filesystem::temp_directory_path() / "vca_bench_render.png";
    vca::render::write_png(fd.image, tmp);
    png.push_back(ms_since(t0));
    std::filesystem::remove(tmp);
  }
  std::printf("warm (median of %d): flux_density %.0f ms, saturation %.0f ms, mirrored %.0f ms, write_png %.0f ms"
              " (CPU %.0f ms, %ld page faults per repeat)\n",
              repeat, median(warm), median(sat), median(mir), median(png), (cpu_ms() - cpu0) / repeat,
              (minor_faults() - pf0) / repeat);
  std::printf("saturation: max |B| = %.3f T = %.3f x knee at r = %.2f mm, z = %.2f mm\n", si.max_B, si.max_ratio,
              si.max_at.x() / mm, si.max_at.y() / mm);
  if (!out_dir.empty()) {
    std::filesystem::create_directories(out_dir);
    const std::filesystem::path dir(out_dir);
    vca::render::write_png(fd.image, dir / "flux_density.png");
    vca::render::write_png(si.image, dir / "saturation.png");
    vca::render::write_png(mi.image, dir / "flux_density_mirror.png");
    std::printf("wrote %s/{flux_density,saturation,flux_density_mirror}.png\n", out_dir.c_str());
  }
  return 0;
}
