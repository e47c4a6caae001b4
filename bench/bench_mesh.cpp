// Meshing the paper case (cases/paper_cvca.toml) at the default density, P2 (issue 2: well
// under 0.3 s). Counters: triangles and nodes of the mesh.
#include <cstdio>
#include <cstring>

#include <benchmark/benchmark.h>

#include <vca/casefile/case.hpp>
#include <vca/mesh/mesher.hpp>

namespace {

void BM_MeshPaperCase(benchmark::State& state) {
  const auto c = vca::casefile::load_case(std::string(VCA_SOURCE_DIR) + "/cases/paper_cvca.toml");
  const auto model = state.range(0) == 0 ? vca::mesh::CoilModel::Conforming : vca::mesh::CoilModel::Band;
  const auto pb = c.model.problem_at(0.0, model);
  vca::mesh::MeshStats st;
  for (auto _ : state) {
    auto m = vca::mesh::generate_mesh(pb, &st);
    benchmark::DoNotOptimize(m.nodes.data());
  }
  state.counters["triangles"] = static_cast<double>(st.triangles);
  state.counters["nodes"] = static_cast<double>(st.nodes);
  state.counters["min_angle_deg"] = st.min_angle_deg;
}
BENCHMARK(BM_MeshPaperCase)->Arg(0)->Arg(1)->ArgNames({"band"})->Unit(benchmark::kMillisecond);

void BM_LoadCase(benchmark::State& state) {
  for (auto _ : state) {
    auto c = vca::casefile::load_case(std::string(VCA_SOURCE_DIR) + "/cases/paper_cvca.toml");
    benchmark::DoNotOptimize(c.sweep.x.data());
  }
}
BENCHMARK(BM_LoadCase)->Unit(benchmark::kMillisecond);

}  // namespace

// BENCHMARK_MAIN() would exit 1 on an unknown flag; here --help prints the usage and exits 0,
// anything Google Benchmark does not take prints it and exits 2 (like every bench).
int main(int argc, char** argv) {
  const char* usage =
      "bench_mesh [--benchmark_filter=REGEX] [--benchmark_repetitions=N] [--benchmark_format=console|json|csv] "
      "[other --benchmark_* flags of Google Benchmark]";
  for (int i = 1; i < argc; ++i)
    if (std::strcmp(argv[i], "--help") == 0 || std::strcmp(argv[i], "-h") == 0) {
      std::printf("usage: %s\n", usage);
      return 0;
    }
  benchmark::Initialize(&argc, argv);
  if (argc > 1) {  // Initialize removed the flags it knows
    std::fprintf(stderr, "%s: unknown argument '%s'\nusage: %s\n", argv[0], argv[1], usage);
    return 2;
  }
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
