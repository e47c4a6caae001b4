// vca run CASE [-o DIR]: the main job. Every stage, in data-flow order, into one directory
// (README, "Main job"):
//   mesh/      CGAL mesh at the case's coil position, as `vca mesh` (mesh.vtu, mesh.json)
//   solve/     nonlinear solve at that position on the sweep's mesh (solution.vtu, solve.json)
//   render/    images of that solution (flux_density.png, flux_density_mirror.png, saturation.png,
//              render.json); render/worst/ the same (no mirror) at the sweep's worst position for
//              saturation, when that is not x
//   sweep/     K(x)/L(x) sweep over the stroke (table.csv, sweep.json)
//   simulate/  time-domain model driven by sweep/table.csv (sweep/maps.csv when the case sweeps
//              currents about 0 A), if the case has [dynamics]
//              (sim.csv, sim.json, position/control_effort/current/temperature.png)
//   optimize/  NSGA-II on the analytic model, if the case has a [design] section
// and run.json, a summary of every stage, and last report.html, the design-review document built
// from those files (vca::report, issue 16). Nothing is written unless every stage succeeds.
#include "commands.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include <vca/common/log.hpp>
#include <vca/common/output_dir.hpp>
#include <vca/common/progress.hpp>
#include <vca/common/units.hpp>
#include <vca/design/optimize.hpp>
#include <vca/design/settings.hpp>
#include <vca/design/verify.hpp>
#include <vca/mesh/model.hpp>
#include <vca/dynamics/params.hpp>
#include <vca/dynamics/report.hpp>
#include <vca/dynamics/simulate.hpp>
#include <vca/dynamics/tables.hpp>
#include <vca/postproc/sweep.hpp>
#include <vca/postproc/sweep_plots.hpp>
#include <vca/common/parallel.hpp>
#include <vca/report/report.hpp>
#include <vca/report/sha256.hpp>
#include <vca/casefile/case.hpp>
#include <vca/mesh/mesher.hpp>
#include <vca/mesh/vtu.hpp>
#include <vca/solver/solver_options.hpp>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "mesh_report.hpp"
#include "render_stage.hpp"
#include "solve_report.hpp"
#include "refine_stage.hpp"
#include "verify_stage.hpp"

