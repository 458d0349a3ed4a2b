// The programs' one mapping from what went wrong to an exit status and a message
// (samples/common/exit_status.hpp): a moving grid that folds names the keys to change.
#include <gtest/gtest.h>

#include <string>
#include <utility>

#include "common/exit_status.hpp"

namespace {

/// The status and the stderr text of a program body that throws `error`.
template <class Error>
std::pair<int, std::string> outcome_of(const Error& error) {
  testing::internal::CaptureStderr();
  const int status = samples::exit_status_of("tdflutter", "case.toml", [&]() -> int { throw error; });
  return {status, testing::internal::GetCapturedStderr()};
}

bool contains(const std::string& text, const char* part) { return text.find(part) != std::string::npos; }

TEST(exit_status, a_fold_in_motion_names_the_keys_to_change) {
  const auto [status, message] = outcome_of(tdflutter::divergence_error(
      "euler_solver: the moving grid folded: GCL volume -2e-07 at node (286, 63) at tau = 0.29"));
  EXPECT_EQ(status, 1);
  EXPECT_TRUE(contains(message, "GCL volume -2e-07 at node (286, 63)")) << message;
  EXPECT_TRUE(contains(message, "lower unsteady.amplitude_deg")) << message;
  EXPECT_TRUE(contains(message, "grid.ni / grid.nj")) << message;
  EXPECT_TRUE(contains(message, "grid.fan_free_fraction")) << message;
}

TEST(exit_status, other_divergence_gets_no_grid_advice) {
  const auto [status, message] = outcome_of(tdflutter::divergence_error("euler_solver: NaN at node (3, 4)"));
  EXPECT_EQ(status, 1);
  EXPECT_FALSE(contains(message, "unsteady.amplitude_deg")) << message;
}

TEST(exit_status, invalid_input_is_status_2_with_the_case_file) {
  const auto [status, message] = outcome_of(tdflutter::invalid_input("grid.ni = 3 must be at least 61"));
  EXPECT_EQ(status, 2);
  EXPECT_TRUE(contains(message, "tdflutter: case.toml: grid.ni = 3")) << message;
}

}  // namespace
