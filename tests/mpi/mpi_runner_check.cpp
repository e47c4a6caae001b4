// The MPI item runner on its own (issue 18), started by ctest as
//   mpirun -np 2 --oversubscribe --allow-run-as-root mpi_runner_check
// 1. 40 items whose cost differs 10x (1 or 10 ms of busy work) come back on rank 0 complete and
//    in item order, each computed exactly once, and both ranks took items (dynamic hand-out);
// 2. a second run() in the same job (the runner is reusable: vca tolerance plans and verifies in
//    one process) where one item throws on whichever rank runs it: run() ends on every rank and
//    rank 0 rethrows the item's message.
// Exit 0 on success; 1 with a message otherwise.
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <string>

#include <vca/parallel/launch.hpp>

namespace {

int rank_id() {
  const char* r = std::getenv("OMPI_COMM_WORLD_RANK");
  return r ? std::atoi(r) : 0;
}

void busy(double ms) {
  const auto t0 = std::chrono::steady_clock::now();
  while (std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count() < ms) {
  }
}

int fail(const std::string& why) {
  std::fprintf(stderr, "mpi_runner_check (rank %d): %s\n", rank_id(), why.c_str());
  return 1;
}

}  // namespace

int main(int argc, char** argv) {
  const auto runner = vca::parallel::launch(argc, argv);
  if (!runner) return fail("not started as one of several MPI ranks");
  const std::size_t n = 40;
  const auto out = runner->run(
      n,
      [](std::size_t i) {
        busy(i % 4 == 0 ? 10.0 : 1.0);  // every 4th item 10x dearer
        return std::to_string(i) + "@" + std::to_string(rank_id());
      },
      1, {});
  if (runner->root()) {
    if (out.size() != n) return fail("rank 0 got " + std::to_string(out.size()) + " results");
    int by_rank[2] = {0, 0};
    for (std::size_t i = 0; i < n; ++i) {
      const auto at = out[i].find('@');
      if (out[i].substr(0, at) != std::to_string(i)) return fail("result " + std::to_string(i) + " is '" + out[i] + "'");
      ++by_rank[std::stoi(out[i].substr(at + 1)) == 0 ? 0 : 1];
    }
    if (by_rank[0] == 0 || by_rank[1] == 0)
      return fail("one rank took no item (" + std::to_string(by_rank[0]) + ", " + std::to_string(by_rank[1]) + ")");
    std::printf("40 items: %d on rank 0, %d on rank 1\n", by_rank[0], by_rank[1]);
  } else if (!out.empty()) {
    return fail("a worker rank got results");
  }
  try {
    runner->run(
        8,
        [](std::size_t i) {
          busy(1.0);
          if (i == 5) throw std::runtime_error("item five cannot be computed");
          return std::string("ok");
        },
        1, {});
    if (runner->root()) return fail("rank 0 did not rethrow the failed item");
  } catch (const std::exception& e) {
    if (!runner->root()) return fail("a worker rank threw");
    if (std::string(e.what()).find("item five cannot be computed") == std::string::npos)
      return fail(std::string("unexpected message: ") + e.what());
    std::printf("failed item rethrown on rank 0: %s\n", e.what());
  }
  return 0;
}
