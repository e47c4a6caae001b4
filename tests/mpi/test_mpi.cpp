// vca over MPI (issue 18), run through the launcher as CI runs it:
//   mpirun -np 2 --oversubscribe --allow-run-as-root vca ...
// The outputs of `vca tolerance`, `vca verify` and `vca sweep` are byte-identical to a one-process run
// (ignoring wall times), a candidate that fails on a rank is marked while the job goes on, a
// lost rank ends the job with an error and nothing written, and commands that do not
// distribute refuse to run as several ranks.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "cli_fixture.hpp"

using namespace vca::test;

namespace {

std::string mpirun(const std::string& args, const std::string& env = "") {
  return std::string(VCA_MPIEXEC) + " -np 2 --oversubscribe --allow-run-as-root " + env + " " + VCA_EXE + " " + args;
}

/// A JSON text without its "wall_s" lines.
std::string json_without_wall(const std::filesystem::path& p) {
  std::istringstream in(read_text(p));
  std::string line, out;
  while (std::getline(in, line))
    if (line.find("\"wall_s\"") == std::string::npos) out += line + "\n";
  return out;
}

/// `vca ARGS -o ONE` in one process and `mpirun -np 2 vca ARGS -o TWO`; both must succeed.
void run_both(const std::string& args, const std::filesystem::path& one, const std::filesystem::path& two) {
  auto r = run_vca(args + one.string());
  ASSERT_EQ(r.code, 0) << r.output;
  r = run_command(mpirun(args + two.string()));
  ASSERT_EQ(r.code, 0) << r.output;
}

}  // namespace

TEST(Mpi, ToleranceOutputsAreByteIdenticalToOneProcess) {
  const auto one = fresh_dir("mpi_tol_one"), two = fresh_dir("mpi_tol_two");
  const std::string args = "tolerance " + source("cases/paper_cvca.toml") + " --samples 12 --positions 3 --threads 1 -o ";
  ASSERT_NO_FATAL_FAILURE(run_both(args, one, two));
  EXPECT_EQ(csv_without_last_column(one / "tolerance.csv"), csv_without_last_column(two / "tolerance.csv"));
  EXPECT_EQ(json_without_wall(one / "tolerance.json"), json_without_wall(two / "tolerance.json"));
  for (const char* png : {"histograms.png", "tornado.png"}) EXPECT_EQ(read_text(one / png), read_text(two / png)) << png;
}

TEST(Mpi, VerifyOutputsAreByteIdenticalAndAFailedCandidateIsMarked) {
  const auto front_dir = fresh_dir("mpi_front");
  std::filesystem::create_directories(front_dir);
  const auto front = front_dir / "pareto.csv";
  // The three rows of the small front, and a fourth with g = 1.5 mm < c = 2 mm: it cannot be
  // meshed, wherever it runs.
  write_small_front(front, "1.0,6,30,3,10,1.5,10,15,25,2,15,7.5,-15,0,-10,0.5,0,0.0004,4.4,2.6,35,20.6,72.4,0\n");
  const auto one = fresh_dir("mpi_verify_one"), two = fresh_dir("mpi_verify_two");
  const std::string args = "verify " + source("cases/paper_cvca.toml") + " --pareto " + front.string() +
                           " --positions 3 --threads 1 -o ";
  ASSERT_NO_FATAL_FAILURE(run_both(args, one, two));
  EXPECT_EQ(csv_without_last_column(one / "verification.csv"), csv_without_last_column(two / "verification.csv"));
  EXPECT_EQ(json_without_wall(one / "verify.json"), json_without_wall(two / "verify.json"));
  EXPECT_EQ(read_text(one / "verified_front.png"), read_text(two / "verified_front.png"));
  for (int k = 0; k < 4; ++k) {
    const auto f = std::filesystem::path("candidates") / std::to_string(k) / "cvca.toml";
    EXPECT_EQ(read_text(one / f), read_text(two / f)) << f;
  }
  const std::string csv = read_text(two / "verification.csv");
  EXPECT_NE(csv.find(",failed,"), std::string::npos) << csv;  // row 3 marked, the others verified
  EXPECT_EQ(read_json(two / "verify.json")["counts"]["failed"].get<int>(), 1);
  EXPECT_EQ(read_json(two / "verify.json")["counts"]["verified"].get<int>(), 3);
}

