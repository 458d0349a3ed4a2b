// Elliptic (Poisson) smoothing of the cascade C-grids: what it keeps fixed, what it improves,
// and the clear error when it cannot.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include <tdflutter/cascade/paper_cases.hpp>
#include <tdflutter/grid/c_grid.hpp>
#include <tdflutter/grid/quality.hpp>

namespace {

using namespace tdflutter;

// The algebraic grid (grid.smoothing = "algebraic"), the elliptic grid, and the nodes the
// smoother started from (the algebraic grid with normal legs in the fan).
struct pair_of_grids {
  grid::cascade_c_grid algebraic, elliptic;
  grid::c_grid_nodes start;
  grid::elliptic_report report;
};

pair_of_grids both(const cascade::cascade_case& c) {
  auto options = c.grid;
  options.elliptic = false;
  pair_of_grids p{grid::make_c_grid(c.section, options), {}, {}, {}};
  options.elliptic = true;
  p.start = grid::algebraic_c_grid_nodes(c.section, options, true);
  auto x = p.start.x, y = p.start.y;
  p.report = grid::smooth_elliptic_nodes(x, y, p.start.layout, options.elliptic_settings);
  p.elliptic = {grid::smoothed_grid(x, y), p.start.layout};
  return p;
}

const std::vector<cascade::cascade_case>& paper_cases() {
  static const std::vector<cascade::cascade_case> cases{cascade::flat_plate_case(), cascade::sstf_rotor_case(),
                                                        cascade::sstf_stator_case()};
  return cases;
}

// both(c) of paper_cases()[n], made once for the two tests that look at them.
const pair_of_grids& paper_pair(std::size_t n) {
  static const std::vector<pair_of_grids> pairs = [] {
    std::vector<pair_of_grids> v;
    for (const auto& c : paper_cases()) v.push_back(both(c));
    return v;
  }();
  return pairs[n];
}

TEST(elliptic_smoothing, keeps_the_airfoil_the_outer_line_the_fan_and_the_wake_cut_pairing) {
  for (std::size_t n = 0; n < paper_cases().size(); ++n) {
    const auto& c = paper_cases()[n];
    const auto& p = paper_pair(n);
    const auto& a = p.algebraic.grid;
    const auto& e = p.elliptic.grid;
    const auto& l = p.elliptic.layout;
    const int top = l.nj - 1;
    EXPECT_TRUE(p.report.converged) << c.name << ": " << p.report.iterations << " sweeps, last change " << p.report.last_change;
    for (int i = l.trailing_edge_lower; i <= l.trailing_edge_upper; ++i) {
      EXPECT_EQ(e.x()(i, 0), a.x()(i, 0));
      EXPECT_EQ(e.y()(i, 0), a.y()(i, 0));
    }
    for (int i = 0; i < l.ni; ++i) {  // the whole outer line, so stacked grids still meet exactly
      EXPECT_EQ(e.x()(i, top), a.x()(i, top));
      EXPECT_EQ(e.y()(i, top), a.y()(i, top));
    }
    for (int j = 0; j <= top; ++j) {  // exit columns
      EXPECT_EQ(e.x()(0, j), a.x()(0, j));
      EXPECT_EQ(e.y()(l.ni - 1, j), a.y()(l.ni - 1, j));
    }
    const int free_layers = static_cast<int>(std::lround(c.grid.elliptic_settings.fan_free_fraction * top));
    EXPECT_GE(free_layers, 4);
    double fan_moved = 0.0;
    for (int i = l.fan_first; i <= l.fan_last; ++i)  // the fan: held outside its free layers
      for (int j = 0; j <= top; ++j) {
        if (j >= free_layers) EXPECT_EQ(e.x()(i, j), p.start.x(i, j));
        else fan_moved = std::max(fan_moved, std::abs(e.x()(i, j) - p.start.x(i, j)));
      }
    EXPECT_GT(fan_moved, 1e-4) << c.name << ": the fan's layers next to the wall are solved";
    double wake_moved = 0.0;
    for (int i = 0; i < l.wake_points; ++i) {  // the wake cut moves, both sides together
      EXPECT_EQ(e.x()(i, 0), e.x()(l.mirror(i), 0));
      EXPECT_EQ(e.y()(i, 0), e.y()(l.mirror(i), 0));
      wake_moved = std::max(wake_moved, std::abs(e.y()(i, 0) - a.y()(i, 0)));
    }
    EXPECT_GT(wake_moved, 1e-4) << c.name << ": the wake cut is solved, not held";
  }
}

TEST(elliptic_smoothing, makes_the_grid_near_orthogonal_at_the_whole_airfoil_with_the_same_first_spacing) {
  for (std::size_t n = 0; n < paper_cases().size(); ++n) {
    const auto& c = paper_cases()[n];
    const auto& p = paper_pair(n);
    const auto& l = p.elliptic.layout;
    const auto quality_before = grid::quality(p.algebraic), quality_after = grid::quality(p.elliptic);
    const double before = quality_before.aft_wall_skew_deg, after = quality_after.aft_wall_skew_deg;
    const auto& qa = quality_before.overall;
    const auto& qe = quality_after.overall;
    // First spacing of the starting nodes, kept by the wall terms; the trailing-edge nodes, where the wall meets the
    // (free) wake cut at a corner of the C, apart.
    double spacing_change = 0.0, edge_spacing_change = 0.0;
    for (int i = l.trailing_edge_lower; i <= l.trailing_edge_upper; ++i) {
      const auto first = [&](const Eigen::ArrayXXd& x, const Eigen::ArrayXXd& y) {
        return std::hypot(x(i, 1) - x(i, 0), y(i, 1) - y(i, 0));
      };
      const double change =
          std::abs(first(p.elliptic.grid.x(), p.elliptic.grid.y()) / first(p.start.x, p.start.y) - 1.0);
      auto& worst = i == l.trailing_edge_lower || i == l.trailing_edge_upper ? edge_spacing_change : spacing_change;
      worst = std::max(worst, change);
    }
    std::printf("%-38s %d sweeps: wall skew aft of the fan %.1f -> %.2f deg, in the fan %.1f -> %.2f deg; "
                "first spacing within %.2f %% (trailing edges %.1f %%); 1/J min %.3g -> %.3g; stretching %.2f -> %.2f\n",
                c.name.c_str(), p.report.iterations, before, after, quality_before.fan_wall_skew_deg,
                quality_after.fan_wall_skew_deg, 100 * spacing_change, 100 * edge_spacing_change, qa.min_volume,
                qe.min_volume, qa.max_stretching, qe.max_stretching);
    EXPECT_GT(before, 17.0);
    EXPECT_LT(after, 0.5);
    EXPECT_LT(quality_after.fan_wall_skew_deg, 0.5);
    EXPECT_LT(spacing_change, 0.01);
    EXPECT_LT(edge_spacing_change, 0.25);
    EXPECT_GT(qe.min_volume, 0.0);
  }
}

// With twice the ξ-nodes the trailing-edge cap carries nodes whose vertical projection lies
// beyond the tip (the algebraic grid used to fold there) and the cap is small against the first
// spacing: the grid is valid, near-orthogonal away from the tips, and the tips' corner of the C
// is reported as what it is.
TEST(elliptic_smoothing, twice_the_xi_nodes_give_a_valid_grid_orthogonal_away_from_the_trailing_edge_corner) {
  for (const auto& c : paper_cases()) {
    auto options = c.grid;
    options.ni = 2 * (options.ni - 1) + 1;
    const auto g = grid::make_c_grid(c.section, options);
    const auto& l = g.layout;
    const auto tips = 3;  // the tip and two cap nodes on each side
    const double body = grid::quality(g.grid, l.trailing_edge_lower + tips, l.trailing_edge_upper - tips).max_wall_skew_deg;
    const auto q = grid::quality(g);
    std::printf("%-38s %d x %d: 1/J min %.3g, wall skew <= %.2f deg away from the tips, %.1f deg at them, fan %.2f deg, "
                "stretching %.1f\n", c.name.c_str(), l.ni, l.nj, q.overall.min_volume, body, q.aft_wall_skew_deg,
                q.fan_wall_skew_deg, q.overall.max_stretching);
    EXPECT_GT(q.overall.min_volume, 0.0);
    EXPECT_LT(body, 0.5);
    EXPECT_LT(q.fan_wall_skew_deg, 0.5);
  }
}

// On the flat plate at 199 × 43 (the grid study's η-refinement) the default 0.3 of the fan's
// layers folds the cells where the fan meets the aft grid; make_c_grid retries with 0.4.
// Refinement that just works: the flat plate at 4× ξ (797 × 22) folded at the trailing-edge
// cap before the tip spacing was bounded (airfoil.hpp, surface_points). The rest of the grid
// matrix (4× ξ, 4× η, 3× both, all three cases) builds too and runs forced pitching at 2° (README,
// measured by hand: 40 s of grid generation is too long for every ctest run).
TEST(elliptic_smoothing, four_times_the_xi_nodes_do_not_fold_the_flat_plates_trailing_edge_cap) {
  auto options = cascade::flat_plate_case().grid;
  options.ni = 4 * (options.ni - 1) + 1;
  const auto g = grid::make_c_grid(cascade::flat_plate_case().section, options);
  EXPECT_GT(grid::quality(g).overall.min_volume, 0.0);
}

TEST(elliptic_smoothing, a_fold_of_the_fan_layers_is_retried_with_another_layer_count) {
  auto options = cascade::flat_plate_case().grid;
  options.nj = 43;
  options.wall_spacing = 0.0;  // scaled with nj: 0.84/42 = 0.02
  grid::elliptic_report report;
  const auto g = grid::make_c_grid(cascade::flat_plate_case().section, options, &report);
  const auto q = grid::quality(g);
  std::printf("flat plate 199 x 43: fan layers solved %d of 42, %d sweeps, fan skew %.2f deg, aft %.2f deg\n",
              report.fan_free_layers, report.iterations, q.fan_wall_skew_deg, q.aft_wall_skew_deg);
  EXPECT_EQ(report.fan_free_layers, 17);
  EXPECT_TRUE(report.converged);
  EXPECT_GT(q.overall.min_volume, 0.0);
  EXPECT_LT(q.fan_wall_skew_deg, 0.5);
  EXPECT_LT(q.aft_wall_skew_deg, 0.5);
}

TEST(elliptic_smoothing, a_grid_it_cannot_smooth_is_refused_with_the_node_and_what_to_change) {
  auto options = cascade::flat_plate_case().grid;
  options.elliptic_settings.hold_fan = false;  // the fan's lines cannot leave the nose normally
  try {
    (void)grid::make_c_grid(cascade::flat_plate_case().section, options);
    FAIL() << "freeing the fan should fold the grid next to the leading edge";
  } catch (const invalid_input& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("elliptic smoothing folded"), std::string::npos) << m;
    EXPECT_NE(m.find("(i, j)"), std::string::npos) << m;
    EXPECT_NE(m.find("grid.smoothing"), std::string::npos) << m;
  }
  options.elliptic_settings.relaxation = 2.5;
  EXPECT_THROW((void)grid::make_c_grid(cascade::flat_plate_case().section, options), invalid_input);
}

}  // namespace
