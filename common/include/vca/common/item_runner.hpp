#pragma once
// Where independent work items run (issue 18): in this process on threads (LocalRunner, the
// default), or spread over the ranks of an MPI job (vca_parallel's MpiRunner, installed by the
// app when it is launched by mpirun). The libraries see only this interface, never MPI.
//
// An item's result travels as bytes (ByteWriter / ByteReader, bytes.hpp): work(i) returns the
// bytes of item i wherever it ran; run() returns them in item order on the root rank. The
// libraries serialise the same way in one process, so a result cannot depend on where it ran.
#include <cstddef>
#include <functional>
#include <string>
#include <vector>

namespace vca::common {

using ItemWork = std::function<std::string(std::size_t)>;

class ItemRunner {
 public:
  virtual ~ItemRunner() = default;
  /// Run items 0..n-1 (each exactly once, somewhere): on the root, the n results in item order;
  /// on the other ranks an empty vector (they only work). @p threads per rank (0: the runner's
  /// default). @p on_done(i) is called on the root as item i's result arrives (progress).
  /// An exception thrown by work() is rethrown (locally) or ends the job (on another rank):
  /// callers mark failed items in their result instead of throwing.
  virtual std::vector<std::string> run(std::size_t n, const ItemWork& work, unsigned threads,
                                       const std::function<void(std::size_t)>& on_done) = 0;
  virtual bool root() const { return true; }
  virtual int ranks() const { return 1; }
};

/// Threads of this process (parallel_for): dynamic hand-out, slot i for item i.
class LocalRunner final : public ItemRunner {
 public:
  std::vector<std::string> run(std::size_t n, const ItemWork& work, unsigned threads,
                               const std::function<void(std::size_t)>& on_done) override;
};

/// The runner of this process: the one installed by set_item_runner (the app's MPI runner), or
/// a LocalRunner.
ItemRunner& item_runner();
/// Install @p r (nullptr: back to the LocalRunner). Called once by main() before any work; the
/// object must outlive every use.
void set_item_runner(ItemRunner* r);

}  // namespace vca::common
