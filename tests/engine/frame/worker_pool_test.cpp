#include "engine/frame/worker_pool.h"

#include <gtest/gtest.h>

#include <atomic>
#include <mutex>
#include <stdexcept>

namespace spatial::frame {
namespace {

TEST(WorkerPool, RespectsDependencies) {
  // A diamond repeated: 0 -> {1,2} -> 3, run many times.
  const std::vector<std::vector<std::uint32_t>> succ = {{1, 2}, {3}, {3}, {}};
  const std::vector<std::uint32_t> indegree = {0, 1, 1, 2};
  WorkerPool pool(3);
  for (int round = 0; round < 500; ++round) {
    std::mutex m;
    std::vector<std::uint32_t> order;
    pool.run_graph(succ, indegree, [&](std::uint32_t i) {
      std::lock_guard lock(m);
      order.push_back(i);
    });
    ASSERT_EQ(order.size(), 4u);
    EXPECT_EQ(order.front(), 0u);
    EXPECT_EQ(order.back(), 3u);
  }
}

TEST(WorkerPool, SerialPoolRunsInIndexOrder) {
  const std::vector<std::vector<std::uint32_t>> succ(5);
  const std::vector<std::uint32_t> indegree(5, 0);
  WorkerPool pool(0);
  std::vector<std::uint32_t> order;
  pool.run_graph(succ, indegree, [&](std::uint32_t i) { order.push_back(i); });
  EXPECT_EQ(order, (std::vector<std::uint32_t>{0, 1, 2, 3, 4}));
}

TEST(WorkerPool, ExceptionIsRethrownAfterAllTasksRan) {
  const std::vector<std::vector<std::uint32_t>> succ = {{1}, {}, {}};
  const std::vector<std::uint32_t> indegree = {0, 1, 0};
  WorkerPool pool(2);
  std::atomic<int> ran{0};
  EXPECT_THROW(pool.run_graph(succ, indegree,
                              [&](std::uint32_t i) {
                                ++ran;
                                if (i == 0) throw std::runtime_error("boom");
                              }),
               std::runtime_error);
  EXPECT_EQ(ran.load(), 3);
  // The pool is still usable.
  pool.run_graph(succ, indegree, [&](std::uint32_t) { ++ran; });
  EXPECT_EQ(ran.load(), 6);
}

}  // namespace
}  // namespace spatial::frame
