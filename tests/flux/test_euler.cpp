// flux::euler<Dim>: analytic Jacobian, eigen-system, homogeneity and reduction 3-D → 2-D.
#include <gtest/gtest.h>

#include <random>

#include <tdflutter/flux/euler.hpp>

namespace {

using namespace tdflutter;

template <int Dim>
struct sample {
  typename flux::euler<Dim>::state_type q;
  tdflutter::face<Dim> face;
};

/// Random supersonic or subsonic states and moving, skewed faces.
template <int Dim>
sample<Dim> random_sample(std::mt19937& rng, const ideal_gas& gas) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  primitive<Dim> w;
  w.density = 0.5 + 1.5 * std::abs(u(rng));
  for (int d = 0; d < Dim; ++d) w.velocity[d] = 2.5 * u(rng);
  w.pressure = 0.2 + std::abs(u(rng));
  sample<Dim> s;
  s.q = to_conserved(w, gas);
  for (int d = 0; d < Dim; ++d) s.face.normal[d] = u(rng);
  s.face.speed = 0.7 * u(rng);
  return s;
}

/// A random increment δq, components in [−1, 1].
template <int Dim>
typename flux::euler<Dim>::state_type random_increment(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  typename flux::euler<Dim>::state_type dq;
  for (int k = 0; k < Dim + 2; ++k) dq[k] = u(rng);
  return dq;
}

template <class T>
class euler_flux : public ::testing::Test {};
using dims = ::testing::Types<std::integral_constant<int, 2>, std::integral_constant<int, 3>>;
TYPED_TEST_SUITE(euler_flux, dims);

TYPED_TEST(euler_flux, jacobian_matches_finite_differences) {
  constexpr int dim = TypeParam::value;
  const flux::euler<dim> f{ideal_gas{1.4}};
  std::mt19937 rng(7);
  double worst = 0.0;
  for (int n = 0; n < 200; ++n) {
    const auto s = random_sample<dim>(rng, f.gas);
    const auto a = f.jacobian(s.q, s.face);
    const auto fd = f.jacobian_fd(s.q, s.face);
    worst = std::max(worst, (a - fd).norm() / a.norm());
  }
  EXPECT_LE(worst, 1e-7) << "worst relative ||A - A_fd|| / ||A||";
}

TYPED_TEST(euler_flux, eigen_decomposition_reproduces_jacobian) {
  constexpr int dim = TypeParam::value;
  const flux::euler<dim> f{ideal_gas{1.4}};
  std::mt19937 rng(11);
  double worst_a = 0.0, worst_identity = 0.0;
  for (int n = 0; n < 200; ++n) {
    const auto s = random_sample<dim>(rng, f.gas);
    const auto a = f.jacobian(s.q, s.face);
    const auto r = f.right_eigenvectors(s.q, s.face);
    const auto l = f.left_eigenvectors(s.q, s.face);
    const auto lambda = f.eigenvalues(s.q, s.face);
    const typename flux::euler<dim>::matrix_type rebuilt = r * lambda.asDiagonal() * l;
    worst_a = std::max(worst_a, (rebuilt - a).norm() / a.norm());
    worst_identity = std::max(worst_identity, (l * r - decltype(a)::Identity()).norm());
  }
  EXPECT_LE(worst_a, 1e-12) << "||R Λ L − A|| / ||A||";
  EXPECT_LE(worst_identity, 1e-12) << "||L R − I||";
}

TYPED_TEST(euler_flux, closed_form_characteristics_equal_the_eigenvector_matrices) {
  constexpr int dim = TypeParam::value;
  using state = typename flux::euler<dim>::state_type;
  const flux::euler<dim> f{ideal_gas{1.4}};
  std::mt19937 rng(13);
  double worst_l = 0.0, worst_r = 0.0, worst_lambda = 0.0;
  for (int n = 0; n < 200; ++n) {
    const auto s = random_sample<dim>(rng, f.gas);
    const state dq = random_increment<dim>(rng);
    const auto frame = f.characteristics(s.q, s.face);
    const state lw = f.left_eigenvectors(s.q, s.face) * dq;
    const state rw = f.right_eigenvectors(s.q, s.face) * dq;
    worst_l = std::max(worst_l, (frame.to_characteristic(dq) - lw).norm() / lw.norm());
    worst_r = std::max(worst_r, (frame.from_characteristic(dq) - rw).norm() / rw.norm());
    const state lambda = f.eigenvalues(s.q, s.face).cwiseAbs();
    worst_lambda = std::max(worst_lambda, (frame.abs_eigenvalues() - lambda).norm() / lambda.norm());
  }
  EXPECT_LE(worst_l, 1e-13) << "||frame.to_characteristic(dq) - L dq|| / ||L dq||";
  EXPECT_LE(worst_r, 1e-13) << "||frame.from_characteristic(w) - R w|| / ||R w||";
  EXPECT_LE(worst_lambda, 1e-14) << "| |λ| of the frame - |eigenvalues| |";
}

// facing() keeps a node's state part and forms the face part anew: the diagonal sweep turns the
// η frame to ξ with it and relies on getting characteristics_of's frame there bit for bit.
TYPED_TEST(euler_flux, a_frame_turned_to_another_face_is_the_frame_formed_there) {
  constexpr int dim = TypeParam::value;
  using state = typename flux::euler<dim>::state_type;
  const flux::euler<dim> f{ideal_gas{1.4}};
  std::mt19937 rng(17);
  int differing = 0;
  for (int n = 0; n < 200; ++n) {
    const auto s = random_sample<dim>(rng, f.gas);
    const auto other = random_sample<dim>(rng, f.gas).face;
    const auto turned = f.characteristics_of(s.q.data(), s.face.normal.data(), s.face.speed)
                            .facing(other.normal.data(), other.speed);
    const auto formed = f.characteristics_of(s.q.data(), other.normal.data(), other.speed);
    const state dq = random_increment<dim>(rng);
    state w_turned, w_formed, q_turned, q_formed;
    turned.to_characteristic(dq.data(), w_turned.data());
    formed.to_characteristic(dq.data(), w_formed.data());
    turned.from_characteristic(dq.data(), q_turned.data());
    formed.from_characteristic(dq.data(), q_formed.data());
    differing += (w_turned != w_formed) + (q_turned != q_formed) + (turned.big_u != formed.big_u) + (turned.ck != formed.ck);
  }
  EXPECT_EQ(differing, 0) << "frames turned with facing() that differ from characteristics_of() in a bit";
}

