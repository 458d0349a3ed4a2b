// Freestream preservation on distorted grids, fixed and moving/deforming, for every sweep and
// time scheme: the metric identities and the discrete GCL make a uniform flow exact.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <type_traits>
#include <utility>

#include <tdflutter/tdflutter.hpp>

namespace {

using namespace tdflutter;
using state = conserved<2>;

/// Interior nodes oscillate by up to 3 % of the box; the edges stay put.
struct deforming_box {
  Eigen::Vector2d operator()(double x0, double y0, double tau) const {
    const double bubble = std::sin(std::numbers::pi * x0 / 2.0) * std::sin(std::numbers::pi * y0);
    const double s = std::sin(2.0 * std::numbers::pi * tau) , c = std::cos(3.0 * std::numbers::pi * tau);
    return {x0 + 0.06 * bubble * s * std::cos(2.0 * x0), y0 + 0.03 * bubble * c * std::sin(3.0 * y0)};
  }
};

template <class Scheme, class Motion>
double freestream_error(Motion motion, int steps) {
  const ideal_gas gas{1.4};
  const state inflow = to_conserved(inlet_state(2.61, 28.0 * std::numbers::pi / 180.0, gas), gas);
  bc::bc_set conditions{bc::supersonic_inflow<state>(inflow, {{bc::side::i_min}}),
                        bc::supersonic_outflow({{bc::side::i_max}, {bc::side::j_min}, {bc::side::j_max}})};
  auto g = grid::smoothly_distorted(grid::rectangle(41, 31, 0.0, 2.0, 0.0, 1.0), 0.04, 9);
  adi::numerics numerics;
  numerics.subiterations = 2;
  euler_solver<flux::euler<2>, Scheme, decltype(conditions), Motion> solver(g, flux::euler<2>{gas}, conditions, numerics,
                                                                            motion);
  solver.initialize(inflow);
  double worst = 0.0;
  for (int n = 0; n < steps; ++n) {
    solver.advance(0.02);
    for (const auto& q : solver.state()) worst = std::max(worst, (q - inflow).cwiseAbs().maxCoeff());
  }
  return worst;
}

template <class T>
class freestream : public ::testing::Test {};
using schemes = ::testing::Types<adi::beam_warming<adi::block_tridiagonal, adi::euler_implicit>,
                                 adi::beam_warming<adi::block_tridiagonal, adi::bdf2>,
                                 adi::beam_warming<adi::diagonal_pentadiagonal, adi::euler_implicit>,
                                 adi::beam_warming<adi::diagonal_pentadiagonal, adi::bdf2, flux::matrix_dissipation>,
                                 adi::beam_warming<adi::block_tridiagonal, adi::euler_implicit, flux::scalar_dissipation>>;
TYPED_TEST_SUITE(freestream, schemes);

TYPED_TEST(freestream, is_preserved_on_a_fixed_distorted_grid) {
  EXPECT_LE(freestream_error<TypeParam>(motion::stationary{}, 200), 1e-12);
}

TYPED_TEST(freestream, is_preserved_on_a_moving_deforming_grid) {
  EXPECT_LE(freestream_error<TypeParam>(motion::prescribed{deforming_box{}}, 200), 1e-12);
}

// The solver's copy and moves are declared in the class and defaulted out of it (so that the
// precompiled solvers hold them); their noexcept must still be the policies'. A motion whose
// move may throw makes the solver's moves potentially throwing, and a vector of solvers then
// copies on growth instead of moving half-moved solvers.
struct motion_with_throwing_move : motion::stationary {
  motion_with_throwing_move() = default;
  motion_with_throwing_move(const motion_with_throwing_move&) = default;
  motion_with_throwing_move(motion_with_throwing_move&&) noexcept(false) {}
  motion_with_throwing_move& operator=(const motion_with_throwing_move&) = default;
  motion_with_throwing_move& operator=(motion_with_throwing_move&&) noexcept(false) { return *this; }
};
using plain_conditions = bc::bc_set<bc::supersonic_inflow<state>, bc::supersonic_outflow>;
static_assert(std::is_nothrow_move_constructible_v<euler_solver<flux::euler<2>, adi::beam_warming<>, plain_conditions>> &&
              std::is_nothrow_move_assignable_v<euler_solver<flux::euler<2>, adi::beam_warming<>, plain_conditions>>);
static_assert(!std::is_nothrow_move_constructible_v<
                  euler_solver<flux::euler<2>, adi::beam_warming<>, plain_conditions, motion_with_throwing_move>> &&
              std::is_copy_constructible_v<euler_solver<flux::euler<2>, adi::beam_warming<>, plain_conditions, motion_with_throwing_move>>);

/// A thin, strongly stretched annular sector (i clockwise, j outward, first spacing 1/40 of the
/// outer one) whose lines turn by up to 0.2 rad, the inner ones most: node velocities that are
/// not affine across a cell, as round a pitching blade's edge.
struct twisting_annulus {
  Eigen::Vector2d operator()(double x0, double y0, double tau) const {
    const double r = std::hypot(x0, y0), w = (2.0 - r) / 1.0;
    const double a = 0.2 * w * std::sin(2.0 * std::numbers::pi * tau);
    return {std::cos(a) * x0 - std::sin(a) * y0, std::sin(a) * x0 + std::cos(a) * y0};
  }
};
grid::curvilinear_grid annular_sector(int ni, int nj) {
  Eigen::ArrayXXd x(ni, nj), y(ni, nj);
  const double q = 1.25, span = (std::pow(q, nj - 1) - 1.0) / (q - 1.0);
  for (int j = 0; j < nj; ++j)
    for (int i = 0; i < ni; ++i) {
      const double r = 1.0 + (std::pow(q, j) - 1.0) / (q - 1.0) / span, theta = 1.2 - 1.0 * i / (ni - 1);
      x(i, j) = r * std::cos(theta);
      y(i, j) = r * std::sin(theta);
    }
  return {x, y};
}

/// Over one cycle of motion, the largest |V / control volume − 1| of the solver's GCL volumes
/// and, for comparison, the largest |V / (1/J) − 1|.
template <class Motion>
std::pair<double, double> gcl_drift(const grid::curvilinear_grid& g, Motion motion, double dtau, int steps) {
  const ideal_gas gas{1.4};
  const state inflow = to_conserved(inlet_state(2.0, 0.0, gas), gas);
  bc::bc_set conditions{bc::supersonic_inflow<state>(inflow, {{bc::side::i_min}}),
                        bc::supersonic_outflow({{bc::side::i_max}, {bc::side::j_min}, {bc::side::j_max}})};
  euler_solver<flux::euler<2>, adi::beam_warming<adi::block_tridiagonal, adi::bdf2>, decltype(conditions), Motion> solver(
      g, flux::euler<2>{gas}, conditions, {}, motion);
  solver.initialize(inflow);
  double to_control = 0.0, to_jacobian = 0.0;
  for (int n = 0; n < steps; ++n) {
    solver.advance(dtau);
    const Eigen::ArrayXXd control = solver.grid().control_volumes();
    for (int j = 1; j < g.nj() - 1; ++j)
      for (int i = 1; i < g.ni() - 1; ++i) {
        to_control = std::max(to_control, std::abs(solver.volume()(i, j) / control(i, j) - 1.0));
        to_jacobian = std::max(to_jacobian, std::abs(solver.volume()(i, j) / solver.grid().volume()(i, j) - 1.0));
      }
  }
  return {to_control, to_jacobian};
}

TEST(freestream, gcl_volumes_stay_the_areas_of_the_flux_quadrilaterals) {
  // The GCL carries each node's control volume (a quarter of its diagonal neighbours'
  // quadrilateral) with the time-discretization error only: with each face's speed the mean of
  // its end nodes (curvilinear_grid::update_time_metrics) there is no spatial defect to drift by.
  const auto [box, box_jacobian] = gcl_drift(grid::rectangle(41, 31, 0.0, 2.0, 0.0, 1.0),
                                             motion::prescribed<deforming_box>{deforming_box{}}, 0.01, 100);
  std::printf("deforming box: largest |V_gcl / V_control - 1| over one cycle %.3g (against 1/J %.3g)\n", box, box_jacobian);
  EXPECT_LE(box, 1e-4);  // measured 5e-5
  EXPECT_GT(box_jacobian, 0.0) << "the grid did move";
  const auto [sector, sector_jacobian] =
      gcl_drift(annular_sector(41, 21), motion::prescribed<twisting_annulus>{twisting_annulus{}}, 0.01, 100);
  std::printf("twisting stretched sector: %.3g (against 1/J %.3g)\n", sector, sector_jacobian);
  EXPECT_LE(sector, 2.5e-4);  // measured 1.2e-4; 1/J differs by 1.3 %
  // Halving the step divides the time error by ~4 (BDF2): the drift left is temporal.
  const double fine =
      gcl_drift(annular_sector(41, 21), motion::prescribed<twisting_annulus>{twisting_annulus{}}, 0.005, 200).first;
  std::printf("  with half the step: %.3g (ratio %.2f)\n", fine, sector / fine);
  EXPECT_GT(sector / fine, 3.0);
}

// A motion writes every node's position (mesh_motion): the solver hands it the buffer of an
// older time level. One that writes the interior only would leave the edges where they were two
// steps before; debug builds catch that (the check is a pass over the positions per step, so
// release builds, this suite's, leave it out and skip the test).
struct interior_only_motion {
  static constexpr bool moves = true;
  void attach(const grid::curvilinear_grid& g) { x0 = g.x(), y0 = g.y(); }
  void displace(grid::curvilinear_grid& g, double tau) const {
    for (int j = 1; j < g.nj() - 1; ++j)
      for (int i = 1; i < g.ni() - 1; ++i) g.x()(i, j) = x0(i, j) + 1e-3 * std::sin(tau), g.y()(i, j) = y0(i, j);
  }
  Eigen::ArrayXXd x0, y0;
};

TEST(euler_solver, a_motion_that_leaves_nodes_unwritten_is_refused_in_debug_builds) {
#ifdef NDEBUG
  GTEST_SKIP() << "checked in debug builds only (the debug preset; NDEBUG leaves the check out)";
#else
  const ideal_gas gas{1.4};
  const state inflow = to_conserved(inlet_state(2.0, 0.0, gas), gas);
  bc::bc_set conditions{bc::supersonic_inflow<state>(inflow, {{bc::side::i_min}}),
                        bc::supersonic_outflow({{bc::side::i_max}, {bc::side::j_min}, {bc::side::j_max}})};
  euler_solver<flux::euler<2>, adi::beam_warming<>, decltype(conditions), interior_only_motion> solver(
      grid::rectangle(21, 11, 0.0, 2.0, 0.0, 1.0), flux::euler<2>{gas}, conditions, {}, interior_only_motion{});
  solver.initialize(inflow);
  EXPECT_THROW(solver.advance(0.01), invalid_input);
#endif
}

// The block sweep assembles its blocks on vectors when the flux offers jacobian_entries, else
// line by line with jacobian(); both give the same Δq (to round-off), here on a flow with a
// pressure bump on a distorted grid.
struct euler_without_lane_jacobian : flux::euler<2> {
  using flux::euler<2>::euler;
  template <class... A>
  void jacobian_entries(A&&...) const = delete;
};
static_assert(adi::has_lane_jacobian<flux::euler<2>> && !adi::has_lane_jacobian<euler_without_lane_jacobian>);

template <class Flux, class Dissipation = flux::limited_dissipation, class Sweep = adi::block_tridiagonal>
structured_field<state> bump_after_steps(int steps, int ni = 41, int nj = 31) {
  const ideal_gas gas{1.4};
  const state inflow = to_conserved(inlet_state(2.61, 28.0 * std::numbers::pi / 180.0, gas), gas);
  bc::bc_set conditions{bc::supersonic_inflow<state>(inflow, {{bc::side::i_min}}),
                        bc::supersonic_outflow({{bc::side::i_max}, {bc::side::j_min}, {bc::side::j_max}})};
  auto g = grid::smoothly_distorted(grid::rectangle(ni, nj, 0.0, 2.0, 0.0, 1.0), 0.04, 9);
  euler_solver<Flux, adi::beam_warming<Sweep, adi::euler_implicit, Dissipation>, decltype(conditions),
               motion::stationary>
      solver(g, Flux{gas}, conditions, {}, motion::stationary{});
  solver.initialize_with([&](double x, double y) {
    const double bump = 0.2 * std::exp(-20.0 * ((x - 0.8) * (x - 0.8) + (y - 0.5) * (y - 0.5)));
    state q = inflow;
    q[3] *= 1.0 + bump;  // a pressure (energy) bump
    return q;
  });
  for (int n = 0; n < steps; ++n) solver.advance(0.02);
  return solver.state();
}

TEST(block_tridiagonal, vector_and_line_by_line_assembly_give_the_same_flow) {
  const auto lanes = bump_after_steps<flux::euler<2>>(20);
  const auto lines = bump_after_steps<euler_without_lane_jacobian>(20);
  double worst = 0.0, moved = 0.0;
  const state inflow = lanes(0, 0);
  for (int j = 0; j < lanes.nj(); ++j)
    for (int i = 0; i < lanes.ni(); ++i) {
      worst = std::max(worst, (lanes(i, j) - lines(i, j)).cwiseAbs().maxCoeff());
      moved = std::max(moved, (lanes(i, j) - inflow).cwiseAbs().maxCoeff());
    }
  std::printf("20 steps of a pressure bump: largest difference %.3g (flow moved by %.3g)\n", worst, moved);
  EXPECT_LE(worst, 1e-12);
  EXPECT_GT(moved, 1e-3);
}

// The solver evaluates the limited dissipation eight faces at a time (apply_lanes); a policy with
// only the one-face apply takes the face-by-face loop. Both give the same flow (to round-off).
struct limited_one_face_at_a_time {
  template <class Flux>
  static auto apply(const Flux& f, const flux::dissipation_coefficients& c, const flux::face_stencil<Flux>& s) {
    return flux::limited_dissipation::apply(f, c, s);
  }
};
static_assert(!flux::has_lane_dissipation<limited_one_face_at_a_time, flux::euler<2>>);

/// The largest difference of two flows, and how far the first moved from its inflow.
std::pair<double, double> difference(const structured_field<state>& a, const structured_field<state>& b) {
  double worst = 0.0, moved = 0.0;
  for (int j = 0; j < a.nj(); ++j)
    for (int i = 0; i < a.ni(); ++i) {
      worst = std::max(worst, (a(i, j) - b(i, j)).cwiseAbs().maxCoeff());
      moved = std::max(moved, (a(i, j) - a(0, 0)).cwiseAbs().maxCoeff());
    }
  return {worst, moved};
}

TEST(euler_solver, dissipation_on_lanes_and_face_by_face_give_the_same_flow) {
  // Sizes with full groups, partial groups and lines shorter than one group of eight.
  for (const auto& [ni, nj] : {std::pair{41, 31}, std::pair{18, 10}, std::pair{5, 4}, std::pair{9, 17}}) {
    const auto [worst, moved] = difference(bump_after_steps<flux::euler<2>>(20, ni, nj),
                                           bump_after_steps<flux::euler<2>, limited_one_face_at_a_time>(20, ni, nj));
    std::printf("%d x %d, 20 steps of a pressure bump: largest difference %.3g (flow moved by %.3g)\n", ni, nj, worst, moved);
    EXPECT_LE(worst, 1e-12) << ni << " x " << nj;
    EXPECT_GT(moved, 1e-3) << ni << " x " << nj;
  }
}

// The diagonal sweep solves eight lines side by side and transforms eight nodes at once when the
// flux builds its characteristic frame on packs; without that it goes one line at a time.
struct euler_without_lane_frame : flux::euler<2> {
  using flux::euler<2>::euler;
  using flux::euler<2>::characteristics_of;
  template <class T>
    requires(!std::is_floating_point_v<T>)
  auto characteristics_of(const T*, const T*, T) const = delete;
};
static_assert(flux::has_lane_characteristics<flux::euler<2>> && !flux::has_lane_characteristics<euler_without_lane_frame>);

TEST(diagonal_pentadiagonal, lanes_and_one_line_at_a_time_give_the_same_flow) {
  for (const auto& [ni, nj] : {std::pair{41, 31}, std::pair{18, 10}, std::pair{5, 4}}) {
    const auto [worst, moved] =
        difference(bump_after_steps<flux::euler<2>, flux::limited_dissipation, adi::diagonal_pentadiagonal>(20, ni, nj),
                   bump_after_steps<euler_without_lane_frame, flux::limited_dissipation, adi::diagonal_pentadiagonal>(20, ni, nj));
    std::printf("%d x %d, diagonal sweep, 20 steps of a pressure bump: largest difference %.3g (flow moved by %.3g)\n", ni, nj,
                worst, moved);
    EXPECT_LE(worst, 1e-12) << ni << " x " << nj;
    EXPECT_GT(moved, 1e-3) << ni << " x " << nj;
  }
}

// Both sweeps add Δq to q as their η sweep stores it (solve_and_update, adi/state_update.hpp);
// the same sweep without that member solves into rhs and the solver updates q in a pass of its
// own. The flows are equal bit for bit, at sizes with full and partial packs of lines.
template <class Sweep>
struct update_apart {
  template <class Flux>
  struct solver : Sweep::template solver<Flux> {
    template <class... A>
    void solve_and_update(A&&...) = delete;
  };
};

template <class Sweep>
void expect_update_in_the_sweep_changes_nothing(const char* name) {
  for (const auto& [ni, nj] : {std::pair{41, 31}, std::pair{18, 10}, std::pair{5, 4}, std::pair{9, 17}}) {
    const auto [worst, moved] = difference(bump_after_steps<flux::euler<2>, flux::limited_dissipation, Sweep>(20, ni, nj),
                                           bump_after_steps<flux::euler<2>, flux::limited_dissipation, update_apart<Sweep>>(20, ni, nj));
    std::printf("%d x %d, %s sweep, 20 steps of a pressure bump: largest difference %.3g (flow moved by %.3g)\n", ni, nj, name,
                worst, moved);
    EXPECT_EQ(worst, 0.0) << name << ", " << ni << " x " << nj;
    EXPECT_GT(moved, 1e-3) << name << ", " << ni << " x " << nj;
  }
}

TEST(sweeps, the_update_as_the_eta_sweep_stores_gives_the_same_flow_bit_for_bit) {
  expect_update_in_the_sweep_changes_nothing<adi::block_tridiagonal>("block");
  expect_update_in_the_sweep_changes_nothing<adi::diagonal_pentadiagonal>("diagonal");
}

}  // namespace
