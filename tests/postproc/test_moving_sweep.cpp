// Sweeps that move regions (docs/theory.md (T3.20); docs/validation.md "Moving-magnet sweep"):
// cases/examples/moving_magnet.toml (a magnet moving through an air-cored coil) against the force
// between the coil and the magnet's mantle current sheet at every position; Newton's third law
// (the coil's Lorentz force against the force on the magnet); no detent without iron and an
// antisymmetric detent with an iron sleeve; independence of the thread count.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include <vca/casefile/case.hpp>
#include <vca/common/constants.hpp>
#include <vca/postproc/sweep.hpp>
#include <vca/solver/quadrature.hpp>
#include <vca/test_support/cases.hpp>
#include <vca/test_support/coaxial.hpp>

using namespace vca;
using namespace vca::postproc;

namespace {

/// F_z on a magnet of radius a, Br, on [zm0, zm1] from a thick coil [rc0, rc1] x [zc0, zc1] with
/// N turns at I: (N I / A_c) (Br / mu0) int_coil dA int dz dM/dd(r, a, z_m - z_c), Gauss-Legendre
/// with n points per coordinate (the sheet never meets the winding: the integrand is smooth).
double coil_magnet_force(double rc0, double rc1, double zc0, double zc1, double NI, double a, double Br, double zm0,
                         double zm1, int n) {
  const solver::LineRule g = solver::gauss_legendre(n);
  double s = 0;
  for (std::size_t i = 0; i < g.x.size(); ++i)
    for (std::size_t j = 0; j < g.x.size(); ++j)
      for (std::size_t k = 0; k < g.x.size(); ++k) {
        const double r = 0.5 * (rc0 + rc1) + 0.5 * (rc1 - rc0) * g.x[i];
        const double zc = 0.5 * (zc0 + zc1) + 0.5 * (zc1 - zc0) * g.x[j];
        const double zm = 0.5 * (zm0 + zm1) + 0.5 * (zm1 - zm0) * g.x[k];
        s += g.w[i] * g.w[j] * g.w[k] * test::filament_dM_dd(r, a, zm - zc);
      }
  // (1/A_c) int dA = (1/4) sum w_i w_j; int dz_m = (zm1 - zm0)/2 sum w_k.
  return NI * Br / common::constants::mu0 * s * 0.25 * 0.5 * (zm1 - zm0);
}

SweepOptions options_of(const casefile::Case& c, unsigned threads) {
  SweepOptions o = casefile::sweep_options(c);
  o.progress = false;
  o.error_estimate = false;
  o.threads = threads;
  return o;
}

}  // namespace

TEST(MovingSweep, MagnetThroughAnAirCoreCoilAgainstTheCurrentSheet) {
  const casefile::Case c = casefile::load_case(test::source_path("cases/examples/moving_magnet.toml"));
  const SweepResult r = run_sweep(c.model, options_of(c, 2));
  ASSERT_EQ(r.moving, std::vector<std::string>{"magnet"});
  ASSERT_EQ(r.failed(), 0u);
  double worst = 0, worst3 = 0;
  for (const SweepRow& row : r.rows) {
    const double ref = coil_magnet_force(0.012, 0.016, -0.010, 0.010, 200 * 2.0, 0.008, 1.2, row.x - 0.005,
                                         row.x + 0.005, 32);
    const double ref24 = coil_magnet_force(0.012, 0.016, -0.010, 0.010, 200 * 2.0, 0.008, 1.2, row.x - 0.005,
                                           row.x + 0.005, 24);
    EXPECT_NEAR(ref24, ref, 1e-9 * 1.6);  // the reference is converged
    std::printf("moving magnet x = %5.1f mm: F_body %.6f N (reference %.6f), virtual %.6f, -F_lorentz(coil) %.6f, "
                "detent %.2e\n", row.x * 1e3, row.F_body, ref, row.F_body_virtual, -row.F_lorentz, row.F_detent);
    // Errors relative to the largest force (1.507 N): at x = 0 the force vanishes by symmetry.
    worst = std::max(worst, std::abs(row.F_body - ref) / 1.507);
    worst3 = std::max(worst3, std::abs(row.F_body + row.F_lorentz) / 1.507);
    EXPECT_NEAR(row.F_body_virtual, row.F_body, 1e-6 * 1.507);
    EXPECT_EQ(row.F_detent, 0.0);  // no iron: the magnet's own field pulls on nothing (subtracted)
    EXPECT_NEAR(row.K * row.I, row.F_body, 1e-12);
  }
  std::printf("moving magnet: max |F_body - reference| / F_max = %.2e, max |F_body + F_lorentz| / F_max = %.2e\n",
              worst, worst3);
  // Measured 7.5e-6 and 4.0e-6 on the case's 1 mm mesh (no iron: a smooth field; docs/validation.md).
  EXPECT_LT(worst, 1e-4);
  EXPECT_LT(worst3, 1e-4);
  // One mesh per position, each solved from its own zero-current field: bit-identical for 1 and 2
  // threads.
  const SweepResult r1 = run_sweep(c.model, options_of(c, 1));
  for (std::size_t i = 0; i < r.rows.size(); ++i) {
    EXPECT_EQ(r1.rows[i].F_body, r.rows[i].F_body) << i;
    EXPECT_EQ(r1.rows[i].psi, r.rows[i].psi) << i;
  }
  const common::CsvTable t = sweep_table(r);
  EXPECT_GE(t.column("F_body_N"), 0);
  EXPECT_GE(t.column("F_detent_N"), 0);
  EXPECT_GE(t.column("F_lorentz_N"), 0);  // the table keeps every column of a moving-coil sweep
}

