// Meshing the paper case (cases/paper_cvca.toml) at the default density, P2 (issue 2: well
// under 0.3 s). Counters: triangles and nodes of the mesh.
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

BENCHMARK_MAIN();
