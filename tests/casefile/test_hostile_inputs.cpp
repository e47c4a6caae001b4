// Regression tests of issue 13 (a hostile-input campaign): one test per finding, each a one-line
// change of a bundled case that used to crash (signal), hang, exit 4 or exit 0 with an impossible
// result, and must now be an InputError naming the file and the key (exit 2) before any work.
#include <gtest/gtest.h>

#include <fstream>
#include <iterator>
#include <string>

#include <vca/common/error.hpp>
#include <vca/mesh/mesh_bounds.hpp>

#include "case_fixture.hpp"

using namespace vca;

namespace {

std::string read_text(const std::string& path) {
  std::ifstream in(path);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

std::string paper_text() { return read_text(test::paper_case_path()); }

/// The paper case with the exact text @p from replaced by @p to (which must occur).
std::string paper_with(const std::string& from, const std::string& to) {
  std::string s = paper_text();
  const auto at = s.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) s.replace(at, from.size(), to);
  return s;
}

/// Expect load_case to refuse @p text with an InputError whose key contains @p key.
void expect_refused(const std::string& name, const std::string& text, const std::string& key) {
  const common::InputError e = test::expect_case_error(name + ".toml", text);
  EXPECT_NE(e.key().find(key), std::string::npos) << "key '" << e.key() << "': " << e.what();
  EXPECT_FALSE(e.reason().empty());
}

}  // namespace

// --- 1. Signals: each of these reached CGAL or GMP with a degenerate input.

TEST(Issue13, MeshSize1e300IsRefusedBeforeMeshing) {
  // Was SIGSEGV in Constrained_triangulation_2 (refine_mesh).
  expect_refused("size_tiny", paper_text() + "\n[mesh]\nsize_mm = 1e-300\n", "mesh.size_mm");
}

TEST(Issue13, MeshSizeTinyOnTheSphereExamples) {
  for (const char* ex : {"iron_sphere", "magnet_sphere"}) {
    std::string s = read_text(std::string(VCA_SOURCE_DIR) + "/cases/examples/" + ex + ".toml");
    const auto at = s.find("size_mm = 1\n");
    ASSERT_NE(at, std::string::npos) << ex;
    s.replace(at, 12, "size_mm = 1e-300\n");
    expect_refused(std::string("tiny_") + ex, s, "mesh.size_mm");
  }
}

TEST(Issue13, FemtometreRegionInA30mmDomainIsRefused) {
  // Was SIGFPE (GMP on a non-finite double in an angle predicate).
  const std::string text = std::string(test::generic_case) + R"(
[[region]]
name = "speck"
material = "air"
rect_mm = [20, 20.000000000001, 5, 5.000000000001]
)";
  const common::InputError e = test::expect_case_error("speck.toml", text);
  EXPECT_NE(std::string(e.what()).find("speck"), std::string::npos) << e.what();
}

TEST(Issue13, NonFiniteAndOutOfStrokePositionsAreRefused) {
  const casefile::Case c = casefile::load_case(test::paper_case_path());
  for (double x_mm : {std::nan(""), 66.0, 1000.0, 1e6, -1.0})
    EXPECT_THROW(c.model.check_position(x_mm * 1e-3, "--x"), common::InputError) << x_mm;
  EXPECT_NO_THROW(c.model.check_position(65e-3, "--x"));
}

// --- 2. Exit 0 with impossible results.

TEST(Issue13, HugeCurrentDensityOrTurnsAreRefused) {
  // J = 1e303 A/mm^2 or N = 1e305 "converged" in 0 Newton iterations with W = 0.
  expect_refused("J_huge", paper_with("J_A_per_mm2 = 6    #", "J_A_per_mm2 = 1e303 #"), "cvca.J_A_per_mm2");
  expect_refused("N_huge", paper_with("N = 710 ", "N = 1e305 "), "cvca.N");
  // The same for a generic coil, through its current.
  std::string g = test::generic_case;
  g.replace(g.find("current_A = 2.0"), 15, "current_A = 1e300");
  const common::InputError e = test::expect_case_error("generic_J_huge.toml", g);
  EXPECT_NE(e.reason().find("A/mm^2"), std::string::npos) << e.what();
  // A winding at 1e5 A/mm^2 (the limit) is still accepted: 100 turns on 30 mm^2 -> I = 3e4 A.
  std::string ok = test::generic_case;
  ok.replace(ok.find("current_A = 2.0"), 15, "current_A = 3e4");
  EXPECT_NO_THROW(casefile::load_case(test::write_case("generic_J_limit.toml", ok)));
}

