#pragma once
/// \file finite_difference_jacobian.hpp  CRTP mixin: ∂F/∂q by central differences.

#include <algorithm>
#include <cmath>

namespace tdflutter::flux {

/// Adds `jacobian_fd(q, f)` to any flux policy that has `flux(q, f)`; tests use it to check
/// analytic Jacobians. Step per component: h = ε^{1/3}·max(|q_k|, 1), the optimum for a
/// central difference (error ≈ 1e-10 relative for smooth fluxes).
template <class Derived>
struct finite_difference_jacobian {
  template <class State, class Face>
  [[nodiscard]] auto jacobian_fd(const State& q, const Face& f) const {
    const auto& self = static_cast<const Derived&>(*this);
    constexpr int n = Derived::nvars;
    typename Derived::matrix_type a;
    for (int k = 0; k < n; ++k) {
      const double h = 6.0e-6 * std::max(std::abs(q[k]), 1.0);
      State qp = q, qm = q;
      qp[k] += h;
      qm[k] -= h;
      a.col(k) = (self.flux(qp, f) - self.flux(qm, f)) / (2.0 * h);
    }
    return a;
  }
};

}  // namespace tdflutter::flux
