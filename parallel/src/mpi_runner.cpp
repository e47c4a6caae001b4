// The MPI item runner (issue 18): rank 0 hands out items on request and gathers their results;
// every rank (rank 0 included) works on its own threads. docs/performance.md "MPI" has the cost
// model, docs/theory.md 7.6 the protocol.
//
// Protocol (message kinds below; the tag also carries the run's number), all messages point to
// point with rank 0:
//   worker -> 0  kRequest  u64 capacity c (the worker's free threads)
//   0 -> worker  kAssign   up to c u64 item indices; none = no items left (the worker's run() ends)
//   worker -> 0  kResult   u64 index, then the item's bytes
//   worker -> 0  kFailure  u64 index, then the exception's message (the job fails after the gather)
// Items are handed out one request at a time in index order, so cheap and costly items mix
// (dynamic load balancing: a rank that finishes early asks again). Results are stored by index,
// so the gathered vector does not depend on which rank ran what. Only the main thread of each
// rank calls MPI (MPI_THREAD_FUNNELED); the threads that compute never do.
//
// A lost rank: OpenMPI's runtime ends the whole job when a rank dies (default MPI_ERRORS_ARE_FATAL
// and the launcher's abort on an abnormal exit); the app's SIGTERM handler then removes the
// staging directories, so nothing half-written is left (tested: tests/mpi).
#include <vca/parallel/launch.hpp>

#include <mpi.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <exception>
#include <mutex>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include <fmt/format.h>

#include <vca/common/parallel.hpp>

namespace vca::parallel {

namespace {

enum Kind : int { kRequest = 0, kAssign = 1, kResult = 2, kFailure = 3 };

/// The tag of a message of @p kind in run number @p epoch. Every rank calls run() the same number
/// of times (each call is collective), so the epochs agree; a new tag per run keeps a worker's
/// first request of the next run from being read by rank 0 while it still finishes this one.
/// MPI guarantees tags up to 32767: 8000 epochs x 4 kinds, reused cyclically.
int tag(Kind kind, std::uint64_t epoch) { return 100 + 4 * static_cast<int>(epoch % 8000) + kind; }

std::string with_index(std::uint64_t i, const std::string& bytes) {
  std::string m(sizeof i, '\0');
  std::memcpy(m.data(), &i, sizeof i);
  return m + bytes;
}

void send_bytes(const std::string& m, int tag) {
  if (m.size() > static_cast<std::size_t>(std::numeric_limits<int>::max()))
    throw std::runtime_error("MPI runner: an item's result exceeds 2 GB");
  MPI_Send(m.data(), static_cast<int>(m.size()), MPI_BYTE, 0, tag, MPI_COMM_WORLD);
}

/// Test hook (tests/mpi): the rank named by VCA_MPI_TEST_LOSE_RANK kills itself on its first
/// assignment, as a node failure would.
void maybe_lose_this_rank(int rank) {
  if (const char* v = std::getenv("VCA_MPI_TEST_LOSE_RANK"); v && std::atoi(v) == rank) std::raise(SIGKILL);
}

class MpiRunner final : public common::ItemRunner {
 public:
  MpiRunner(int rank, int size, unsigned threads) : rank_(rank), size_(size), threads_(threads) {}
  ~MpiRunner() override { MPI_Finalize(); }

  bool root() const override { return rank_ == 0; }
  int ranks() const override { return size_; }

  std::vector<std::string> run(std::size_t n, const common::ItemWork& work, unsigned threads,
                               const std::function<void(std::size_t)>& on_done) override {
    const unsigned t = threads ? threads : threads_;
    ++epoch_;
    if (rank_ == 0) return run_root(n, work, t, on_done);
    run_worker(work, t);
    return {};
  }

