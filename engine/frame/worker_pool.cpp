#include "engine/frame/worker_pool.h"

#include <algorithm>

#include "engine/core/assert.h"

namespace spatial::frame {

struct WorkerPool::Job {
  std::span<const std::vector<std::uint32_t>> successors;
  std::vector<std::uint32_t> waiting_on;  // remaining predecessors per task
  std::vector<std::uint32_t> ready;       // sorted descending: back() is the lowest index
  const std::function<void(std::uint32_t)>* task = nullptr;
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
                           std::span<const std::uint32_t> indegree, const std::function<void(std::uint32_t)>& task) {
  SPATIAL_ASSERT(successors.size() == indegree.size(), "run_graph: successors and indegree differ in size");
  Job job;
  job.successors = successors;
  job.waiting_on.assign(indegree.begin(), indegree.end());
  job.task = &task;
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

void WorkerPool::run_one(std::unique_lock<std::mutex>& lock, Job& job) {
  const std::uint32_t index = job.ready.back();
  job.ready.pop_back();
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
    run_one(lock, job);
  }
}

void WorkerPool::worker_loop() {
  std::unique_lock lock(mutex_);
  while (true) {
    work_cv_.wait(lock, [&] { return stop_ || (job_ != nullptr && !job_->ready.empty()); });
    if (stop_) return;
    // Run ready tasks; go back to waiting when none are ready (the caller waits for the end).
    while (job_ != nullptr && !job_->ready.empty()) run_one(lock, *job_);
  }
}

}  // namespace spatial::frame
