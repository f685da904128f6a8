#include "engine/frame/worker_pool.h"

#include <algorithm>

#include "engine/core/assert.h"

namespace spatial::frame {

struct WorkerPool::Job {
  std::span<const std::vector<std::uint32_t>> successors;
  std::vector<std::uint32_t> waiting_on;  // remaining predecessors per task
  std::vector<std::uint32_t> ready;       // sorted descending: back() is the lowest index
  const std::function<void(std::uint32_t)>* task = nullptr;
  std::span<const std::uint8_t> caller_only;  // per task; empty: none
  std::size_t remaining = 0;
  std::exception_ptr error;
};

WorkerPool::WorkerPool(unsigned extra_threads) {
  threads_.reserve(extra_threads);
  for (unsigned i = 0; i < extra_threads; ++i) threads_.emplace_back([this] { worker_loop(); });
}

WorkerPool::~WorkerPool() {
  {
    std::lock_guard lock(mutex_);
    stop_ = true;
  }
  work_cv_.notify_all();
  for (std::thread& t : threads_) t.join();
}

void WorkerPool::run_graph(std::span<const std::vector<std::uint32_t>> successors,
                           std::span<const std::uint32_t> indegree, const std::function<void(std::uint32_t)>& task,
                           std::span<const std::uint8_t> caller_only) {
  SPATIAL_ASSERT(successors.size() == indegree.size(), "run_graph: successors and indegree differ in size");
  SPATIAL_ASSERT(caller_only.empty() || caller_only.size() == indegree.size(),
                 "run_graph: caller_only and indegree differ in size");
  Job job;
  job.successors = successors;
  job.waiting_on.assign(indegree.begin(), indegree.end());
  job.task = &task;
  job.caller_only = caller_only;
  job.remaining = indegree.size();
  for (std::size_t i = indegree.size(); i-- > 0;)
    if (indegree[i] == 0) job.ready.push_back(static_cast<std::uint32_t>(i));
  if (job.remaining == 0) return;
  SPATIAL_ASSERT(!job.ready.empty(), "run_graph: no task without predecessors (a cycle)");

  std::unique_lock lock(mutex_);
  SPATIAL_ASSERT(job_ == nullptr, "WorkerPool::run_graph is not reentrant");
  job_ = &job;
  work_cv_.notify_all();
  work(lock, job);
  done_cv_.wait(lock, [&] { return job.remaining == 0 && active_ == 0; });
  job_ = nullptr;
  lock.unlock();
  if (job.error) std::rethrow_exception(job.error);
}

bool WorkerPool::has_ready_for(const Job& job, bool caller) {
  if (caller || job.caller_only.empty()) return !job.ready.empty();
  return std::any_of(job.ready.begin(), job.ready.end(), [&](std::uint32_t i) { return job.caller_only[i] == 0; });
}

void WorkerPool::run_one(std::unique_lock<std::mutex>& lock, Job& job, bool caller) {
  // The lowest-numbered ready task this thread may run (a worker skips the caller's).
  auto pick = job.ready.end() - 1;
  if (!caller && !job.caller_only.empty())
    while (job.caller_only[*pick] != 0) --pick;  // has_ready_for() said one is there
  const std::uint32_t index = *pick;
  job.ready.erase(pick);
  ++active_;
  lock.unlock();
  std::exception_ptr error;
  try {
    (*job.task)(index);
  } catch (...) {
    error = std::current_exception();
  }
  lock.lock();
  if (error && !job.error) job.error = error;
  --active_;
  --job.remaining;
  bool released = false;
  for (std::uint32_t next : job.successors[index]) {
    if (--job.waiting_on[next] == 0) {
      job.ready.insert(std::upper_bound(job.ready.begin(), job.ready.end(), next, std::greater<>()), next);
      released = true;
    }
  }
  if (released) work_cv_.notify_all();
  done_cv_.notify_all();
}

void WorkerPool::work(std::unique_lock<std::mutex>& lock, Job& job) {
  while (job.remaining > 0) {
    if (job.ready.empty()) {
      // Wait for a running task to release successors, or for the end.
      done_cv_.wait(lock, [&] { return !job.ready.empty() || job.remaining == 0; });
      continue;
    }
    run_one(lock, job, /*caller=*/true);
  }
}

void WorkerPool::worker_loop() {
  std::unique_lock lock(mutex_);
  while (true) {
    work_cv_.wait(lock, [&] { return stop_ || (job_ != nullptr && has_ready_for(*job_, false)); });
    if (stop_) return;
    // Run ready tasks; go back to waiting when none are ready (the caller waits for the end).
    while (job_ != nullptr && has_ready_for(*job_, false)) run_one(lock, *job_, /*caller=*/false);
  }
}

}  // namespace spatial::frame
