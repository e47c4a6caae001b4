#pragma once
// A terminal progress bar on stderr for anything that takes more than a couple of seconds.
// It draws only when stderr is a terminal (CI logs stay clean) and is thread-safe.
#include <atomic>
#include <chrono>
#include <mutex>
#include <string>

namespace vca::common {

class Progress {
 public:
  Progress(std::string label, std::size_t total);
  ~Progress();
  void tick(std::size_t n = 1);  ///< thread-safe
  void done();

 private:
  void draw(std::size_t count);
  std::string label_;
  std::size_t total_;
  std::atomic<std::size_t> count_{0};
  std::mutex mutex_;
  bool enabled_;
  bool finished_ = false;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace vca::common
