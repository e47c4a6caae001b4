#include <vca/common/item_runner.hpp>

#include <atomic>

#include <vca/common/parallel.hpp>

namespace vca::common {

std::vector<std::string> LocalRunner::run(std::size_t n, const ItemWork& work, unsigned threads,
                                          const std::function<void(std::size_t)>& on_done) {
  std::vector<std::string> out(n);
  parallel_for(
      n,
      [&](std::size_t i) {
        out[i] = work(i);
        if (on_done) on_done(i);
      },
      threads);
  return out;
}

namespace {
// The installed runner: set once by main() before any work starts (a process-wide choice, as
// the process is either one rank of an MPI job or not), read afterwards.
std::atomic<ItemRunner*> g_runner{nullptr};
}  // namespace

ItemRunner& item_runner() {
  static LocalRunner local;
  ItemRunner* r = g_runner.load();
  return r ? *r : local;
}

void set_item_runner(ItemRunner* r) { g_runner.store(r); }

}  // namespace vca::common
