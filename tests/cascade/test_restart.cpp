// Checkpoints of a response run: a run stopped and restarted reproduces the uninterrupted one
// bit for bit; a corrupt or foreign checkpoint is refused with its file named; a diverging run
// keeps its last good state.
#include <gtest/gtest.h>

#include <atomic>
#include <filesystem>
#include <fstream>

#include <tdflutter/cascade/time_response.hpp>
#include <tdflutter/io/grid_files.hpp>
#include <tdflutter/study/files.hpp>

namespace {

using namespace tdflutter;
namespace fs = std::filesystem;

struct small_run {
  cascade::cascade_case c = [] {
    auto k = cascade::flat_plate_case();
    k.grid.ni = 101;
    k.grid.nj = 14;
    return k;
  }();
  cascade::aeroelastic_settings s = [] {
    cascade::aeroelastic_settings a;
    a.section.reduced_speed = 0.9;
    a.steps_per_cycle = 40;
    a.forced_cycles = 1;
    return a;
  }();
  cascade::cascade_flow flow{c};
  structured_field<conserved<2>> steady = flow.steady(5000, 8.0).state;

  /// Stops (as a signal handler would) after `stop_after` steps.
  struct stopper {
    long stop_after;
    long steps = 0;
    [[nodiscard]] bool stop_requested() const { return steps == stop_after; }
    template <class Cascade>
    void on(const cascade::response_step<Cascade>&) {
      ++steps;
    }
  };

  cascade::time_response run(const cascade::response_checkpointing& ck, long stop_after = -1) const {
    return cascade::run_time_response(flow, s, 3, steady, stopper{stop_after}, 1, ck);
  }
};

fs::path scratch(const char* name) {
  const auto d = fs::temp_directory_path() / "tdflutter_restart_test";
  fs::create_directories(d);
  fs::remove(d / name);
  return d / name;
}

}  // namespace

TEST(restart, a_stopped_and_restarted_response_is_the_uninterrupted_one_bit_for_bit) {
  const small_run r;
  const auto reference = r.run({});
  const auto file = scratch("stop.ckpt");
  // Stop in the forced phase and again in the free phase, restarting each time.
  EXPECT_THROW((void)r.run({file, 25, true}, 33), run_interrupted);
  EXPECT_THROW((void)r.run({file, 25, true}, 60), run_interrupted);
  const auto resumed = r.run({file, 25, true});
  EXPECT_EQ(resumed.restarted_at, 33 + 60);
  ASSERT_EQ(resumed.tau.size(), reference.tau.size());
  EXPECT_EQ(resumed.tau, reference.tau);
  for (std::size_t k = 0; k < reference.alpha.size(); ++k) {
    EXPECT_EQ(resumed.alpha[k], reference.alpha[k]) << "blade " << k;
    EXPECT_EQ(resumed.moment[k], reference.moment[k]) << "blade " << k;
  }
  EXPECT_EQ(resumed.fit[0].damping_ratio, reference.fit[0].damping_ratio);
}

TEST(restart, corrupt_truncated_and_foreign_checkpoints_are_refused) {
  const small_run r;
  const auto file = scratch("refuse.ckpt");
  EXPECT_THROW((void)r.run({file, 0, true}, 10), run_interrupted);
  const auto size = fs::file_size(file);
  {  // flip the bits of one byte in the middle (setting it to a constant may leave it as it was)
    std::fstream f(file, std::ios::in | std::ios::out | std::ios::binary);
    f.seekg(static_cast<std::streamoff>(size / 2));
    const char byte = static_cast<char>(f.get());
    f.seekp(static_cast<std::streamoff>(size / 2));
    f.put(static_cast<char>(~byte));
  }
  try {
    (void)r.run({file, 0, true});
    FAIL() << "a corrupt checkpoint was accepted";
  } catch (const invalid_input& e) {
    EXPECT_NE(std::string(e.what()).find("checksum"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(file.string()), std::string::npos) << e.what();
  }
  EXPECT_THROW((void)r.run({file, 0, true}, 10), invalid_input) << "still corrupt";
  fs::remove(file);
  EXPECT_THROW((void)r.run({file, 0, true}, 10), run_interrupted);
  fs::resize_file(file, size - 100);
  EXPECT_THROW((void)r.run({file, 0, true}), invalid_input) << "truncated";
  fs::remove(file);
  EXPECT_THROW((void)r.run({file, 0, true}, 10), run_interrupted);
  small_run other;
  other.s.section.reduced_speed = 0.95;
  try {
    (void)other.run({file, 0, true});
    FAIL() << "a checkpoint of another V* was accepted";
  } catch (const invalid_input& e) {
    EXPECT_NE(std::string(e.what()).find("different run"), std::string::npos) << e.what();
  }
}

TEST(restart, a_diverging_response_stops_with_where_and_when_and_keeps_its_last_good_state) {
  small_run r;
  r.s.amplitude_deg = 4.5;
  r.s.section.reduced_speed = 30.0;  // a very soft spring: the moment throws the blade far past 5°
  r.s.section.mass_ratio = 5.0;
  const auto dir = fs::temp_directory_path() / "tdflutter_restart_test" / "diverged";
  fs::remove_all(dir);
  const auto response = r.run({});
  ASSERT_TRUE(response.diverged) << "this set-up is meant to fold the grid within 4 cycles";
  std::printf("%s\n", response.divergence.c_str());
  EXPECT_NE(response.divergence.find("step"), std::string::npos);
  EXPECT_NE(response.divergence.find("node ("), std::string::npos) << "the grid point";
  EXPECT_NE(response.divergence.find("blade "), std::string::npos) << "the blade";
  EXPECT_NE(response.divergence.find("tau = "), std::string::npos) << "the time";
  ASSERT_EQ(response.last_good.size(), 2u) << "every passage's last completed level";
  const auto where = study::write_last_good_state(dir, response);
  EXPECT_NE(where.find(dir.string()), std::string::npos) << where;
  EXPECT_TRUE(fs::exists(dir / "last_good_passage0.vts"));
  const auto last = io::read_vts(dir / "last_good_passage0.vts");
  ASSERT_NE(last.field("density"), nullptr);
  EXPECT_GT(last.field("density")->minCoeff(), 0.0) << "the last good state is physical";
}
