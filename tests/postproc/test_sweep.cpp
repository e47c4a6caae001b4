// The sweep (docs/theory.md (T3.15)): results independent of the thread count (bit for bit),
// the table and JSON contract, [postproc] parsing and input errors.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include <vca/common/csv.hpp>
#include <vca/common/error.hpp>
#include <vca/common/output_dir.hpp>
#include <vca/postproc/postproc_options.hpp>
#include <vca/postproc/sweep.hpp>

#include "fixtures.hpp"

using namespace vca;
using namespace vca::postproc;

namespace {
SweepResult reduced_sweep(unsigned threads, std::size_t block, bool keep = false) {
  SweepOptions so;
  so.x = {10e-3, 10.5e-3, 11e-3, 11.5e-3, 12e-3};
  so.threads = threads;
  so.progress = false;
  so.keep_solutions = keep;
  PostprocOptions po;
  po.block_positions = block;
  so.post = po;
  return run_sweep(test::paper_case().model, so);
}

}  // namespace

TEST(Sweep, TableIsIdenticalForOneAndTwoThreads) {
  // Blocks of 2 positions (3 blocks): the chunking is fixed, so each position has the same
  // warm-start chain whichever thread runs its block.
  const SweepResult a = reduced_sweep(1, 2), b = reduced_sweep(2, 2);
  EXPECT_EQ(a.blocks, 3u);
  EXPECT_EQ(b.threads, 2u);
  const common::CsvTable ta = sweep_table(a), tb = sweep_table(b);
  ASSERT_EQ(ta.rows.size(), 5u);
  ASSERT_EQ(ta.rows.size(), tb.rows.size());
  for (std::size_t i = 0; i < ta.rows.size(); ++i)
    for (std::size_t j = 0; j < ta.columns.size(); ++j) {
      const double u = ta.rows[i][j], v = tb.rows[i][j];
      EXPECT_TRUE(u == v || (std::isnan(u) && std::isnan(v))) << ta.columns[j] << " row " << i << ": " << u << " vs " << v;
    }
  // Other block sizes change the warm starts, not the answers (Newton tolerance, T2.25).
  const SweepResult c = reduced_sweep(2, 5);
  for (std::size_t i = 0; i < a.rows.size(); ++i) {
    EXPECT_NEAR(c.rows[i].F_lorentz, a.rows[i].F_lorentz, 1e-8 * std::abs(a.rows[i].F_lorentz));
    EXPECT_NEAR(c.rows[i].psi, a.rows[i].psi, 1e-8 * std::abs(a.rows[i].psi));
    EXPECT_NEAR(c.rows[i].L_inc, a.rows[i].L_inc, 1e-6 * a.rows[i].L_inc);
  }
}

