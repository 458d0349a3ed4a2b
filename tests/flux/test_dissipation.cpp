// Dissipation policies: zero for uniform states, first-order upwind limit at a jump, switch.
#include <gtest/gtest.h>

#include <tdflutter/flux/dissipation.hpp>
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
  flux::face<2> face{Eigen::Vector2d(0.3, -0.1), 0.05};
  const flux::dissipation_coefficients c;
  const flux::face_stencil<flux::euler<2>> s{q, q, q, q, face, face, f.spectral_radius(q, face), 0.1, 0.02};
  EXPECT_EQ(TypeParam::apply(f, c, s).flux.cwiseAbs().maxCoeff(), 0.0);
}

TEST(dissipation, limited_form_is_roe_first_order_at_an_extremum_and_zero_on_a_line) {
  const flux::euler<2> f{ideal_gas{1.4}};
  const state q0 = to_conserved(inlet_state(2.0, 0.0, f.gas), f.gas);
  const flux::face<2> face{Eigen::Vector2d(1.0, 0.0), 0.0};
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

TEST(dissipation, pressure_switch_is_small_in_smooth_flow_and_large_at_a_jump) {
  const flux::dissipation_coefficients c;
  const double h = 0.01;
  const double smooth = c.pressure_sensor(1.0 - h + 0.5 * h * h, 1.0, 1.0 + h + 0.5 * h * h);
  EXPECT_LT(smooth, 2.0 * h * h);
  EXPECT_GT(c.pressure_sensor(0.7, 0.7, 1.4), 0.15);
  EXPECT_EQ(c.pressure_sensor(1.0, 1.0, 1.0), 0.0);
}

}  // namespace
