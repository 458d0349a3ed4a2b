// Dissipation policies: zero for uniform states, first-order upwind limit at a jump, switch.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <random>
#include <vector>

#include <tdflutter/flux/dissipation.hpp>
#include <tdflutter/core/lanes.hpp>
#include <tdflutter/flux/euler.hpp>

namespace {

using namespace tdflutter;
using state = flux::euler<2>::state_type;

template <class T>
class dissipation : public ::testing::Test {};
using policies = ::testing::Types<flux::scalar_dissipation, flux::matrix_dissipation, flux::limited_dissipation>;
TYPED_TEST_SUITE(dissipation, policies);

TYPED_TEST(dissipation, vanishes_for_a_uniform_state) {
  const flux::euler<2> f{ideal_gas{1.4}};
  const state q = to_conserved(inlet_state(2.61, 0.4, f.gas), f.gas);
  tdflutter::face<2> face{Eigen::Vector2d(0.3, -0.1), 0.05};
  const flux::dissipation_coefficients c;
  const flux::face_stencil<flux::euler<2>> s{q, q, q, q, face, face, f.spectral_radius(q, face), 0.1, 0.02};
  EXPECT_EQ(TypeParam::apply(f, c, s).flux.cwiseAbs().maxCoeff(), 0.0);
}

/// flux::euler<2> without its closed-form characteristic_frame: the dissipation policies fall
/// back to the eigenvector matrices.
struct euler_matrices_only {
  static constexpr int dim = 2, nvars = 4;
  using state_type = flux::euler<2>::state_type;
  using face_type = flux::euler<2>::face_type;
  using matrix_type = flux::euler<2>::matrix_type;
  flux::euler<2> f;
  [[nodiscard]] state_type eigenvalues(const state_type& q, const face_type& k) const { return f.eigenvalues(q, k); }
  [[nodiscard]] matrix_type left_eigenvectors(const state_type& q, const face_type& k) const { return f.left_eigenvectors(q, k); }
  [[nodiscard]] matrix_type right_eigenvectors(const state_type& q, const face_type& k) const { return f.right_eigenvectors(q, k); }
};

TYPED_TEST(dissipation, closed_form_frame_gives_the_matrix_result) {
  static_assert(!flux::has_characteristic_frame<euler_matrices_only>);
  const flux::euler<2> f{ideal_gas{1.4}};
  const euler_matrices_only matrices{f};
  const flux::dissipation_coefficients c;
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  double worst = 0.0;
  for (int n = 0; n < 100; ++n) {
    const state base = to_conserved(inlet_state(1.2 + std::abs(u(rng)), 0.5 * u(rng), f.gas), f.gas);
    std::array<state, 4> q;
    for (auto& qk : q) qk = base + 0.05 * state(u(rng), u(rng), u(rng), u(rng));
    const tdflutter::face<2> face0{Eigen::Vector2d(u(rng), u(rng)), 0.1 * u(rng)}, face1{Eigen::Vector2d(u(rng), u(rng)), 0.1 * u(rng)};
    const double lambda_bar = 0.5 * (f.spectral_radius(q[1], face0) + f.spectral_radius(q[2], face1));
    const flux::face_stencil<flux::euler<2>> s{q[0], q[1], q[2], q[3], face0, face1, lambda_bar, 0.2, 0.01};
    const flux::face_stencil<euler_matrices_only> m{q[0], q[1], q[2], q[3], face0, face1, lambda_bar, 0.2, 0.01};
    const auto fast = TypeParam::apply(f, c, s), slow = TypeParam::apply(matrices, c, m);
    worst = std::max(worst, (fast.flux - slow.flux).norm() / std::max(slow.flux.norm(), 1e-300));
    EXPECT_EQ(fast.implicit_second, slow.implicit_second);
    EXPECT_EQ(fast.implicit_fourth, slow.implicit_fourth);
  }
  EXPECT_LE(worst, 1e-12) << "relative difference of the face dissipation, closed form vs matrices";
}

TEST(dissipation, limited_form_is_roe_first_order_at_an_extremum_and_zero_on_a_line) {
  const flux::euler<2> f{ideal_gas{1.4}};
  const state q0 = to_conserved(inlet_state(2.0, 0.0, f.gas), f.gas);
  const tdflutter::face<2> face{Eigen::Vector2d(1.0, 0.0), 0.0};
  flux::dissipation_coefficients c;
  c.convective_floor = c.acoustic_floor = 0.0;
  const state dq = state(0.01, 0.02, -0.01, 0.03);
  // Linear data: q_k = q0 + k dq → the three differences are equal → no dissipation.
  const state qm = q0 - dq, q1 = q0 + dq, q2 = q0 + 2.0 * dq;
  const flux::face_stencil<flux::euler<2>> linear{qm, q0, q1, q2, face, face, 1.0, 0.0, 0.0};
  EXPECT_LE(flux::limited_dissipation::apply(f, c, linear).flux.norm(), 1e-15);
  // An extremum at i+1: the outer differences have opposite signs, the limiter vanishes and the
  // face flux is Roe's first-order ½|A|Δq exactly.
  const state peak_2 = q1 - dq;
  const flux::face_stencil<flux::euler<2>> zigzag{qm, q0, q1, peak_2, face, face, 1.0, 0.0, 0.0};
  const state mean = 0.5 * (q0 + q1);
  const state roe = f.right_eigenvectors(mean, face) *
                    (0.5 * f.eigenvalues(mean, face).cwiseAbs()).cwiseProduct(f.left_eigenvectors(mean, face) * dq);
  EXPECT_LE((flux::limited_dissipation::apply(f, c, zigzag).flux - roe).norm(), 1e-14);
}

// W faces side by side (one per lane) give, lane by lane, what one face at a time gives: the same
// code on packs, so equal to round-off (the compiler may fuse multiply-adds differently).
template <int W>
void expect_lanes_match_face_by_face(unsigned seed) {
  const flux::euler<2> f{ideal_gas{1.4}};
  const flux::dissipation_coefficients c;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  flux::lane_face_stencil<2, W> lanes;
  std::array<state, W> expected;
  for (int w = 0; w < W; ++w) {
    const state base = to_conserved(inlet_state(1.2 + std::abs(u(rng)), 0.5 * u(rng), f.gas), f.gas);
    std::array<state, 4> q;
    for (auto& qk : q) qk = base + 0.05 * state(u(rng), u(rng), u(rng), u(rng));
    if (w == 1) q[3] = q[2] - (q[2] - q[1]);  // an extremum: the limiter switches to first order
    const tdflutter::face<2> face0{Eigen::Vector2d(u(rng), u(rng)), 0.1 * u(rng)}, face1{Eigen::Vector2d(u(rng), u(rng)), 0.1 * u(rng)};
    const double lambda_bar = 0.5 * (f.spectral_radius(q[1], face0) + f.spectral_radius(q[2], face1));
    const flux::face_stencil<flux::euler<2>> s{q[0], q[1], q[2], q[3], face0, face1, lambda_bar, 0.0, 0.0};
    expected[w] = flux::limited_dissipation::apply(f, c, s).flux;
    for (int a = 0; a < 4; ++a) {
      lanes.q_m[a][w] = q[0][a], lanes.q_0[a][w] = q[1][a], lanes.q_1[a][w] = q[2][a], lanes.q_2[a][w] = q[3][a];
    }
    for (int d = 0; d < 2; ++d) lanes.normal_0[d][w] = face0.normal[d], lanes.normal_1[d][w] = face1.normal[d];
    lanes.speed_0[w] = face0.speed, lanes.speed_1[w] = face1.speed, lanes.lambda_bar[w] = lambda_bar;
  }
  const auto r = flux::limited_dissipation::apply_lanes(f, c, lanes);
  for (int w = 0; w < W; ++w) {
    EXPECT_DOUBLE_EQ(r.implicit_second[w], 0.5 * lanes.lambda_bar[w]);
    EXPECT_EQ(r.implicit_fourth[w], 0.0);
    for (int a = 0; a < 4; ++a)
      EXPECT_NEAR(r.flux[a][w], expected[w][a], 1e-14 * (1.0 + expected[w].norm())) << "W = " << W << ", lane " << w;
  }
}

TEST(dissipation, limited_form_on_lanes_matches_one_face_at_a_time) {
  static_assert(flux::has_lane_dissipation<flux::limited_dissipation, flux::euler<2>>);
  static_assert(!flux::has_lane_dissipation<flux::scalar_dissipation, flux::euler<2>>);
  expect_lanes_match_face_by_face<8>(5u);
  expect_lanes_match_face_by_face<4>(6u);
  expect_lanes_match_face_by_face<1>(7u);
}

TEST(lanes, square_root_absolute_value_and_maximum_match_the_scalar_functions) {
  lanes_t<8> a, b;
  for (int w = 0; w < 8; ++w) a[w] = 0.37 * (w + 1), b[w] = w % 2 ? -1.3 * w : 0.9 * w;
  const auto r = lanes::sqrt(a), m = lanes::max(a, b), n = lanes::abs(b);
  for (int w = 0; w < 8; ++w) {
    EXPECT_EQ(r[w], std::sqrt(a[w]));
    EXPECT_EQ(m[w], std::max(a[w], b[w]));
    EXPECT_EQ(n[w], std::abs(b[w]));
  }
  lanes_t<2> c = {4.0, 9.0};
  EXPECT_EQ(lanes::sqrt(c)[1], 3.0);
  EXPECT_EQ(lanes::sqrt(2.0), std::sqrt(2.0));
}

// Records (states) to packs and back: the permutes of the 8 × 4 case and the generic copy give
// out[a][w] = record w's component a, consecutive or strided, whole groups or the first few.
template <int W, int N>
void expect_records_transpose(std::ptrdiff_t stride, int count) {
  std::vector<double> records(static_cast<std::size_t>(N * stride * W + N));
  for (std::size_t k = 0; k < records.size(); ++k) records[k] = 0.5 + static_cast<double>(k);
  lanes_t<W> packs[N];
  lanes::load_records_strided<W, N>(records.data(), stride, count, packs);
  for (int w = 0; w < W; ++w)
    for (int a = 0; a < N; ++a)
      ASSERT_EQ(packs[a][w], records[static_cast<std::size_t>(N * stride * std::min(w, count - 1) + a)])
          << "W = " << W << ", N = " << N << ", stride " << stride << ", lane " << w;
  for (auto& p : packs) p = -p;
  std::vector<double> back = records;
  lanes::store_records_strided<W, N>(back.data(), stride, packs, count);
  for (std::size_t k = 0; k < back.size(); ++k) {
    const std::ptrdiff_t record = static_cast<std::ptrdiff_t>(k) / N;
    const bool written = record % stride == 0 && record / stride < count;
    ASSERT_EQ(back[k], written ? -records[k] : records[k]) << "W = " << W << ", stride " << stride << ", entry " << k;
  }
}

TEST(lanes, records_load_and_store_transposed) {
  for (const int count : {8, 5, 1}) {
    expect_records_transpose<8, 4>(1, count);
    expect_records_transpose<8, 4>(7, count);
    expect_records_transpose<8, 3>(1, count);
    expect_records_transpose<8, 3>(5, count);
  }
  expect_records_transpose<4, 4>(1, 4);
  expect_records_transpose<4, 4>(3, 2);
}

// Eight columns of eight rows s apart, transposed in registers: column k, lane w is row w's entry
// k; rows from count on repeat the last row (a pack of fewer lines than lanes).
TEST(lanes, columns_load_transposed) {
  constexpr std::ptrdiff_t s = 13;
  std::vector<double> rows(8 * s);
  for (std::size_t k = 0; k < rows.size(); ++k) rows[k] = 1.0 + 0.5 * static_cast<double>(k);
  for (const int count : {8, 5, 1}) {
    lanes_t<8> out[8];
    lanes::load_columns<8>(rows.data() + 2, s, count, out);
    for (int k = 0; k < 8; ++k)
      for (int w = 0; w < 8; ++w)
        EXPECT_EQ(out[k][w], rows[2 + s * std::min(w, count - 1) + k]) << "count " << count << " column " << k << " lane " << w;
  }
}

TEST(dissipation, pressure_switch_is_small_in_smooth_flow_and_large_at_a_jump) {
  const flux::dissipation_coefficients c;
  const double h = 0.01;
  const double smooth = c.pressure_sensor(1.0 - h + 0.5 * h * h, 1.0, 1.0 + h + 0.5 * h * h);
  EXPECT_LT(smooth, 2.0 * h * h);
  EXPECT_GT(c.pressure_sensor(0.7, 0.7, 1.4), 0.15);
  EXPECT_EQ(c.pressure_sensor(1.0, 1.0, 1.0), 0.0);
}

}  // namespace