TEST(Sweep, OutputsCarryTheContractColumnsAndKeys) {
  SweepOptions so;
  so.x = {30e-3, 30.5e-3, 31e-3};
  so.currents = {1.0, 1.8};
  so.progress = false;
  so.keep_solutions = true;
  const SweepResult r = run_sweep(test::paper_case().model, so);
  const auto dir = std::filesystem::path(::testing::TempDir()) / "postproc_sweep_out";
  std::filesystem::remove_all(dir);
  {
    common::OutputDir out(dir);
    write_sweep_outputs(out, "", r);
    out.commit();
  }
  const common::CsvTable t = common::read_csv(dir / "table.csv");
  for (const char* col : {"x_mm", "I_A", "F_lorentz_N", "F_stress_N", "F_virtual_N", "K_N_per_A", "psi_Wb", "L_inc_mH",
                          "L_app_mH", "kB_Vs_per_m", "B_max_iron_T", "B_avg_max_iron_T", "sat_fraction",
                          "psi_magnet_Wb", "newton_iterations", "Bm_min_T"})
    EXPECT_GE(t.column(col), 0) << col;
  ASSERT_EQ(t.rows.size(), 6u);
  EXPECT_DOUBLE_EQ(t.values("x_mm", "t")[4], 30.5);
  EXPECT_DOUBLE_EQ(t.values("I_A", "t")[4], 1.8);
  // Units at the edge: mH and mm in the file, SI inside.
  EXPECT_NEAR(t.values("L_inc_mH", "t")[0], r.rows[0].L_inc * 1e3, 1e-9 * r.rows[0].L_inc * 1e3);
  // One table per current as well, x strictly increasing (what vca simulate --tables reads).
  for (const char* f : {"table_I1.csv", "table_I2.csv"}) {
    const common::CsvTable tk = common::read_csv(dir / f);
    ASSERT_EQ(tk.rows.size(), 3u);
    EXPECT_DOUBLE_EQ(tk.values("I_A", f)[0], std::string(f) == "table_I1.csv" ? 1.0 : 1.8);
  }
  std::ifstream in(dir / "sweep.json");
  const nlohmann::json j = nlohmann::json::parse(in);
  for (const char* key : {"case", "mesh", "solver", "postproc", "wall_s", "newton_iterations", "summary", "timings_s"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_EQ(j["newton_iterations"].size(), 2u);
  EXPECT_EQ(j["newton_iterations"][1].size(), 3u);
  EXPECT_TRUE(j["mesh"]["meshed_once"].get<bool>());
  EXPECT_TRUE(j["summary"]["per_current"][0].contains("K_N_per_A"));
  EXPECT_TRUE(j["summary"].contains("worst_saturation"));
  EXPECT_TRUE(j["summary"]["demag_ok"].get<bool>());
  // Renderer frame: nodal |B| and r A at every node.
  const SweepFrame fr = sweep_frame(r, 4);
  EXPECT_EQ(fr.B_abs_T.size(), r.mesh->nodes.size());
  EXPECT_EQ(fr.rA_Wb.size(), r.mesh->nodes.size());
  EXPECT_DOUBLE_EQ(fr.x, 30.5e-3);
  ASSERT_EQ(fr.iron_element_B_T.size(), r.mesh->num_triangles());
  double bmax = 0;
  for (double b : fr.iron_element_B_T)
    if (!std::isnan(b)) bmax = std::max(bmax, b);
  EXPECT_GT(bmax, 1.0);
  EXPECT_LE(bmax, r.rows[4].sat.B_max_iron_T);  // an element mean is below the pointwise maximum
}

TEST(Sweep, InputErrors) {
  SweepOptions so;
  so.progress = false;
  so.x = {10e-3, 10e-3};
  EXPECT_THROW(run_sweep(test::paper_case().model, so), common::InputError);  // not strictly increasing
  so.x = {10e-3, 70e-3};
  EXPECT_THROW(run_sweep(test::paper_case().model, so), common::InputError);  // outside the stroke
  // A generic case whose regions move is meshed per position (issue 19, T3.20): frames, which
  // need one fixed mesh, are refused.
  mesh::Model c;
  c.source = "moving.toml";
  c.base = test::coaxial_problem(test::CoaxialCoils{}, 1.0, 1.0, 1e-3);
  c.base.regions[0].moves = true;
  so.x = {0.0};
  so.keep_solutions = true;
  EXPECT_THROW(run_sweep(c, so), common::InputError);
}

TEST(Sweep, GenericCaseWithoutIronOrMagnet) {
  // cases/examples/coaxial_coils.toml: coil 1 driven (1 A), coil 2 open; nothing moves, one
  // position. No iron: no saturation summary; the self-force of a lone coil is zero.
  const casefile::Case c = casefile::load_case(std::string(VCA_SOURCE_DIR) + "/cases/examples/coaxial_coils.toml");
  SweepOptions so = casefile::sweep_options(c);
  so.progress = false;
  const SweepResult r = run_sweep(c.model, so);
  ASSERT_EQ(r.rows.size(), 1u);
  const SweepRow& row = r.rows[0];
  EXPECT_EQ(r.coil_name, "coil1");
  EXPECT_NEAR(row.F_lorentz, 0.0, 1e-6);  // against ~2e-2 N between the coils at 1 A x 2 A
  EXPECT_NEAR(row.F_stress, 0.0, 1e-6);
  EXPECT_TRUE(std::isnan(row.F_virtual));  // one position
  EXPECT_TRUE(std::isnan(row.sat.B_max_iron_T));
  EXPECT_NEAR(row.L_inc, 2 * row.energy, 1e-9 * row.L_inc);  // I = 1 A
  const nlohmann::ordered_json j = nlohmann::ordered_json::parse(sweep_report(r));
  EXPECT_TRUE(j["summary"]["worst_saturation"].is_null());
}

TEST(Sweep, AFailedPositionIsMarkedAndTheSweepGoesOn) {
  // Issue 11: one position fails (test hook); the others are solved exactly as without the
  // failure except that the failed one is not a warm start.
  SweepOptions so;
  so.x = {10e-3, 10.5e-3, 11e-3};
  so.progress = false;
  so.fail_rows_for_testing = {1};
  const SweepResult r = run_sweep(test::paper_case().model, so);
  ASSERT_EQ(r.rows.size(), 3u);
  EXPECT_EQ(r.failed(), 1u);
  EXPECT_EQ(r.rows[1].status, 1);
  EXPECT_NE(r.rows[1].reason.find("injected"), std::string::npos);
  EXPECT_TRUE(std::isnan(r.rows[1].F_lorentz));
  EXPECT_TRUE(r.rows[0].ok() && r.rows[2].ok());
  SweepOptions ref = so;
  ref.fail_rows_for_testing.clear();
  const SweepResult q = run_sweep(test::paper_case().model, ref);
  for (std::size_t i : {0u, 2u}) EXPECT_NEAR(r.rows[i].F_lorentz, q.rows[i].F_lorentz, 1e-8 * std::abs(q.rows[i].F_lorentz));
  const common::CsvTable t = sweep_table(r);
  const int cs = t.column("status");
  ASSERT_GE(cs, 0);
  EXPECT_EQ(t.rows[1][static_cast<std::size_t>(cs)], 1.0);
  const nlohmann::ordered_json j = nlohmann::ordered_json::parse(sweep_report(r));
  ASSERT_EQ(j["failed"].size(), 1u);
  EXPECT_DOUBLE_EQ(j["failed"][0]["x_mm"].get<double>(), 10.5);
  EXPECT_EQ(j["positions_failed"].get<int>(), 1);
  EXPECT_TRUE(j["saturation"]["verdict"].contains("saturated"));
}
