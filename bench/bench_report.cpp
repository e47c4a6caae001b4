// report.html for a run directory (issue 16; docs/performance.md "Report"): builds the document
// `repeats` times from the same files (the OS cache warm after the first) and writes it once.
// Target: < 1 s for the main job's output (out/paper_cvca).
//   ./build/bench/bench_report [DIR] [repeats]        (default out/paper_cvca, 5)
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <vector>

#include <vca/report/report.hpp>

#include "bench_args.hpp"

int main(int argc, char** argv) {
  const vca::bench::Args args(argc, argv, "bench_report [DIR] [repeats]");
  args.at_most(2);
  const std::string dir = args.has(1) ? args.str(1) : "out/paper_cvca";
  const long repeats = args.has(2) ? args.integer(2, 1) : 5;
  std::vector<double> t;
  std::size_t bytes = 0, images = 0;
  for (long i = 0; i < repeats; ++i) {
    const auto t0 = std::chrono::steady_clock::now();
    const auto r = vca::report::write_report(dir);
    t.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    bytes = r.html.size(), images = r.images.size();
  }
  std::sort(t.begin(), t.end());
  std::printf("report %s/report.html: %zu images, %.2f MB; build + atomic write %.1f ms min / %.1f ms median over %ld\n",
              dir.c_str(), images, static_cast<double>(bytes) / 1e6, 1e3 * t.front(), 1e3 * t[t.size() / 2], repeats);
  return 0;
}