TEST(Issue13, SweepRangeWithHugeStopOrEmptyListIsRefused) {
  // Both used to run the default 131 positions silently.
  expect_refused("stop_huge", paper_with("x_stop_mm = 65", "x_stop_mm = 1e308"), "sweep.x_step_mm");
  expect_refused("x_empty", paper_with("x_start_mm = 0\nx_stop_mm = 65\nx_step_mm = 0.5", "x_mm = []"), "x_mm");
}

TEST(Issue13, SweepCurrentsMustBeFiniteAndBelowTheDensityLimit) {
  expect_refused("currents_nan", paper_with("x_step_mm = 0.5", "x_step_mm = 0.5\ncurrents_A = [1, nan]"), "currents_A");
}

TEST(Issue13, TwoMagnetTablesForOneRegionAreRefused) {
  // Last one won, and the flux sign flipped with the order of the tables.
  const std::string text = R"(
[[region]]
name = "pm"
material = "ndfeb_n42"
rect_mm = [0, 10, 0, 10]
[[magnet]]
region = "pm"
direction = "+z"
[[magnet]]
region = "pm"
direction = "-z"
)";
  const common::InputError e = test::expect_case_error("two_magnets.toml", text);
  EXPECT_NE(e.key().find("magnet"), std::string::npos) << e.what();
  EXPECT_NE(e.reason().find("already"), std::string::npos) << e.what();
}

// --- 4. Cost bounded before work starts.

TEST(Issue13, AbsurdLengthsInCvcaAreRefused) {
  expect_refused("nm", paper_with("x1_mm = 6 ", "x1_mm = 1e-6 "), "cvca.x1_mm");
  expect_refused("km", paper_with("l_m_mm = 60", "l_m_mm = 1e6"), "cvca.l_m_mm");
}

TEST(Issue13, FineMeshAboveTheElementLimitIsRefusedAndTheLimitIsOverridable) {
  // 1e-3 mm on a 30 mm actuator: ~1e10 triangles (hours, terabytes). The estimate stops early.
  const common::InputError e = test::expect_case_error("fine.toml", paper_text() + "\n[mesh]\nsize_mm = 1e-3\n");
  EXPECT_EQ(e.key(), "mesh.max_elements") << e.what();
  EXPECT_NE(e.reason().find("max_elements"), std::string::npos) << e.what();
  // The default mesh passes; lowering the limit below its size refuses it, naming the limit.
  EXPECT_NO_THROW(casefile::load_case(test::paper_case_path()));
  const common::InputError low = test::expect_case_error("low_limit.toml", paper_text() + "\n[mesh]\nmax_elements = 100\n");
  EXPECT_EQ(low.key(), "mesh.max_elements") << low.what();
}

TEST(Issue13, ShellRatioAndRadiusAbsurditiesAreRefused) {
  const std::string open = std::string(test::generic_case) + "\n[boundary]\ntype = \"open\"\nradius_mm = 40\n";
  expect_refused("shell_thin", open + "shell_ratio = 1.0000001\n", "boundary.shell_ratio");
  expect_refused("shell_huge", open + "shell_ratio = 1e308\n", "boundary");
  expect_refused("radius_huge", std::string(test::generic_case) + "\n[boundary]\nradius_mm = 1e308\n", "boundary");
}

TEST(Issue13, ArcSegmentsBelowAHundredthOfADegreeAreRefused) {
  expect_refused("seg", std::string(test::generic_case) + "\n[mesh]\nmax_segment_deg = 0.001\n", "max_segment_deg");
}

TEST(Issue13, OptimiserAndSimulationBudgetsAreBounded) {
  // population = 1e15 was bad_alloc (exit 4); duration 1e308 or Ts 1e-300 ran forever or exit 4.
  expect_refused("pop", paper_with("population = 1000 ", "population = 1000000000000000 "), "population");
  expect_refused("duration", paper_with("duration_s = 2.0", "duration_s = 1e308"), "duration_s");
  expect_refused("Ts", paper_with("Ts_ms = 1 ", "Ts_ms = 1e-300 "), "duration_s");
}

// --- 7. Messages.

TEST(Issue13, EmptyCaseFileOrDirectoryIsNamedAsSuch) {
  const common::InputError e = test::expect_case_error("empty.toml", "");
  EXPECT_NE(e.reason().find("empty"), std::string::npos) << e.what();
  const auto dir = std::filesystem::path(::testing::TempDir()) / "a_directory.toml";
  std::filesystem::create_directories(dir);
  try {
    casefile::load_case(dir);
    ADD_FAILURE() << "a directory was accepted as a case";
  } catch (const common::InputError& d) {
    EXPECT_NE(d.reason().find("directory"), std::string::npos) << d.what();
  }
}