TEST(Mpi, SweepTableIsByteIdenticalToOneProcess) {
  const auto one = fresh_dir("mpi_sweep_one"), two = fresh_dir("mpi_sweep_two");
  const std::string args = "sweep " + source("cases/paper_cvca.toml") + " --threads 1 -o ";
  ASSERT_NO_FATAL_FAILURE(run_both(args, one, two));
  EXPECT_EQ(read_text(one / "table.csv"), read_text(two / "table.csv"));
  for (const char* png : {"force.png", "force_constant.png", "inductance.png", "iron_saturation.png", "magnet.png"})
    EXPECT_EQ(read_text(one / png), read_text(two / png)) << png;
  // sweep.json: identical but for the wall and thread times (rank 0's share under MPI).
  auto j1 = read_json(one / "sweep.json"), j2 = read_json(two / "sweep.json");
  for (auto* j : {&j1, &j2}) {
    for (const char* k : {"wall_s", "timings_s", "per_position_ms"}) j->erase(k);
    (*j)["error_estimate"].erase("wall_s");
  }
  EXPECT_EQ(j1.dump(), j2.dump());
  // --render needs every field on one rank: refused before any work.
  const auto bad = fresh_dir("mpi_sweep_render");
  const auto r = run_command(mpirun("sweep " + source("cases/paper_cvca.toml") + " --render -o " + bad.string()));
  EXPECT_NE(r.code, 0) << r.output;
  expect_no_output(bad);
}

// Issue 19: a sweep that moves regions (a mesh per position) distributes its positions: the
// table, with the moving body's forces, is byte-identical to one process.
TEST(Mpi, MovingMagnetSweepTableIsByteIdenticalToOneProcess) {
  const auto one = fresh_dir("mpi_moving_one"), two = fresh_dir("mpi_moving_two");
  ASSERT_NO_FATAL_FAILURE(run_both("sweep " + source("cases/examples/moving_magnet.toml") + " --threads 1 -o ", one, two));
  EXPECT_EQ(read_text(one / "table.csv"), read_text(two / "table.csv"));
  auto j1 = read_json(one / "sweep.json"), j2 = read_json(two / "sweep.json");
  for (auto* j : {&j1, &j2})
    for (const char* k : {"wall_s", "timings_s", "per_position_ms"}) j->erase(k);
  EXPECT_EQ(j1.dump(), j2.dump());
}

TEST(Mpi, ALostRankEndsTheJobWithAnErrorAndNothingWritten) {
  // Rank 1 dies on its first item (as a node would): for a tolerance study and a verification
  // of three candidates (one thread per rank, so that rank 1 gets items).
  const auto front_dir = fresh_dir("mpi_lost_front");
  std::filesystem::create_directories(front_dir);
  write_small_front(front_dir / "pareto.csv");
  for (const std::string& cmd :
       {"tolerance " + source("cases/paper_cvca.toml") + " --samples 8 --positions 3 --threads 1",
        "verify " + source("cases/paper_cvca.toml") + " --pareto " + (front_dir / "pareto.csv").string() +
            " --positions 3 --threads 1"}) {
    const auto dir = fresh_dir("mpi_lost");
    const auto r = run_command(mpirun(cmd + " -o " + dir.string(), "-x VCA_MPI_TEST_LOSE_RANK=1"));
    EXPECT_NE(r.code, 0) << r.output;
    EXPECT_NE(r.output.find("signal"), std::string::npos) << r.output;
    expect_no_output(dir);  // neither the directory nor a staging directory of any rank
  }
}

TEST(Mpi, CommandsThatDoNotDistributeRefuseSeveralRanks) {
  const auto dir = fresh_dir("mpi_sweep");
  const auto r = run_command(mpirun("solve " + source("cases/paper_cvca.toml") + " -o " + dir.string()));
  EXPECT_NE(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("runs in one process"), std::string::npos) << r.output;
  expect_no_output(dir);
}
