// thread_team: every task of every run runs exactly once, whatever the task counts of
// consecutive runs (a worker still in one run must not take a task of the next with the
// previous count; an earlier claim loop could, and hung this test).
#include <gtest/gtest.h>

#include <atomic>
#include <stdexcept>
#include <thread>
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

// Each thread runs one contiguous block of the tasks, the same in every run of that count, the
// caller the first: a passage stays with one core (and its caches) from fork to fork.
TEST(thread_team, the_same_task_runs_on_the_same_thread_in_every_run) {
  for (const int threads : {2, 3}) {
    thread_team team(threads);
    constexpr int tasks = 12;
    std::vector<std::thread::id> first(tasks), now(tasks);
    auto record = [&](std::vector<std::thread::id>& into) {
      auto f = [&](int k) { into[static_cast<std::size_t>(k)] = std::this_thread::get_id(); };
      team.run(tasks, f);
    };
    record(first);
    for (int run = 0; run < 200; ++run) {
      record(now);
      ASSERT_EQ(now, first) << threads << " threads, run " << run;
    }
    for (int t = 0; t < threads; ++t)
      for (int k = team.first_task(t, tasks); k < team.first_task(t + 1, tasks); ++k) {
        EXPECT_EQ(first[static_cast<std::size_t>(k)], first[static_cast<std::size_t>(team.first_task(t, tasks))]);
        if (t == 0) EXPECT_EQ(first[static_cast<std::size_t>(k)], std::this_thread::get_id()) << "task " << k;
        else EXPECT_NE(first[static_cast<std::size_t>(k)], std::this_thread::get_id()) << "task " << k;
      }
    EXPECT_EQ(team.first_task(threads, tasks), tasks);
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