TEST(MovingSweep, IronSleeveGivesAnAntisymmetricDetentForce) {
  // The same actuator with a steel sleeve around the coil (r 17-20 mm, |z| <= 12 mm): a detent
  // (cogging) force with the coil current zero, antisymmetric about x = 0 by the mirror symmetry,
  // zero at x = 0.
  casefile::Case c = casefile::load_case(test::source_path("cases/examples/moving_magnet.toml"));
  mesh::Region sleeve;
  sleeve.name = "sleeve";
  sleeve.material = "steel_1010";
  sleeve.boundary.vertices = {{0.017, -0.012}, {0.020, -0.012}, {0.020, 0.012}, {0.017, 0.012}};
  c.model.base.regions.push_back(sleeve);
  c.model.base.materials["steel_1010"] = casefile::material_library().at("steel_1010");
  c.model.base.finalise("moving_magnet with sleeve");
  SweepOptions o = options_of(c, 2);
  o.x = {-0.010, 0.0, 0.010};
  const SweepResult r = run_sweep(c.model, o);
  ASSERT_EQ(r.failed(), 0u);
  const double d_minus = r.rows[0].F_detent, d0 = r.rows[1].F_detent, d_plus = r.rows[2].F_detent;
  std::printf("sleeve detent: %.6f / %.2e / %.6f N; F_body %.6f / %.6f / %.6f N\n", d_minus, d0, d_plus, r.rows[0].F_body,
              r.rows[1].F_body, r.rows[2].F_body);
  EXPECT_GT(std::abs(d_plus), 1e-2);  // the sleeve pulls the magnet back to the centre
  EXPECT_LT(d_plus, 0.0);
  EXPECT_NEAR(d_minus, -d_plus, 2e-2 * std::abs(d_plus));  // the meshes are not mirror images
  EXPECT_NEAR(d0, 0.0, 2e-2 * std::abs(d_plus));
}

TEST(MovingSweep, MovingListIsChecked) {
  for (const auto& [extra, key] : std::vector<std::pair<std::string, std::string>>{
           {"moving = [\"nothing\"]", "sweep.moving"}, {"moving = [1]", "sweep.moving[0]"}}) {
    const auto p = std::filesystem::path(::testing::TempDir()) / "moving_bad.toml";
    {
      std::ifstream in(test::source_path("cases/examples/moving_magnet.toml"));
      std::stringstream ss;
      ss << in.rdbuf();
      std::string text = ss.str();
      text.replace(text.find("moving = [\"magnet\"]"), std::string("moving = [\"magnet\"]").size(), extra);
      std::ofstream out(p);
      out << text;
    }
    try {
      casefile::load_case(p);
      ADD_FAILURE() << extra;
    } catch (const common::InputError& e) {
      EXPECT_NE(std::string(e.what()).find(key), std::string::npos) << e.what();
    }
  }
}