 private:
  // Rank 0: its own threads take items from the shared counter; its main thread answers
  // requests and stores results until every item is in and every worker has been told to stop.
  std::vector<std::string> run_root(std::size_t n, const common::ItemWork& work, unsigned t,
                                    const std::function<void(std::size_t)>& on_done) {
    std::vector<std::string> out(n);
    std::mutex mutex;
    std::size_t next = 0;
    std::atomic<std::size_t> done{0};
    std::exception_ptr error;
    std::string remote_error;
    auto take = [&](std::uint64_t cap) {
      std::lock_guard lock(mutex);
      std::vector<std::uint64_t> idx;
      while (idx.size() < cap && next < n) idx.push_back(next++);
      return idx;
    };
    std::vector<std::thread> pool;
    // Whatever leaves this function, the threads are stopped (no more items) and joined first.
    struct Join {
      std::vector<std::thread>& pool;
      std::mutex& mutex;
      std::size_t& next;
      std::size_t n;
      ~Join() {
        {
          std::lock_guard lock(mutex);
          next = n;
        }
        for (auto& th : pool)
          if (th.joinable()) th.join();
      }
    } join{pool, mutex, next, n};
    for (unsigned k = 0; k < t; ++k)
      pool.emplace_back([&] {
        for (;;) {
          const auto idx = take(1);
          if (idx.empty()) return;
          std::string r;
          try {
            r = work(idx[0]);
          } catch (...) {
            std::lock_guard lock(mutex);
            if (!error) error = std::current_exception();
          }
          {
            std::lock_guard lock(mutex);
            out[idx[0]] = std::move(r);
          }
          if (on_done) on_done(idx[0]);
          ++done;
        }
      });
    int stopped = 0;
    while (done.load() < n || stopped < size_ - 1) {
      int flag = 0;
      MPI_Status st;
      for (Kind k : {kRequest, kResult, kFailure}) {
        MPI_Iprobe(MPI_ANY_SOURCE, tag(k, epoch_), MPI_COMM_WORLD, &flag, &st);
        if (flag) break;
      }
      if (!flag) {
        // Idle: a short sleep keeps the polling thread off the cores the items need; 0.2 ms is
        // small against an item (a screening sweep: ~1 s).
        std::this_thread::sleep_for(std::chrono::microseconds(200));
        continue;
      }
      if (st.MPI_TAG == tag(kRequest, epoch_)) {
        std::uint64_t cap = 0;
        MPI_Recv(&cap, 1, MPI_UINT64_T, st.MPI_SOURCE, st.MPI_TAG, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
        const auto idx = take(cap);
        MPI_Send(idx.data(), static_cast<int>(idx.size()), MPI_UINT64_T, st.MPI_SOURCE, tag(kAssign, epoch_),
                 MPI_COMM_WORLD);
        if (idx.empty()) ++stopped;
      } else {
        int count = 0;
        MPI_Get_count(&st, MPI_BYTE, &count);
        std::string m(static_cast<std::size_t>(count), '\0');
        MPI_Recv(m.data(), count, MPI_BYTE, st.MPI_SOURCE, st.MPI_TAG, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
        std::uint64_t i = 0;
        std::memcpy(&i, m.data(), sizeof i);
        if (st.MPI_TAG == tag(kFailure, epoch_) && remote_error.empty())
          remote_error = fmt::format("rank {}, item {}: {}", st.MPI_SOURCE, i, m.substr(sizeof i));
        {
          std::lock_guard lock(mutex);
          out.at(i) = m.substr(sizeof i);
        }
        if (on_done) on_done(i);
        ++done;
      }
    }
    for (auto& th : pool) th.join();
    if (error) std::rethrow_exception(error);
    if (!remote_error.empty()) throw std::runtime_error(remote_error);
    return out;
  }

  // A worker rank: ask for as many items as it has threads, run them, send the results, ask
  // again, until rank 0 has nothing left.
  void run_worker(const common::ItemWork& work, unsigned t) {
    for (bool first = true;; first = false) {
      const std::uint64_t cap = t;
      MPI_Send(&cap, 1, MPI_UINT64_T, 0, tag(kRequest, epoch_), MPI_COMM_WORLD);
      MPI_Status st;
      MPI_Probe(0, tag(kAssign, epoch_), MPI_COMM_WORLD, &st);
      int count = 0;
      MPI_Get_count(&st, MPI_UINT64_T, &count);
      std::vector<std::uint64_t> idx(static_cast<std::size_t>(count));
      MPI_Recv(idx.data(), count, MPI_UINT64_T, 0, tag(kAssign, epoch_), MPI_COMM_WORLD, MPI_STATUS_IGNORE);
      if (idx.empty()) return;
      if (first) maybe_lose_this_rank(rank_);
      std::vector<std::string> res(idx.size());
      std::vector<std::string> failure(idx.size());
      common::parallel_for(
          idx.size(),
          [&](std::size_t k) {
            try {
              res[k] = work(idx[k]);
            } catch (const std::exception& e) {
              failure[k] = e.what()[0] ? e.what() : "exception";
            } catch (...) {
              failure[k] = "unknown exception";
            }
          },
          t);
      for (std::size_t k = 0; k < idx.size(); ++k)
        if (failure[k].empty()) send_bytes(with_index(idx[k], res[k]), tag(kResult, epoch_));
        else send_bytes(with_index(idx[k], failure[k]), tag(kFailure, epoch_));
    }
  }

  int rank_, size_;
  unsigned threads_;
  std::uint64_t epoch_ = 0;  ///< run() calls so far (the same on every rank)
};

bool launched_by_mpi() {
  for (const char* var : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_RANK"})
    if (std::getenv(var)) return true;
  return false;
}

}  // namespace

bool built_with_mpi() { return true; }

std::unique_ptr<common::ItemRunner> launch(int& argc, char**& argv) {
  if (!launched_by_mpi()) return nullptr;
  if (const char* v = std::getenv("OMPI_COMM_WORLD_SIZE"); v && std::atoi(v) == 1) return nullptr;
  int provided = 0;
  MPI_Init_thread(&argc, &argv, MPI_THREAD_FUNNELED, &provided);
  if (provided < MPI_THREAD_FUNNELED) {
    MPI_Finalize();
    throw std::runtime_error("the MPI library does not support MPI_THREAD_FUNNELED");
  }
  int rank = 0, size = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  if (size == 1) {
    MPI_Finalize();
    return nullptr;
  }
  MPI_Comm node;
  MPI_Comm_split_type(MPI_COMM_WORLD, MPI_COMM_TYPE_SHARED, rank, MPI_INFO_NULL, &node);
  int on_node = 1;
  MPI_Comm_size(node, &on_node);
  MPI_Comm_free(&node);
  return std::make_unique<MpiRunner>(rank, size, threads_per_rank(on_node));
}

}  // namespace vca::parallel