TEST(Issue13, MisspeltKeySuggestsTheKnownOne) {
  const common::InputError e =
      test::expect_case_error("typo.toml", paper_with("core_material = ", "core_matrial = "));
  EXPECT_NE(e.reason().find("did you mean 'core_material'"), std::string::npos) << e.what();
  EXPECT_GT(e.line(), 0);
}

TEST(Issue13, UnknownMaterialListsTheKnownOnes) {
  std::string g = test::generic_case;
  g.replace(g.find("\"copper\""), 8, "\"coper\"");
  const common::InputError e = test::expect_case_error("coper.toml", g);
  EXPECT_NE(e.reason().find("known:"), std::string::npos) << e.what();
  EXPECT_NE(e.reason().find("'copper'"), std::string::npos) << e.what();
}

TEST(Issue13, LongValuesAreClippedInMessages) {
  const std::string huge(5000, 'a');
  std::string g = test::generic_case;
  g.replace(g.find("\"copper\""), 8, "\"" + huge + "\"");
  const common::InputError e = test::expect_case_error("long.toml", g);
  EXPECT_LT(std::string(e.what()).size(), 1500u) << std::string(e.what()).size();
  EXPECT_NE(std::string(e.what()).find("(5000 characters)"), std::string::npos);
}

TEST(Issue13, PolygonWithAZeroWidthSpikeIsRefused) {
  // [0,0] -> [10,0] -> [10,5] -> [15,5] (spike out) -> [10,5] would repeat a vertex; the spike
  // here goes out along the top edge and back: [10,10] -> [14,10] -> [5,10] runs back over itself.
  const std::string text = R"(
[[region]]
name = "spiky"
material = "copper"
polygon_mm = [[0, 0], [10, 0], [10, 10], [14, 10], [5, 10], [0, 10], [0, 0]]
)";
  const common::InputError e = test::expect_case_error("spike.toml", text);
  EXPECT_NE(e.reason().find("spike"), std::string::npos) << e.what();
}

TEST(Issue13, GenericPositionOutsideTheDomainIsRefused) {
  // `--x 1000` solved a generic case with its moving coil a metre outside the domain.
  std::string g = test::generic_case;
  g.replace(g.find("rect_mm = [12, 15, 5, 15]"), 25, "rect_mm = [12, 15, 5, 15]\nmoves = true");
  const casefile::Case c = casefile::load_case(test::write_case("moving.toml", g));
  EXPECT_NO_THROW(c.model.check_position(5e-3, "--x"));
  for (double x : {1.0, 1e3, -1.0}) EXPECT_THROW(c.model.check_position(x, "--x"), common::InputError) << x;
}

TEST(Issue13, DesignBoundsMustBeFiniteAfterScaling) {
  // J_A_per_mm2_max = 1e308 became inf A/m^2 and NSGA-II stopped with an internal error (exit 4).
  expect_refused("jmax", paper_with("J_A_per_mm2_max = 6.5", "J_A_per_mm2_max = 1e308"), "J_A_per_mm2_max");
  expect_refused("lmax", paper_with("l_m_mm_max = 900", "l_m_mm_max = 1e300"), "l_m_mm_max");
}

// Found by tests/fuzz/fuzz_case: a non-ASCII character outside a string (here U+00C8 in a key)
// reached __builtin_unreachable() in toml++ 3.3's character tables (undefined behaviour). TOML 1.0
// allows such characters only in strings and comments: refused with the line; in strings,
// comments and as a byte-order mark they stay allowed.
TEST(Issue13, NonAsciiOutsideStringsIsRefusedWithItsLine) {
  const common::InputError e =
      test::expect_case_error("non_ascii_key.toml", paper_with("x1_mm = 6 ", "x\xC3\x88_mm = 6 "));
  EXPECT_GT(e.line(), 0);
  EXPECT_NE(std::string(e.what()).find("non-ASCII"), std::string::npos) << e.what();
  const std::string ok = "\xEF\xBB\xBF# Entwurf f\xC3\xBCr die Pr\xC3\xBC" "fung\n" +
                         paper_with("name = \"paper_cvca\"", "name = \"paper_cvca_\xC3\xA9t\xC3\xA9\"");
  EXPECT_NO_THROW(casefile::load_case(test::write_case("non_ascii_ok.toml", ok)));
}
