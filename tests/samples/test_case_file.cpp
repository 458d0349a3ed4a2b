// Case files: the effective configuration written into a run folder reads back to the same case.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "../../samples/common/case_file.hpp"

namespace fs = std::filesystem;

namespace {
std::string text_of(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}
}  // namespace

TEST(CaseFile, EffectiveConfigurationRoundTrips) {
  const fs::path dir = fs::temp_directory_path() / "tdflutter_case_round_trip";
  fs::create_directories(dir);
  for (const char* name : {"flat_plate", "sstf_rotor", "sstf_stator"}) {
    const fs::path source = fs::path(TDFLUTTER_SOURCE_DIR) / "cases" / (std::string(name) + ".toml");
    const auto first = samples::read_case_file(source, {"unsteady.steps_per_cycle=123", "render.field=mach"});
    samples::write_case_file(first, dir / "a.toml");
    const auto second = samples::read_case_file(dir / "a.toml");
    samples::write_case_file(second, dir / "b.toml");
    EXPECT_EQ(text_of(dir / "a.toml"), text_of(dir / "b.toml")) << name;
    EXPECT_EQ(second.unsteady.steps_per_cycle, 123) << "the override is part of the effective configuration";
    EXPECT_EQ(second.render.field, "mach");
    EXPECT_EQ(second.base, first.base);
    EXPECT_EQ(second.cascade.grid.ni, first.cascade.grid.ni);
    EXPECT_EQ(second.cascade.inlet_mach, first.cascade.inlet_mach) << "doubles written exactly";
    EXPECT_EQ(second.cascade.section.thickness, first.cascade.section.thickness);
    EXPECT_EQ(second.flutter.reduced_speeds[1], first.flutter.reduced_speeds[1]);
    EXPECT_EQ(second.structure.elastic_axis, first.structure.elastic_axis);
  }
}

TEST(CaseFile, OverridesAreValidatedLikeTheFile) {
  const fs::path source = fs::path(TDFLUTTER_SOURCE_DIR) / "cases" / "flat_plate.toml";
  EXPECT_THROW((void)samples::read_case_file(source, {"unsteady.steps_per_cycle=5"}), samples::case_file_error);
  EXPECT_THROW((void)samples::read_case_file(source, {"flow.mahc=2"}), samples::case_file_error);
  EXPECT_THROW((void)samples::read_case_file(source, {"no_equals_sign"}), samples::case_file_error);
  try {
    (void)samples::read_case_file(source, {"grid.ni=abc"});
    FAIL() << "a string for an integer key is accepted";
  } catch (const samples::case_file_error& e) {
    EXPECT_NE(std::string(e.what()).find("--set: key 'grid.ni' has the wrong type"), std::string::npos) << e.what();
  }
}
