// Case files: the effective configuration written into a run folder reads back to the same case.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include <tdflutter/case_file/case_file.hpp>
#include <tdflutter/case_file/write.hpp>

namespace fs = std::filesystem;
using namespace tdflutter;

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
    const auto first = case_file::read(source, {"unsteady.steps_per_cycle=123", "render.field=mach"});
    case_file::write(first, dir / "a.toml");
    const auto second = case_file::read(dir / "a.toml");
    case_file::write(second, dir / "b.toml");
    EXPECT_EQ(text_of(dir / "a.toml"), text_of(dir / "b.toml")) << name;
    EXPECT_EQ(second.analysis.unsteady.steps_per_cycle, 123) << "the override is part of the effective configuration";
    EXPECT_EQ(second.render.field, "mach");
    EXPECT_EQ(second.analysis.base, first.analysis.base);
    EXPECT_EQ(second.analysis.cascade.grid.ni, first.analysis.cascade.grid.ni);
    EXPECT_EQ(second.analysis.cascade.inlet_mach, first.analysis.cascade.inlet_mach) << "doubles written exactly";
    EXPECT_EQ(second.analysis.cascade.section.thickness, first.analysis.cascade.section.thickness);
    EXPECT_EQ(second.analysis.flutter.reduced_speeds[1], first.analysis.flutter.reduced_speeds[1]);
    EXPECT_EQ(second.analysis.structure.elastic_axis, first.analysis.structure.elastic_axis);
  }
}

TEST(CaseFile, OverridesAreValidatedLikeTheFile) {
  const fs::path source = fs::path(TDFLUTTER_SOURCE_DIR) / "cases" / "flat_plate.toml";
  EXPECT_THROW((void)case_file::read(source, {"unsteady.steps_per_cycle=5"}), case_file::case_file_error);
  EXPECT_THROW((void)case_file::read(source, {"flow.mahc=2"}), case_file::case_file_error);
  EXPECT_THROW((void)case_file::read(source, {"no_equals_sign"}), case_file::case_file_error);
  try {
    (void)case_file::read(source, {"grid.ni=abc"});
    FAIL() << "a string for an integer key is accepted";
  } catch (const case_file::case_file_error& e) {
    EXPECT_NE(std::string(e.what()).find("--set: key 'grid.ni' has the wrong type"), std::string::npos) << e.what();
  }
}
