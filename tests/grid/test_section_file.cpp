// Sections from coordinate files: the three formats read to one contour, either point order,
// a blunt trailing edge closed, built-in sections written and read back to the same grid, sharp
// edges kept, and every kind of bad file refused with its file, line and fault.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include <tdflutter/cascade/paper_cases.hpp>
#include <tdflutter/grid/c_grid.hpp>
#include <tdflutter/grid/section_file.hpp>

namespace {

using namespace tdflutter;
namespace fs = std::filesystem;

const fs::path sections = fs::path(TDFLUTTER_SOURCE_DIR) / "tests" / "sections";

double largest_difference(const std::vector<Eigen::Vector2d>& a, const std::vector<Eigen::Vector2d>& b) {
  EXPECT_EQ(a.size(), b.size());
  double d = 0.0;
  for (std::size_t k = 0; k < std::min(a.size(), b.size()); ++k) d = std::max(d, (a[k] - b[k]).norm());
  return d;
}

TEST(section_file, selig_lednicer_and_csv_of_one_section_read_to_one_contour) {
  const auto selig = grid::read_section_file(sections / "naca0012.dat");
  const auto lednicer = grid::read_section_file(sections / "naca0012_lednicer.dat");
  const auto csv = grid::read_section_file(sections / "naca0012.csv");  // the other point order
  EXPECT_LT(largest_difference(selig.points, lednicer.points), 1e-14);
  EXPECT_LT(largest_difference(selig.points, csv.points), 1e-14);
  EXPECT_EQ(selig.points.front(), Eigen::Vector2d(1.0, 0.0));
  EXPECT_EQ(selig.points[static_cast<std::size_t>(selig.leading_edge)], Eigen::Vector2d(0.0, 0.0));
  // The 4-digit formula's blunt trailing edge (0.00252 c) is closed by the thickness ramp; the
  // round nose's radius is the formula's 1.1019 t² to the spline's resolution of 40 points.
  EXPECT_NEAR(selig.trailing_edge_gap, 0.00252, 2e-5);
  EXPECT_TRUE(selig.sharp_trailing_edge);
  EXPECT_FALSE(selig.sharp_leading_edge);
  EXPECT_NEAR(selig.leading_edge_radius, 1.1019 * 0.12 * 0.12, 0.03 * 1.1019 * 0.12 * 0.12);
  EXPECT_NEAR(selig.thickness, 0.12 - 0.5 * 0.3 * 0.00252, 1e-3);  // the ramp takes half the gap × x
  // Lower surface first: the midpoint of the lower half lies below the chord.
  EXPECT_LT(selig.points[static_cast<std::size_t>(selig.leading_edge / 2)][1], 0.0);
}

TEST(section_file, every_built_in_section_written_and_read_back_gives_the_same_grid) {
  const fs::path dir = fs::temp_directory_path() / "tdflutter_section_round_trip";
  fs::create_directories(dir);
  for (const auto& c : {cascade::flat_plate_case(), cascade::sstf_rotor_case(), cascade::sstf_stator_case()}) {
    const fs::path file = dir / (c.name + ".dat");
    grid::write_section_file(file, c.section, c.name);
    const auto read = grid::section_of_file(file);
    auto o = c.grid;
    o.ni = 113;
    o.nj = 14;
    const auto a = grid::make_c_grid(c.section, o), b = grid::make_c_grid(read, o);
    const double dx = (a.grid.x() - b.grid.x()).abs().maxCoeff(), dy = (a.grid.y() - b.grid.y()).abs().maxCoeff();
    EXPECT_LT(std::max(dx, dy), 1e-6) << c.name;
    EXPECT_NEAR(read.thickness, c.section.thickness, 2e-4) << c.name;
    EXPECT_NEAR(read.trailing_edge_radius, c.section.trailing_edge_radius, 0.02 * c.section.trailing_edge_radius) << c.name;
  }
}

TEST(section_file, a_sharp_biconvex_keeps_its_edges_and_gives_a_valid_grid) {
  const auto sharp = grid::airfoil_section::biconvex(0.05, 0.0, 0.0, 0.0);
  const auto p = grid::surface_points(sharp, 121);
  EXPECT_EQ(p[60], Eigen::Vector2d(0.0, 0.0));
  // The wedge's half-angle at the nose is atan 2t (the half-thickness 2t x(1 − x)).
  EXPECT_NEAR(std::atan2(p[61][1], p[61][0]), std::atan(0.1), 2e-3);
  const fs::path file = fs::temp_directory_path() / "tdflutter_sharp_biconvex.dat";
  grid::write_section_file(file, sharp, "sharp biconvex");
  const auto read = grid::read_section_file(file);
  EXPECT_TRUE(read.sharp_leading_edge);
  EXPECT_TRUE(read.sharp_trailing_edge);
  EXPECT_EQ(read.leading_edge_radius, 0.0);
  grid::c_grid_options o;
  o.ni = 113;
  o.nj = 14;
  o.stagger_deg = 40.0;
  o.gap = 0.6;
  EXPECT_NO_THROW((void)grid::make_c_grid(sharp, o));  // make_c_grid throws on a folded cell
  EXPECT_NO_THROW((void)grid::make_c_grid(grid::section_of_file(fs::path(TDFLUTTER_SOURCE_DIR) / "cases/sections/mca_camber3_t4.dat"), o));
}

/// Reading `name` fails with "<file>:<line>: <what>".
void expect_refused(const std::string& name, int line, const std::string& what) {
  const fs::path file = sections / "bad" / name;
  try {
    (void)grid::read_section_file(file);
    ADD_FAILURE() << name << " was read";
  } catch (const invalid_input& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find(file.string() + ":" + std::to_string(line) + ": "), std::string::npos) << m;
    EXPECT_NE(m.find(what), std::string::npos) << m;
  }
}

TEST(section_file, refuses_bad_files_naming_the_line_and_the_fault) {
  expect_refused("empty.dat", 2, "no points");
  expect_refused("too_few.dat", 6, "too few points: 5");
  expect_refused("text_in_number.dat", 22, "'0.0abc' is not a number");
  expect_refused("nan.dat", 22, "'nan' is not a finite number");
  expect_refused("three_columns.dat", 22, "expected two numbers (x y), found 3");
  expect_refused("doubled.dat", 23, "doubled point");
  expect_refused("out_of_order.dat", 12, "x goes back along the upper surface");
  expect_refused("self_intersecting.dat", 25, "the contour crosses itself: the segment from line 60");
  expect_refused("not_closed.dat", 61, "not closed");
  expect_refused("lednicer_counts.dat", 2, "Lednicer counts 43 + 41 but 82 points follow");
  expect_refused("no_area.dat", 42, "no area");
  expect_refused("text_after_points.dat", 32, "text where a point");
}

}  // namespace
