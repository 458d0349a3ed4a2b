// thread_team: every task of every run runs exactly once, whatever the task counts of
// consecutive runs (a worker leaving one run's claim loop must not take a task of the
// next with the previous count; the previous claim loop could, and hung this test).
#include <gtest/gtest.h>

#include <atomic>
#include <stdexcept>
#include <vector>

#include <tdflutter/core/thread_team.hpp>

namespace {

using tdflutter::thread_team;

TEST(thread_team, each_task_of_runs_with_changing_counts_runs_once) {
  thread_team team(2);
  std::vector<std::atomic<int>> runs(64);
  for (int run = 0; run < 20000; ++run) {
    const int tasks = 1 + (run * 7919) % 37;  // 1 … 37, changing every run
    for (int k = 0; k < tasks; ++k) runs[static_cast<std::size_t>(k)] = 0;
    auto f = [&](int k) { ++runs[static_cast<std::size_t>(k)]; };
    team.run(tasks, f);
    for (int k = 0; k < tasks; ++k) ASSERT_EQ(runs[static_cast<std::size_t>(k)].load(), 1) << "run " << run << ", task " << k;
  }
}

TEST(thread_team, a_task_exception_reaches_the_caller_after_all_tasks) {
  thread_team team(2);
  std::atomic<int> done{0};
  auto f = [&](int k) {
    ++done;
    if (k == 3) throw std::runtime_error("task 3");
  };
  EXPECT_THROW(team.run(8, f), std::runtime_error);
  EXPECT_EQ(done.load(), 8);
  auto g = [&](int) { ++done; };
  team.run(5, g);  // the team is usable afterwards
  EXPECT_EQ(done.load(), 13);
}

}  // namespace
