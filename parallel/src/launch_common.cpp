// The parts of launching that do not need MPI.
#include <vca/parallel/launch.hpp>

#include <algorithm>
#include <cstdlib>
#include <thread>

namespace vca::parallel {

unsigned threads_per_rank(int ranks_on_node) {
  if (const char* env = std::getenv("VCA_THREADS")) {
    const int n = std::atoi(env);
    if (n > 0) return static_cast<unsigned>(n);
  }
  const unsigned hw = std::max(1u, std::thread::hardware_concurrency());
  return std::max(1u, hw / static_cast<unsigned>(std::max(1, ranks_on_node)));
}

}  // namespace vca::parallel
