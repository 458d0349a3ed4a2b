#pragma once
/// \file diagonal_pentadiagonal.hpp  Pulliam–Chaussee (1981) diagonalized ADI sweep: scalar
///                                   pentadiagonal systems in characteristic variables.

#include <Eigen/Core>
#include <algorithm>
#include <vector>

#include "tdflutter/adi/implicit_system.hpp"
#include "tdflutter/adi/pentadiagonal.hpp"
#include "tdflutter/flux/dissipation.hpp"

namespace tdflutter::adi {

/// Sweep policy (model of `sweep_policy`). With Â = T_ξ Λ_ξ T_ξ⁻¹ and the eigenvector matrices
/// frozen along a line, the factored operator becomes
///   T_ξ [I + s δ_ξ Λ_ξ − s ∇D_ξ] T_ξ⁻¹ T_η [I + s δ_η Λ_η − s ∇D_η] T_η⁻¹,
/// i.e. nvars decoupled scalar systems per line. The dissipation is scalar, commutes with T,
/// and is carried implicitly with the same second and fourth differences as the explicit
/// side, which makes each system pentadiagonal. The steady state is that of the block scheme;
/// time accuracy is first order (the diagonalization error is O(Δτ)).
struct diagonal_pentadiagonal {
  template <class Flux>
  class solver {
   public:
    static constexpr int n = Flux::nvars;
    using state_type = typename Flux::state_type;
    using array_type = Eigen::Array<double, n, 1>;

    void resize(int ni, int nj) {
      const auto m = static_cast<std::size_t>(std::max(ni, nj));
      lambda_.resize(m);
      a_.resize(m);
      b_.resize(m);
      c_.resize(m);
      d_.resize(m);
      e_.resize(m);
      r_.resize(m);
    }

    void solve(const implicit_system<Flux>& sys, structured_field<state_type>& rhs) {
      const auto& g = sys.grid;
      const int ni = g.ni(), nj = g.nj();
      for (int j = 1; j < nj - 1; ++j)
        for (int i = 1; i < ni - 1; ++i) rhs(i, j) = to_characteristic(sys, sys.q(i, j), g.xi_face(i, j), rhs(i, j));
      for (int j = 1; j < nj - 1; ++j) solve_line(sys, rhs, line::xi_line(sys.grid, j));
      for (int j = 1; j < nj - 1; ++j)
        for (int i = 1; i < ni - 1; ++i) {
          const state_type w = from_characteristic(sys, sys.q(i, j), g.xi_face(i, j), rhs(i, j));
          rhs(i, j) = to_characteristic(sys, sys.q(i, j), g.eta_face(i, j), w);
        }
      for (int i = 1; i < ni - 1; ++i) solve_line(sys, rhs, line::eta_line(sys.grid, i));
      for (int j = 1; j < nj - 1; ++j)
        for (int i = 1; i < ni - 1; ++i) rhs(i, j) = from_characteristic(sys, sys.q(i, j), g.eta_face(i, j), rhs(i, j));
    }

   private:
    // T⁻¹ v and T w: the flux's closed-form characteristic frame when it has one, else its
    // eigenvector matrices.
    using face_type = typename Flux::face_type;
    static state_type to_characteristic(const implicit_system<Flux>& sys, const state_type& q, const face_type& f,
                                        const state_type& v) {
      if constexpr (flux::has_characteristic_frame<Flux>) return sys.flux.characteristics(q, f).to_characteristic(v);
      else return sys.flux.left_eigenvectors(q, f) * v;
    }
    static state_type from_characteristic(const implicit_system<Flux>& sys, const state_type& q, const face_type& f,
                                          const state_type& w) {
      if constexpr (flux::has_characteristic_frame<Flux>) return sys.flux.characteristics(q, f).from_characteristic(w);
      else return sys.flux.right_eigenvectors(q, f) * w;
    }

    void solve_line(const implicit_system<Flux>& sys, structured_field<state_type>& rhs, const line& l) {
      const auto& second = second_difference(sys, l);
      const auto& fourth = fourth_difference(sys, l);
      for (int k = 0; k < l.length; ++k) {
        const int idx = l.at(k);
        lambda_[k] = sys.flux.eigenvalues(sys.q[idx], l.face(sys.grid, k)).array();
      }
      const int unknowns = l.length - 2;
      for (int r = 0; r < unknowns; ++r) {
        const int k = r + 1;
        const int idx = l.at(k);
        const double s = sys.scale[idx];
        const double c2m = second[l.at(k - 1)], c2p = second[idx];
        const double c4m = fourth[l.at(k - 1)], c4p = fourth[idx];
        double a = s * c4m;
        double c = 1.0 + s * (c2p + c2m + 3.0 * c4p + 3.0 * c4m);
        double e = s * c4p;
        // Ghost nodes beyond the boundary are linear extrapolations (as on the explicit side);
        // with Δq = 0 on the boundary, Δq_ghost = −Δq_first-interior: fold it into the diagonal.
        if (r == 0) { c -= a; a = 0.0; }
        if (r == unknowns - 1) { c -= e; e = 0.0; }
        a_[r] = array_type::Constant(a);
        b_[r] = -0.5 * s * lambda_[k - 1] - s * (c2m + c4p + 3.0 * c4m);
        c_[r] = array_type::Constant(c);
        d_[r] = 0.5 * s * lambda_[k + 1] - s * (c2p + 3.0 * c4p + c4m);
        e_[r] = array_type::Constant(e);
        r_[r] = rhs[idx].array();
      }
      solve_pentadiagonal(unknowns, a_.data(), b_.data(), c_.data(), d_.data(), e_.data(), r_.data());
      for (int r = 0; r < unknowns; ++r) rhs[l.at(r + 1)] = r_[r].matrix();
    }

    std::vector<array_type> lambda_, a_, b_, c_, d_, e_, r_;
  };
};

}  // namespace tdflutter::adi
