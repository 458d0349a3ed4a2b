#pragma once
/// \file block_tridiagonal.hpp  The paper's ADI sweep: 4×4 block tridiagonal systems along
///                              each grid line (Beam & Warming 1978).

#include <Eigen/Core>
#include <algorithm>
#include <vector>

#include "tdflutter/adi/block_thomas.hpp"
#include "tdflutter/adi/implicit_system.hpp"

namespace tdflutter::adi {

/// Sweep policy (model of `sweep_policy`): each factor I + s δ(Â·) − s ∇(e Δ) is inverted
/// exactly as a block tridiagonal system, with the flux Jacobian Â = ∂F̂/∂q of the flux policy
/// and an implicit second difference e = λ̄(ε₂ + implicit_second·ε₄) that damps what the
/// explicit fourth difference removes (Pulliam 1986). Cost per node and sweep: one Jacobian,
/// one N×N inverse and two N×N products.
struct block_tridiagonal {
  template <class Flux>
  class solver {
   public:
    static constexpr int n = Flux::nvars;
    using state_type = typename Flux::state_type;
    using matrix_type = typename Flux::matrix_type;

    void resize(int ni, int nj) {
      const auto m = static_cast<std::size_t>(std::max(ni, nj));
      jacobian_.resize(m);
      lower_.resize(m);
      diag_.resize(m);
      upper_.resize(m);
      rhs_.resize(m);
    }

    /// Overwrites rhs at the interior nodes with Δq of [ξ factor][η factor] Δq = rhs: the ξ
    /// factor is solved first (for [η factor] Δq), then the η factor.
    void solve(const implicit_system<Flux>& sys, structured_field<state_type>& rhs) {
      const int ni = sys.grid.ni(), nj = sys.grid.nj();
      for (int j = 1; j < nj - 1; ++j)
        solve_line(sys, rhs, line::xi_line(sys.grid, j));
      for (int i = 1; i < ni - 1; ++i)
        solve_line(sys, rhs, line::eta_line(sys.grid, i));
    }

   private:
    void solve_line(const implicit_system<Flux>& sys, structured_field<state_type>& rhs, const line& l) {
      const auto& second = second_difference(sys, l);
      const auto& fourth = fourth_difference(sys, l);
      for (int k = 0; k < l.length; ++k) {
        const int idx = l.at(k);
        jacobian_[k] = sys.flux.jacobian(sys.q[idx], l.face(sys.grid, k));
      }
      const int unknowns = l.length - 2;
      for (int r = 0; r < unknowns; ++r) {
        const int k = r + 1;
        const int idx = l.at(k);
        const double s = sys.scale[idx];
        const double e_minus = second[l.at(k - 1)] + sys.implicit_second * fourth[l.at(k - 1)];
        const double e_plus = second[idx] + sys.implicit_second * fourth[idx];
        lower_[r] = -0.5 * s * jacobian_[k - 1];
        lower_[r].diagonal().array() -= s * e_minus;
        upper_[r] = 0.5 * s * jacobian_[k + 1];
        upper_[r].diagonal().array() -= s * e_plus;
        diag_[r].setIdentity();
        diag_[r].diagonal().array() += s * (e_minus + e_plus);
        rhs_[r] = rhs[idx];
      }
      solve_block_tridiagonal<n>(unknowns, lower_.data(), diag_.data(), upper_.data(), rhs_.data());
      for (int r = 0; r < unknowns; ++r) rhs[l.at(r + 1)] = rhs_[r];
    }

    std::vector<matrix_type> jacobian_, lower_, diag_, upper_;
    std::vector<state_type> rhs_;
  };
};

}  // namespace tdflutter::adi
