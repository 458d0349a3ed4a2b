// The programs' one mapping from what went wrong to an exit status and a message
// (samples/common/exit_status.hpp): a moving grid that folds names the keys to change.
#include <gtest/gtest.h>

#include "common/exit_status.hpp"

namespace {

TEST(exit_status, a_fold_in_motion_names_the_keys_to_change) {
  testing::internal::CaptureStderr();
  const int status = samples::exit_status_of("tdflutter", "case.toml", []() -> int {
    throw tdflutter::divergence_error("euler_solver: the moving grid folded: GCL volume -2e-07 at node (286, 63) at tau = 0.29");
  });
  const std::string message = testing::internal::GetCapturedStderr();
  EXPECT_EQ(status, 1);
  EXPECT_NE(message.find("GCL volume -2e-07 at node (286, 63)"), std::string::npos) << message;
  EXPECT_NE(message.find("lower unsteady.amplitude_deg"), std::string::npos) << message;
  EXPECT_NE(message.find("grid.ni / grid.nj"), std::string::npos) << message;
}

TEST(exit_status, other_divergence_gets_no_grid_advice) {
  testing::internal::CaptureStderr();
  const int status = samples::exit_status_of("tdflutter", "case.toml", []() -> int {
    throw tdflutter::divergence_error("euler_solver: NaN at node (3, 4)");
  });
  const std::string message = testing::internal::GetCapturedStderr();
  EXPECT_EQ(status, 1);
  EXPECT_EQ(message.find("unsteady.amplitude_deg"), std::string::npos) << message;
}

TEST(exit_status, invalid_input_is_status_2_with_the_case_file) {
  testing::internal::CaptureStderr();
  const int status = samples::exit_status_of("tdflutter", "case.toml", []() -> int {
    throw tdflutter::invalid_input("grid.ni = 3 must be at least 61");
  });
  const std::string message = testing::internal::GetCapturedStderr();
  EXPECT_EQ(status, 2);
  EXPECT_NE(message.find("tdflutter: case.toml: grid.ni = 3"), std::string::npos) << message;
}

}  // namespace
