// Runs under mpirun (ctest: 1, 2 and 3 processes): the whole-row response with its passages
// spread over the processes is bit for bit the one-process wheel (every blade's α and c_m at
// every step), mistuned and with Newton sub-iterations that stop on a tolerance; a stop asked
// by one process stops all at the same step, and each process's checkpoint continues the run
// bit for bit.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include <tdflutter/mpi/wheel.hpp>
#include <tdflutter/study/instances.hpp>

#include "../study/reduced_plate.hpp"

namespace {

using namespace tdflutter;
namespace fs = std::filesystem;

struct reduced_wheel {
  mpi::communicator comm;
  study::analysis_case c = tdflutter_tests::reduced_flat_plate_case(40);
  study::observer_base quiet;
  study::steady_result steady = mpi::steady_flow(comm, c, quiet);
  study::wheel_settings w = [] {
    study::wheel_settings s;
    s.blades = 5;  // 3 + 2 on two processes, 2 + 2 + 1 on three: a process with one passage
    s.mistuning = study::mistuning_pattern::random;
    s.mistuning_delta = 0.03;
    s.free_cycles = 4;
    return s;
  }();
  /// The one-process wheel (matched_ring, one thread), the reference of every comparison.
  study::wheel_response_result serial = [this] {
    auto one = c;
    one.threads = 1;
    return study::wheel_response<cascade::bdf2_flow>(one, w, steady, 1.0, quiet);
  }();
};
reduced_wheel& wheel() { return tdflutter_tests::shared<reduced_wheel>(); }

/// The first step at which two wheels' histories differ in any bit (-1: none).
long first_difference(const cascade::time_response& a, const cascade::time_response& b) {
  if (a.alpha.size() != b.alpha.size() || a.tau.size() != b.tau.size()) return 0;
  for (std::size_t n = 0; n < a.tau.size(); ++n)
    for (std::size_t k = 0; k < a.alpha.size(); ++k)
      if (a.alpha[k][n] != b.alpha[k][n] || a.moment[k][n] != b.moment[k][n] || a.tau[n] != b.tau[n]) return static_cast<long>(n);
  return -1;
}

TEST(row_partition, splits_a_row_into_contiguous_near_equal_shares) {
  int next = 0;
  for (int r = 0; r < 3; ++r) {
    const auto p = cascade::row_partition::split(5, 3, r);
    EXPECT_EQ(p.first, next);
    EXPECT_EQ(p.count, r < 2 ? 2 : 1);
    next += p.count;
  }
  EXPECT_EQ(next, 5);
  EXPECT_THROW((void)cascade::row_partition::split(2, 3, 0), invalid_input);
}

TEST(distributed_wheel, is_the_one_process_wheel_bit_for_bit) {
  auto& r = wheel();
  const auto d = mpi::wheel_response<cascade::bdf2_flow>(r.comm, r.c, r.w, r.steady, 1.0, r.quiet);
  ASSERT_EQ(d.response.tau.size(), r.serial.response.tau.size());
  EXPECT_EQ(first_difference(d.response, r.serial.response), -1) << r.comm.size() << " processes";
  ASSERT_EQ(d.modes.size(), r.serial.modes.size());
  EXPECT_EQ(d.least_stable().mode.damping_ratio, r.serial.least_stable().mode.damping_ratio);
  // The response is a real one: every blade moves and the modes were found.
  EXPECT_FALSE(d.modes.empty());
  for (const auto& alpha : d.response.alpha) EXPECT_NE(alpha.back(), 0.0);
}

/// Asks to stop after step `at` on the last process only (the response polls once per step),
/// checkpointing into `file`.
struct stop_on_last_process : study::observer_base {
  const mpi::communicator& comm;
  fs::path file;
  long at;
  bool restart = false;
  mutable long polls = 0;
  stop_on_last_process(const mpi::communicator& c, fs::path f, long step, bool again)
      : comm(c), file(std::move(f)), at(step), restart(again) {}
  [[nodiscard]] bool stop_requested() const override {
    return ++polls == at && !restart && comm.rank() == comm.size() - 1;
  }
  [[nodiscard]] cascade::response_checkpointing response_checkpoint(double) override { return {file, 0, restart}; }
};

TEST(distributed_wheel, stops_everywhere_at_one_step_and_restarts_bit_for_bit) {
  auto& r = wheel();
  const fs::path folder = fs::temp_directory_path() / ("tdflutter_mpi_" + std::to_string(r.comm.size()));
  if (r.comm.root()) fs::create_directories(folder);
  r.comm.barrier();
  const fs::path file = folder / "wheel.ckpt";
  stop_on_last_process first(r.comm, file, 37, false);
  std::string stopped;
  try {
    (void)mpi::wheel_response<cascade::bdf2_flow>(r.comm, r.c, r.w, r.steady, 1.0, first);
  } catch (const run_interrupted& e) {
    stopped = e.what();
  }
  EXPECT_NE(stopped.find("stopped at step 37 of"), std::string::npos) << "process " << r.comm.rank() << ": '" << stopped << "'";
  stop_on_last_process again(r.comm, file, -1, true);
  const auto d = mpi::wheel_response<cascade::bdf2_flow>(r.comm, r.c, r.w, r.steady, 1.0, again);
  EXPECT_EQ(d.response.restarted_at, 37);
  EXPECT_EQ(first_difference(d.response, r.serial.response), -1) << r.comm.size() << " processes";
  r.comm.barrier();
  if (r.comm.root()) fs::remove_all(folder);
}

}  // namespace

int main(int argc, char** argv) {
  tdflutter::mpi::session session(&argc, &argv);
  ::testing::InitGoogleTest(&argc, argv);
  const tdflutter::mpi::communicator comm;
  if (!comm.root()) delete ::testing::UnitTest::GetInstance()->listeners().Release(
      ::testing::UnitTest::GetInstance()->listeners().default_result_printer());
  const int failed = RUN_ALL_TESTS();
  // One verdict for the run: a failure on any process fails every process's exit status.
  return comm.any(failed != 0) ? 1 : 0;
}
