#pragma once
/// \file concepts.hpp  The structural model and integrator roles (table in core/concepts.hpp).

#include <Eigen/Core>
#include <concepts>
#include <utility>

#include "tdflutter/core/rigid_pose.hpp"

namespace tdflutter {

/// M, C, K of a typical section in generalized coordinates x, the generalized forces of the
/// section loads, and the map between x and the blade's rigid pose (which moves the grid).
template <class S>
concept structural_model = requires(const S& s, const Eigen::Matrix<double, S::dofs, 1>& x, const section_load& l,
                                    const rigid_pose& p) {
  { S::dofs } -> std::convertible_to<int>;
  { s.mass() } -> std::convertible_to<Eigen::Matrix<double, S::dofs, S::dofs>>;
  { s.damping() } -> std::convertible_to<Eigen::Matrix<double, S::dofs, S::dofs>>;
  { s.stiffness() } -> std::convertible_to<Eigen::Matrix<double, S::dofs, S::dofs>>;
  { s.forces(l) } -> std::convertible_to<Eigen::Matrix<double, S::dofs, 1>>;
  { S::pose(x) } -> std::convertible_to<rigid_pose>;
  { S::coordinates(p) } -> std::convertible_to<Eigen::Matrix<double, S::dofs, 1>>;
};

template <class I, int N = 1>
concept structural_integrator =
    std::constructible_from<typename I::template stepper<N>, Eigen::Matrix<double, N, N>, Eigen::Matrix<double, N, N>,
                            Eigen::Matrix<double, N, N>, double> &&
    requires(const typename I::template stepper<N>& st, const Eigen::Matrix<double, N, 1>& f) {
  { st.start(f, f, f) };
  st.step(std::declval<decltype(st.start(f, f, f))&>(), f);
};

}  // namespace tdflutter