TEST(euler_flux_lanes, a_pack_of_frames_turned_to_other_faces_is_formed_there) {
  using pack = lanes_t<8>;
  const flux::euler<2> f{ideal_gas{1.4}};
  std::mt19937 rng(19);
  pack q[4], normal[2], speed{}, other[2], other_speed{};
  for (int w = 0; w < 8; ++w) {
    const auto s = random_sample<2>(rng, f.gas), t = random_sample<2>(rng, f.gas);
    for (int a = 0; a < 4; ++a) q[a][w] = s.q[a];
    for (int d = 0; d < 2; ++d) normal[d][w] = s.face.normal[d], other[d][w] = t.face.normal[d];
    speed[w] = s.face.speed, other_speed[w] = t.face.speed;
  }
  const auto turned = f.characteristics_of(q, normal, speed).facing(other, other_speed);
  const auto formed = f.characteristics_of(q, other, other_speed);
  pack w_turned[4], w_formed[4];
  turned.to_characteristic(q, w_turned);
  formed.to_characteristic(q, w_formed);
  int differing = 0;
  for (int a = 0; a < 4; ++a)
    for (int w = 0; w < 8; ++w) differing += w_turned[a][w] != w_formed[a][w];
  for (int w = 0; w < 8; ++w) differing += (turned.big_u[w] != formed.big_u[w]) + (turned.ck[w] != formed.ck[w]);
  EXPECT_EQ(differing, 0);
}

TYPED_TEST(euler_flux, flux_is_homogeneous_of_degree_one) {
  constexpr int dim = TypeParam::value;
  const flux::euler<dim> f{ideal_gas{1.4}};
  std::mt19937 rng(13);
  double worst = 0.0;
  for (int n = 0; n < 200; ++n) {
    const auto s = random_sample<dim>(rng, f.gas);
    const auto flux = f.flux(s.q, s.face);
    worst = std::max(worst, (f.jacobian(s.q, s.face) * s.q - flux).norm() / flux.norm());
  }
  EXPECT_LE(worst, 1e-13) << "||A q − F|| / ||F||";
}

TYPED_TEST(euler_flux, spectral_radius_bounds_eigenvalues) {
  constexpr int dim = TypeParam::value;
  const flux::euler<dim> f{ideal_gas{1.4}};
  std::mt19937 rng(17);
  for (int n = 0; n < 50; ++n) {
    const auto s = random_sample<dim>(rng, f.gas);
    EXPECT_NEAR(f.eigenvalues(s.q, s.face).cwiseAbs().maxCoeff(), f.spectral_radius(s.q, s.face), 1e-13);
  }
}

TEST(euler_flux, three_dimensional_flux_with_zero_w_reduces_to_two_dimensional) {
  const ideal_gas gas{1.4};
  const flux::euler<2> f2{gas};
  const flux::euler<3> f3{gas};
  std::mt19937 rng(19);
  for (int n = 0; n < 50; ++n) {
    const auto s = random_sample<2>(rng, gas);
    flux::euler<3>::state_type q3;
    q3 << s.q[0], s.q[1], s.q[2], 0.0, s.q[3];
    tdflutter::face<3> face3;
    face3.normal << s.face.normal[0], s.face.normal[1], 0.0;
    face3.speed = s.face.speed;
    const auto flux2 = f2.flux(s.q, s.face);
    const auto flux3 = f3.flux(q3, face3);
    EXPECT_NEAR(flux3[3], 0.0, 1e-15);
    const Eigen::Vector4d reduced(flux3[0], flux3[1], flux3[2], flux3[4]);
    EXPECT_LE((reduced - flux2).norm(), 1e-14 * flux2.norm());
    const auto a3 = f3.jacobian(q3, face3);
    const auto a2 = f2.jacobian(s.q, s.face);
    const int keep[4] = {0, 1, 2, 4};
    for (int r = 0; r < 4; ++r)
      for (int c = 0; c < 4; ++c) EXPECT_NEAR(a3(keep[r], keep[c]), a2(r, c), 1e-13 * a2.norm());
  }
}

TEST(euler_flux, grid_speed_enters_only_through_the_contravariant_velocity) {
  // F̂(q; k, k_t) = F̂(q; k, 0) + k_t q: a face moving with the flow sees only pressure work.
  const flux::euler<2> f{ideal_gas{1.4}};
  std::mt19937 rng(23);
  const auto s = random_sample<2>(rng, f.gas);
  tdflutter::face<2> still = s.face;
  still.speed = 0.0;
  const auto expected = (f.flux(s.q, still) + s.face.speed * s.q).eval();
  EXPECT_LE((f.flux(s.q, s.face) - expected).norm(), 1e-14 * expected.norm());
}

TEST(euler_flux, rejects_a_gas_that_is_not_ideal) {
  EXPECT_THROW(flux::euler<2>{ideal_gas{0.9}}, invalid_input);
  EXPECT_THROW(flux::euler<2>{ideal_gas{2.0}}, invalid_input);
}

}  // namespace
