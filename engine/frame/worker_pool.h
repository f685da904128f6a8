#pragma once
// WorkerPool: a few threads that run one dependency graph of tasks at a time.
//
// run_graph() blocks until every task has run; the calling thread works too.
// Among ready tasks the lowest index is taken first, so with no parallelism
// the order is the serial order. If a task throws, the remaining tasks still
// run (their inputs may be wrong, but no thread is left waiting) and the first
// exception is rethrown from run_graph().
#include <condition_variable>
#include <cstdint>
#include <exception>
#include <functional>
#include <mutex>
#include <span>
#include <thread>
#include <vector>

namespace spatial::frame {

class WorkerPool {
 public:
  // extra_threads: threads besides the caller's (0 = everything on the caller).
  explicit WorkerPool(unsigned extra_threads);
  ~WorkerPool();
  WorkerPool(const WorkerPool&) = delete;
  WorkerPool& operator=(const WorkerPool&) = delete;

  // successors[i]: tasks that may start only after task i; indegree[i]: the
  // number of tasks that must finish before task i.
  // caller_only[i] != 0: task i runs on the calling thread only (empty: any task anywhere).
  void run_graph(std::span<const std::vector<std::uint32_t>> successors, std::span<const std::uint32_t> indegree,
                 const std::function<void(std::uint32_t)>& task, std::span<const std::uint8_t> caller_only = {});

  [[nodiscard]] unsigned extra_threads() const { return static_cast<unsigned>(threads_.size()); }

 private:
  struct Job;
  void worker_loop();
  // The caller's share: runs ready tasks until the job is finished. Lock held on entry and exit.
  void work(std::unique_lock<std::mutex>& lock, Job& job);
  // Pops one ready task, runs it unlocked, releases its successors. Lock held on entry and exit.
  void run_one(std::unique_lock<std::mutex>& lock, Job& job, bool caller);
  // Whether a ready task is there that this thread may run.
  static bool has_ready_for(const Job& job, bool caller);

  std::mutex mutex_;
  std::condition_variable work_cv_;
  std::condition_variable done_cv_;
  std::vector<std::thread> threads_;
  Job* job_ = nullptr;
  unsigned active_ = 0;
  bool stop_ = false;
};

}  // namespace spatial::frame