namespace vca::app {

namespace {

/// Front designs verified by `vca run` (issue 12: 24, the knee included).
constexpr std::size_t kRunVerifyCandidates = 24;

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

/// Largest position spacing of the recommended design's map [m]: the map's x-interpolation is a
/// quintic Hermite of the co-energy with F and a three-point dF/dx at the nodes (error O(h^3));
/// 5 mm gives 14 positions over the paper's 65 mm stroke (70 solves with 5 currents, about half
/// the 131-position table sweep).
constexpr double kMapSpacing = 5e-3;

/// The map sweep of the recommended design (T6.25): the range of @p table_sweep's positions in
/// equal steps of at most kMapSpacing; currents 0, +-0.55, +-1.1 x the amplifier's current limit
/// (the 10 % margin covers the circuit's transient overshoot); no L_app (the map does not use it).
postproc::SweepOptions map_sweep_options(const postproc::SweepOptions& table_sweep, const dynamics::DynamicsParams& p) {
  postproc::SweepOptions o = table_sweep;
  const double x0 = table_sweep.x.front(), x1 = table_sweep.x.back();
  const std::size_t n = std::max<std::size_t>(2, static_cast<std::size_t>(std::ceil((x1 - x0) / kMapSpacing - 1e-9)) + 1);
  o.x.clear();
  for (std::size_t j = 0; j < n; ++j) o.x.push_back(j + 1 == n ? x1 : x0 + (x1 - x0) * static_cast<double>(j) / static_cast<double>(n - 1));
  const double I = 1.1 * p.current_limit();
  o.currents = {-I, -0.5 * I, 0.0, 0.5 * I, I};
  o.post.apparent_inductance = false;
  return o;
}

int run_main_job(const std::string& case_file, const std::string& out_dir) {
  const auto t_all = std::chrono::steady_clock::now();
  const casefile::Case c = casefile::load_case(case_file);
  common::OutputDir out(out_dir);
  nlohmann::ordered_json summary;
  summary["case"] = c.model.name;
  summary["case_file"] = case_file;
  summary["provenance"] = {{"vca_version", report::vca_version()},
                           {"git_hash", report::git_hash()},
                           {"case_sha256", report::sha256_file(case_file)},
                           {"started_utc", report::utc_now()},
                           {"threads", common::default_thread_count()},
                           {"overrides", c.overrides}};  // --set section.key=value, applied to the case file
  const double x = c.default_x();
  // Every section is read before any work, so that a bad key fails at once (exit 2).
  const RenderSettings render_settings = c.render;
  const std::optional<design::DesignSettings>& design_settings = c.design;
  const std::optional<dynamics::DynamicsParams>& dyn_params = c.dynamics;

  // [1] the mesh at the case's position, as `vca mesh` writes it (the coil a region of its own).
  auto t0 = std::chrono::steady_clock::now();
  {
    mesh::Problem pb = c.model.problem_at(x);
    solver::apply_order(c.solver, pb);
    mesh::MeshStats ms;
    const mesh::TriMesh m = mesh::generate_mesh(pb, &ms);
    out.write("mesh/mesh.vtu", [&](std::ostream& os) { mesh::write_vtu(os, m); });
    out.write_text("mesh/mesh.json", mesh_report(c, pb, m, ms, x).dump(2) + "\n");
    fmt::print("[mesh]     {} triangles, {} nodes (P{}), min angle {:.2f} deg\n", ms.triangles, ms.nodes, m.order,
               ms.min_angle_deg);
    summary["mesh"] = {{"triangles", ms.triangles},
                       {"nodes", ms.nodes},
                       {"min_angle_deg", ms.min_angle_deg},
                       {"wall_s", seconds_since(t0)}};
  }
  // [2] the nonlinear solve at the case's position: postproc::solve_at, the sweep's problem, mesh
  // and sequence, so that solve.json and sweep/table.csv agree at x (issue 11.3).
  const SolveRun run = run_solve(c, x);
  write_solve_outputs(out, "solve/", c, run);
  const auto& s = run.solution;
  fmt::print("[solve]    x = {:.1f} mm: {} unknowns, {} Newton iterations, F = {:.4f} N, W' = {:.4g} J, {}\n",
             x / common::units::mm, s.dofs, s.newton_iterations, run.at.row.F_lorentz, s.coenergy_J,
             saturation_verdict_text(run.at.row.sat));
  const auto solve_json = solve_report(c, run);
  summary["solve"] = {{"x_mm", x / common::units::mm},
                      {"dofs", s.dofs},
                      {"newton_iterations", s.newton_iterations},
                      {"energy_J", s.energy_J},
                      {"coenergy_J", s.coenergy_J},
                      {"B_max_iron_T", s.B_max_iron_T},
                      {"coils", solve_json.value("coils", nlohmann::ordered_json::array())},
                      {"saturation", solve_json["saturation"]["verdict"]},
                      {"wall_s", seconds_since(t0)}};

  // [2b] images of that solution (issue 5).
  t0 = std::chrono::steady_clock::now();
  const auto rj = write_render_outputs(out, "render/", c, run, render_settings);
  fmt::print("[render]   flux_density.png, {}saturation.png: iron max {:.3f} T = {:.2f} x knee (pointwise), {}\n",
             render_settings.mirror_image ? "flux_density_mirror.png, " : "", rj["saturation"]["max_B_T"].get<double>(),
             rj["saturation"]["max_ratio"].get<double>(), saturation_verdict_text(run.at.row.sat));
  summary["render"] = {{"files", rj["files"]}, {"saturation", rj["saturation"]}, {"wall_s", seconds_since(t0)}};

  // [3] the K(x)/L(x) sweep over the stroke (issue 4).
  t0 = std::chrono::steady_clock::now();
  const postproc::SweepResult sweep = postproc::run_sweep(c.model, casefile::sweep_options(c));
  postproc::write_sweep_outputs(out, "sweep/", sweep);
  postproc::write_sweep_plots(out, "sweep/", sweep, casefile::sweep_plot_options(c));
  const auto sweep_json = nlohmann::ordered_json::parse(postproc::sweep_report(sweep));
  {
    double Kmin = 1e300, Kmax = -1e300, Lmin = 1e300, Lmax = -1e300;
    for (const auto& row : sweep.rows) {
      Kmin = std::min(Kmin, row.K), Kmax = std::max(Kmax, row.K);
      Lmin = std::min(Lmin, row.L_inc), Lmax = std::max(Lmax, row.L_inc);
    }
    fmt::print("[sweep]    {} positions x {} currents: K {:.3f}..{:.3f} N/A, L_inc {:.3f}..{:.3f} mH, "
               "magnet demagnetisation check {}\n",
               sweep.x.size(), sweep.currents.size(), Kmin, Kmax, Lmin / common::units::mH, Lmax / common::units::mH,
               sweep_json["summary"].value("demag_ok", true) ? "passed" : "FAILED");
    summary["sweep"] = {{"positions", sweep.x.size()},
                        {"currents", sweep.currents.size()},
                        {"dofs", sweep.dofs},
                        {"K_min_N_per_A", Kmin},
                        {"K_max_N_per_A", Kmax},
                        {"L_inc_min_mH", Lmin / common::units::mH},
                        {"L_inc_max_mH", Lmax / common::units::mH},
                        {"summary", sweep_json["summary"]},
                        {"wall_s", seconds_since(t0)}};
  }
  // [3b] images at the sweep's worst position for saturation (sweep.json's verdict picks it), if
  // that is not the case's x: render/worst/ (the report shows both, issue 16). One more solve.
  if (const auto& wx = sweep_json["saturation"]["verdict"]["worst_x_mm"]; wx.is_number()) {
    const double xw = wx.get<double>() * common::units::mm;
    if (std::abs(xw - x) > 1e-9) {
      t0 = std::chrono::steady_clock::now();
      RenderSettings ws = render_settings;
      ws.mirror_image = false;
      const SolveRun wrun = run_solve(c, xw);
      const auto wj = write_render_outputs(out, "render/worst/", c, wrun, ws);
      fmt::print("[render]   worst position x = {:.1f} mm: render/worst/ ({})\n", xw / common::units::mm,
                 saturation_verdict_text(wrun.at.row.sat));
      summary["render"]["worst"] = {{"x_mm", xw / common::units::mm},
                                    {"files", wj["files"]},
                                    {"saturation", wj["saturation"]},
                                    {"wall_s", seconds_since(t0)}};
    }
  }

  // [4] the time-domain model driven by the sweep: its psi(x, i)/F(x, i) map when the case swept
  // currents around 0 A (maps.csv, T6.25), else its table (one current: the first).
  if (dyn_params) {
    t0 = std::chrono::steady_clock::now();
    const bool has_map = sweep.currents.size() > 1 && sweep.failed() == 0 &&
                         std::find(sweep.currents.begin(), sweep.currents.end(), 0.0) != sweep.currents.end();
    const std::string table =
        has_map ? "sweep/maps.csv" : (sweep.currents.size() > 1 ? "sweep/table_I1.csv" : "sweep/table.csv");
    dynamics::ActuatorTables tables = dynamics::read_actuator_tables(out.staged(table), dyn_params->L_kind);
    tables.source = (out.final_dir() / table).string();  // where it will be, not the staging (issue 13.6)
    const dynamics::SimResult sim = dynamics::simulate(*dyn_params, tables);
    dynamics::write_simulation(out, *dyn_params, tables, sim, "simulate/");
    const auto sim_json = nlohmann::ordered_json::parse(dynamics::summary_json(*dyn_params, tables, sim));
    fmt::print("[simulate] {:.3g} s from {}: final x = {:.2f} mm, overshoot {:.1f} %, peak I = {:.2f} A, T = {:.1f} C\n",
               dyn_params->sim.duration, table, sim_json.value("final_position_mm", 0.0),
               sim_json.value("overshoot_pct", 0.0), sim_json.value("peak_current_A", 0.0),
               sim_json.value("final_temperature_C", 0.0));
    summary["simulate"] = {{"table", table}, {"sim", sim_json}, {"wall_s", seconds_since(t0)}};
  }

  // A stage the case does not ask for is said so (issue 13.8), and listed in run.json.
  nlohmann::ordered_json skipped = nlohmann::ordered_json::object();
  if (!dyn_params) {
    fmt::print("[simulate] skipped: the case has no [dynamics] section (docs/case-format.md)\n");
    skipped["simulate"] = "no [dynamics] section";
  }
  if (!design_settings) {
    fmt::print("[optimize] skipped: the case has no [design] section, so no front is optimised or verified\n");
    skipped["optimize"] = skipped["verify"] = "no [design] section";
  }
  if (!c.model.cvca) {
    fmt::print("[verify]   skipped for the case's own design: verification needs a [cvca] design\n");
    skipped["verify_case"] = "a [[region]] case: verification needs a [cvca] design";
  }
  if (!skipped.empty()) summary["skipped"] = skipped;

  // [5] the design study, if the case asks for one.
  if (design_settings) {
    t0 = std::chrono::steady_clock::now();
    const design::DesignSettings& ds = *design_settings;
    common::Progress bar("optimize", ds.nsga.max_generations);
    const auto res = design::run_optimize(ds, [&](std::size_t, double) {
      bar.tick();
      return true;
    });
    bar.done();
    design::write_optimize_outputs(res, out, "optimize/");
    const auto& g = res.rounded.geo;
    fmt::print("[optimize] {} generations, {} designs on the front; selected (rounded) r = {:.0f}, g = {:.0f}, "
               "r_m = {:.0f}, l_m = {:.0f}, l = {:.0f} mm, J = {:.1f} A/mm^2\n",
               res.nsga.generations, res.front.size(), g.r / common::units::mm, g.g / common::units::mm, g.r_m / common::units::mm,
               g.l_m / common::units::mm, g.l / common::units::mm, g.J / common::units::A_per_mm2);
    summary["optimize"] = {{"generations", res.nsga.generations},
                           {"evaluations", res.nsga.evaluations},
                           {"front_size", res.front.size()},
                           {"wall_s", seconds_since(t0)}};

    // [6] FEA verification of a spread of the front (issue 12): only a passing design is
    // recommended; its full sweep and step response follow.
    t0 = std::chrono::steady_clock::now();
    VerifyRequest rq;
    rq.pareto = out.staged("optimize/pareto.csv").string();
    rq.rows = fmt::format("spread:{}", kRunVerifyCandidates);
    const VerifyRun vr = run_verify_stage(c, rq, out, "verify/");
    nlohmann::ordered_json vj = {{"candidates", vr.candidates.size()},
                                 {"verified", vr.verified},
                                 {"pass", vr.passed},
                                 {"wall_s", vr.wall_s}};
    if (vr.recommended) {
      const auto& cand = vr.candidates[*vr.recommended];
      vj["recommended"] = nlohmann::ordered_json::parse(
          design::candidate_json_text(cand, vr.verdicts[*vr.recommended]));
      fmt::print("[verify]   {} of {} front designs pass by FEA; recommended: {}\n", vr.passed, vr.candidates.size(),
                 cand.label);
      // The recommended design's full sweep (the case's [sweep] positions, rescaled to its stroke).
      const mesh::Model rec = mesh::cvca_model(cand.geometry.cvca, c.model.base.materials, c.mesh_spec.controls,
                                               c.mesh_spec.boundary, c.name() + "_recommended", c.file.string());
      postproc::SweepOptions rso = casefile::sweep_options(c);
      const postproc::SweepResult rs = postproc::run_sweep(rec, rso);
      postproc::write_sweep_outputs(out, "recommended/sweep/", rs);
      postproc::write_sweep_plots(out, "recommended/sweep/", rs, casefile::sweep_plot_options(c));
      out.write_text("recommended/cvca.toml", "[case]\nname = \"" + rec.name + "\"\n\n" +
                                                  design::cvca_toml_text(cand.geometry.cvca));
      if (dyn_params) {
        // Its psi(x, i)/F(x, i) map (issue 15, T6.25): positions at most kMapSpacing apart over the
        // sweep's range, currents symmetric about 0 up to 1.1 x the amplifier's limit; the
        // simulation runs on it (on the K/L table if a map point failed).
        const auto t_map = std::chrono::steady_clock::now();
        const postproc::SweepOptions mso = map_sweep_options(rso, *dyn_params);
        const postproc::SweepResult ms = postproc::run_sweep(rec, mso);
        postproc::write_sweep_outputs(out, "recommended/map/", ms);
        const bool map_ok = ms.failed() == 0;
        const std::string table = map_ok ? "recommended/map/maps.csv" : "recommended/sweep/table.csv";
        dynamics::ActuatorTables tables = dynamics::read_actuator_tables(out.staged(table), dyn_params->L_kind);
        tables.source = (out.final_dir() / table).string();
        const dynamics::SimResult sim = dynamics::simulate(*dyn_params, tables);
        dynamics::write_simulation(out, *dyn_params, tables, sim, "recommended/simulate/");
        vj["recommended_map"] = {{"file", "recommended/map/maps.csv"},
                                 {"positions", ms.x.size()},
                                 {"currents_A", ms.currents},
                                 {"failed", ms.failed()},
                                 {"wall_s", seconds_since(t_map)}};
        vj["recommended_simulate"] = nlohmann::ordered_json::parse(dynamics::summary_json(*dyn_params, tables, sim));
        vj["recommended_simulate"]["table"] = table;
        fmt::print("[map]      recommended design: {} positions x {} currents (+-{:.3f} A) in {:.1f} s; simulated on {}{}\n",
                   ms.x.size(), ms.currents.size(), ms.currents.back(), seconds_since(t_map), table,
                   map_ok ? "" : " (a map point failed: see recommended/map/sweep.json)");
        if (tables.map && sim.steps_outside_map > 0)
          common::log::warn("run: the recommended design's current left its map on {} steps (sim.json table_model)",
                            sim.steps_outside_map);
      }
    } else {
      vj["recommended"] = nullptr;
      if (vr.closest) {
        const auto& cand = vr.candidates[*vr.closest];
        vj["closest_to_passing"] =
            nlohmann::ordered_json::parse(design::candidate_json_text(cand, vr.verdicts[*vr.closest]));
        fmt::print("[verify]   NO front design passes by FEA ({} verified); closest: {} ({}) - nothing is recommended\n",
                   vr.verified, cand.label, vr.verdicts[*vr.closest].details.front());
      } else {
        fmt::print("[verify]   NO front design could be verified - nothing is recommended\n");
      }
    }
    summary["verify"] = vj;
  }

  // [7] The case's own design (the paper's Table 3) by the same verdict, beside the front's.
  if (c.model.cvca) {
    const auto t1 = std::chrono::steady_clock::now();
    VerifyRequest rq;
    const VerifyRun vr = run_verify_stage(c, rq, out, "verify_case/");
    const auto& v = vr.verdicts.front();
    fmt::print("[verify]   the case's own design: {}{}\n", v.pass ? "PASS" : "FAIL",
               v.pass ? "" : " - " + v.details.front());
    summary["verify_case"] = nlohmann::ordered_json::parse(design::candidate_json_text(vr.candidates.front(), v));
    summary["verify_case"]["wall_s"] = seconds_since(t1);
  }

  // [7b] Opt-in ([refine] stage_in_run = true): `vca refine` of the case's own design into
  // refine/ (15-30 s on the paper case; without the key run.json and the wall time do not
  // change).
  if (c.refine && c.refine->stage_in_run && c.model.cvca) {
    const auto t1 = std::chrono::steady_clock::now();
    const design::RefineResult r = run_refine_stage(c, "case", out, "refine/");
    fmt::print("[refine]   final design {} ({} FEA evaluations)\n", r.final_verdict.pass ? "PASS" : "FAIL",
               r.fea_evaluations);
    summary["refine"] = {{"files", {"refine/refine.json", "refine/cvca.toml", "refine/refine_history.png",
                                    "refine/refine_front.png"}},
                         {"verdict", r.final_verdict.pass ? "PASS" : "FAIL"},
                         {"F_min_N", r.final_verdict.F_min},
                         {"fea_evaluations", r.fea_evaluations},
                         {"wall_s", seconds_since(t1)}};
  }

  // [8] report.html from the staged files (run.json first, so that it has every stage), then
  // run.json again with the report's own wall time.
  summary["wall_s"] = seconds_since(t_all);
  out.write_text("run.json", summary.dump(2) + "\n");
  {
    report::ReportOptions ro;
    ro.dir_name = out.final_dir().filename().string();
    const report::ReportResult rep = report::build_report(out.staged("."), ro);
    out.write_text("report.html", rep.html);
    summary["report"] = {{"file", "report.html"}, {"images", rep.images.size()}, {"bytes", rep.html.size()},
                         {"wall_s", rep.wall_s}};
    fmt::print("[report]   report.html: {} images, {:.1f} MB, {:.2f} s\n", rep.images.size(),
               static_cast<double>(rep.html.size()) / 1e6, rep.wall_s);
  }
  summary["wall_s"] = seconds_since(t_all);
  out.write_text("run.json", summary.dump(2) + "\n");
  out.commit();
  fmt::print("main job done in {:.1f} s -> {}\n", seconds_since(t_all), out_dir);
  return 0;
}

}  // namespace

void register_run(CLI::App& app, Action& action) {
  auto* cmd = app.add_subcommand("run", "The main job: every stage on a case, into one directory");
  struct Opts {
    std::string case_file;
    std::string out = "out/run";
  };
  auto o = std::make_shared<Opts>();
  cmd->add_option("CASE", o->case_file, "Case file (TOML)")->required();
  cmd->add_option("-o,--out", o->out, "Output directory")->capture_default_str();
  cmd->callback([o, &action] { action = [o] { return run_main_job(o->case_file, o->out); }; });
}

}  // namespace vca::app
