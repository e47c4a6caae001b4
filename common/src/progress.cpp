#include <vca/common/progress.hpp>

#include <cstdio>
#include <unistd.h>

namespace vca::common {

Progress::Progress(std::string label, std::size_t total)
    : label_(std::move(label)),
      total_(total),
      enabled_(::isatty(STDERR_FILENO) != 0 && total > 0),
      start_(std::chrono::steady_clock::now()) {
  if (enabled_) draw(0);
}

Progress::~Progress() { done(); }

void Progress::tick(std::size_t n) {
  const std::size_t c = count_.fetch_add(n) + n;
  if (enabled_) draw(c);
}

void Progress::draw(std::size_t count) {
  std::lock_guard lock(mutex_);
  if (finished_) return;
  constexpr int width = 40;
  const double frac = total_ ? static_cast<double>(count) / static_cast<double>(total_) : 1.0;
  const int filled = static_cast<int>(frac * width + 0.5);
  const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  std::fprintf(stderr, "\r%s [", label_.c_str());
  for (int i = 0; i < width; ++i) std::fputc(i < filled ? '#' : '.', stderr);
  std::fprintf(stderr, "] %zu/%zu  %.1f s", count, total_, elapsed);
  std::fflush(stderr);
}

void Progress::done() {
  std::lock_guard lock(mutex_);
  if (finished_) return;
  finished_ = true;
  if (enabled_) {
    std::fputc('\n', stderr);
    std::fflush(stderr);
  }
}

}  // namespace vca::common
