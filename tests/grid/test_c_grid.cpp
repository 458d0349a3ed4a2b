// Cascade C-grids: topology (wake cut, periodic lines, inlet, exit), positivity and quality of
// the paper's three default grids, and the grid files.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>

#include <tdflutter/grid/c_grid.hpp>
#include <tdflutter/grid/quality.hpp>
#include <tdflutter/io/grid_files.hpp>

namespace {

using namespace tdflutter;
using grid::airfoil_section;

struct paper_grid {
  const char* name;
  airfoil_section section;
  grid::c_grid_options options;
};

std::vector<paper_grid> paper_grids() {
  grid::c_grid_options flat, rotor, stator;
  stator.ni = 225;
  stator.gap = 0.295;
  stator.stagger_deg = 11.7;
  return {{"flat plate", airfoil_section::flat_plate(0.005), flat},
          {"SSTF rotor (representative)", airfoil_section::biconvex(0.05, 0.0, 0.002, 0.001), rotor},
          {"SSTF stator (representative)", airfoil_section::biconvex(0.05, 0.0, 0.002, 0.001), stator}};
}

TEST(c_grid, paper_grids_have_positive_jacobians_and_report_their_quality) {
  for (const auto& p : paper_grids()) {
    const auto c = grid::make_c_grid(p.section, p.options);  // throws on a non-positive Jacobian
    const auto q = grid::quality(c.grid, c.layout.trailing_edge_lower, c.layout.trailing_edge_upper);
    std::printf("%-30s %d x %d: 1/J in [%.3g, %.3g], wall skew <= %.1f deg, stretching <= %.2f\n", p.name,
                c.grid.ni(), c.grid.nj(), q.min_volume, q.max_volume, q.max_wall_skew_deg, q.max_stretching);
    EXPECT_GT(q.min_volume, 0.0);
    EXPECT_EQ(c.grid.ni(), p.options.ni);
    EXPECT_EQ(c.grid.nj(), p.options.nj);
  }
}

TEST(c_grid, wake_cut_periodic_lines_inlet_and_exit_are_where_they_belong) {
  for (const auto& p : paper_grids()) {
    const auto c = grid::make_c_grid(p.section, p.options);
    const auto& g = c.grid;
    const auto& l = c.layout;
    const int top = g.nj() - 1;
    for (int i = 0; i < l.wake_points; ++i) {  // the two sides of the wake cut coincide exactly
      EXPECT_EQ(g.x()(i, 0), g.x()(l.mirror(i), 0));
      EXPECT_EQ(g.y()(i, 0), g.y()(l.mirror(i), 0));
    }
    for (int i = 0; i < l.inlet_first; ++i) {  // upper periodic line = lower one moved by g
      EXPECT_EQ(g.x()(l.mirror(i), top), g.x()(i, top)) << p.name << ", i = " << i;
      EXPECT_NEAR(g.y()(l.mirror(i), top) - g.y()(i, top), p.options.gap, 1e-15) << p.name << ", i = " << i;
    }
    for (int i = l.inlet_first + 1; i < l.inlet_last; ++i) EXPECT_NEAR(g.x()(i, top), -p.options.inlet_distance, 1e-12);
    const double x_exit = g.x()(0, 0);
    for (int j = 0; j <= top; ++j) {
      EXPECT_NEAR(g.x()(0, j), x_exit, 1e-12);
      EXPECT_NEAR(g.x()(g.ni() - 1, j), x_exit, 1e-12);
    }
    EXPECT_NEAR(x_exit, std::cos(p.options.stagger_deg * std::numbers::pi / 180.0) + p.options.exit_distance, 1e-3);
  }
}

TEST(c_grid, bad_options_are_rejected_with_the_parameter_named) {
  grid::c_grid_options o;
  o.gap = 0.0;
  try {
    (void)grid::make_c_grid(airfoil_section::flat_plate(0.005), o);
    FAIL();
  } catch (const invalid_input& e) {
    EXPECT_NE(std::string(e.what()).find("gap"), std::string::npos) << e.what();
  }
  o = {};
  o.ni = 20;
  EXPECT_THROW((void)grid::make_c_grid(airfoil_section::flat_plate(0.005), o), invalid_input);
  o = {};
  o.wake_points = 50;  // 199 − 100 = 99 surface nodes: fine; 49 gives 101; 48 gives an odd 103
  EXPECT_NO_THROW((void)grid::make_c_grid(airfoil_section::flat_plate(0.005), o));
  o.ni = 200;  // an even number of surface nodes has no leading-edge node
  EXPECT_THROW((void)grid::make_c_grid(airfoil_section::flat_plate(0.005), o), invalid_input);
}

TEST(grid_files, plot3d_round_trip_and_vts_are_written) {
  const auto c = grid::make_c_grid(airfoil_section::flat_plate(0.005), {});
  const auto dir = std::filesystem::temp_directory_path() / "tdflutter_grid_files";
  std::filesystem::create_directories(dir);
  io::write_plot3d(dir / "grid.x", c.grid);
  const auto back = io::read_plot3d(dir / "grid.x");
  EXPECT_EQ((back.x() - c.grid.x()).abs().maxCoeff(), 0.0);
  EXPECT_EQ((back.y() - c.grid.y()).abs().maxCoeff(), 0.0);
  io::write_vts(dir / "grid.vts", c.grid, {{"volume", [&](int i, int j) { return c.grid.volume()(i, j); }}});
  EXPECT_GT(std::filesystem::file_size(dir / "grid.vts"), 100000u);
  EXPECT_THROW(io::write_plot3d(dir / "no" / "such" / "dir.x", c.grid), invalid_input);
  EXPECT_THROW((void)io::read_plot3d(dir / "missing.x"), invalid_input);
}

}  // namespace
