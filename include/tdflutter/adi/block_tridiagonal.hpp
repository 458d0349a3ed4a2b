#pragma once
/// \file block_tridiagonal.hpp  The paper's ADI sweep: 4×4 block tridiagonal systems along
///                              each grid line (Beam & Warming 1978).

#include <Eigen/Core>
#include <algorithm>
#include <vector>

#include "tdflutter/adi/block_thomas.hpp"
#include "tdflutter/adi/block_thomas_lanes.hpp"
#include "tdflutter/adi/implicit_system.hpp"
#include "tdflutter/adi/state_update.hpp"

namespace tdflutter::adi {

/// Sweep policy (model of `sweep_policy`): each factor I + s δ(Â·) − s ∇(e Δ) is inverted
/// exactly as a block tridiagonal system, with the flux Jacobian Â = ∂F̂/∂q of the flux policy
/// and an implicit second difference e = λ̄(ε₂ + implicit_second·ε₄) that damps what the
/// explicit fourth difference removes (Pulliam 1986). Cost per node and sweep: one Jacobian,
/// one N×N inverse and two N×N products.
/// A flux that can evaluate its Jacobian on vectors of nodes (flux::euler::jacobian_entries).
template <class Flux>
concept has_lane_jacobian = requires(const Flux& f, const lanes_t<8>* v, lanes_t<8> t) {
  f.jacobian_entries(v, v, t, [](int, int, lanes_t<8>) {});
};

struct block_tridiagonal {
  /// Lines eliminated side by side (block_thomas_lanes.hpp): 8 doubles fill an AVX-512 register;
  /// measured per block row and line, 9.8 ns for 8 lanes, 17 ns for 4, 72 ns one line at a time.
  static constexpr int lanes = 8;

  template <class Flux>
  class solver {
   public:
    static constexpr int n = Flux::nvars;
    using state_type = typename Flux::state_type;
    using matrix_type = typename Flux::matrix_type;

    void resize(int ni, int nj);

    /// Overwrites rhs at the interior nodes with Δq of [ξ factor][η factor] Δq = rhs: the ξ
    /// factor is solved first (for [η factor] Δq), then the η factor.
    void solve(const implicit_system<Flux>& sys, structured_field<state_type>& rhs);
    /// solve, and q ← q + Δq by `update` as the η sweep stores Δq (rhs is left with the ξ
    /// sweep's solution): the update's pass over memory is gone. `rows` forms each group's rows
    /// of rhs just before the ξ sweep reads them (from the cache, then). Offered where the
    /// update runs on packs; elsewhere the solver updates in a pass of its own.
    void solve_and_update(const implicit_system<Flux>& sys, structured_field<state_type>& rhs, state_update<Flux>& update,
                          row_former rows)
      requires(state_update<Flux>::on_lanes);

   private:
    /// The `count` lines line_of(0 … count−1), `lanes` at a time (the last group padded with
    /// copies of the last line); a group that meets a tiny pivot is re-solved one line at a time
    /// (the same arithmetic, pivoting where needed). before_group(m, lanes in use) runs before a
    /// group's lines are read; put(node, stride, lanes in use, Δq) takes a row of a group's
    /// solution; the lines solved one at a time write theirs into rhs, and put_line(line) takes
    /// them from there.
    template <class LineOf, class BeforeGroup, class Put, class PutLine>
    void sweep(const implicit_system<Flux>& sys, structured_field<state_type>& rhs, int count, LineOf&& line_of,
               BeforeGroup&& before_group, Put&& put, PutLine&& put_line) {
      for (int m = 0; m < count; m += lanes) {
        const int real = std::min(lanes, count - m);
        before_group(m, real);
        line group[lanes];
        for (int w = 0; w < lanes; ++w) group[w] = line_of(m + std::min(w, real - 1));
        // Node k of lane w is at flat index group[0].at(k) + w·s: the η-lines of a group are
        // adjacent in memory (s = 1), the ξ-lines ni apart.
        const std::ptrdiff_t s = real > 1 ? group[1].first - group[0].first : 0;
        const int unknowns = group[0].length - 2;
        bool solved = false;
        if constexpr (has_lane_jacobian<Flux>) {
          solved = assemble_and_eliminate_lanes(sys, rhs, group[0], s, real);
        } else {
          for (int w = 0; w < lanes; ++w) assemble_lane(sys, rhs, group[w], w);
          solved = solve_block_tridiagonal_lanes<n, lanes>(unknowns, lane_lower_.data(), lane_diagonal_.data(), lane_upper_.data(),
                                                           lane_rhs_.data());
        }
        if (solved) {
          for (int r = 0; r < unknowns; ++r) put(group[0].at(r + 1), s, real, lane_rhs_[r].v);
        } else {
          for (int w = 0; w < real; ++w) {
            solve_line(sys, rhs, group[w]);
            put_line(group[w]);
          }
        }
      }
    }

    /// Row r (node k = r + 1) of a line's system: I + s δ(Â·) − s ∇(e Δ) gives the blocks
    /// L = −½ s Â_{k−1} − s e₋ I, D = (1 + s (e₋ + e₊)) I, U = ½ s Â_{k+1} − s e₊ I.
    struct row_coefficients {
      double s, e_minus, e_plus;
    };
    static row_coefficients coefficients(const implicit_system<Flux>& sys, const structured_field<double>& second,
                                         const structured_field<double>& fourth, const line& l, int k) {
      const int idx = l.at(k);
      return {sys.scale[idx], second[l.at(k - 1)] + sys.implicit_second * fourth[l.at(k - 1)],
              second[idx] + sys.implicit_second * fourth[idx]};
    }

    void line_jacobians(const implicit_system<Flux>& sys, const line& l) {
      for (int k = 0; k < l.length; ++k) jacobian_[k] = sys.flux.jacobian(sys.q[l.at(k)], l.face(sys.grid, k));
    }

    /// The blocks of one line's system into lower_, diag_, upper_, rhs_ (rows 0 … length−3).
    void assemble(const implicit_system<Flux>& sys, const structured_field<state_type>& rhs, const line& l) {
      const auto& second = second_difference(sys, l);
      const auto& fourth = fourth_difference(sys, l);
      line_jacobians(sys, l);
      for (int r = 0; r < l.length - 2; ++r) {
        const int k = r + 1;
        const auto [s, e_minus, e_plus] = coefficients(sys, second, fourth, l, k);
        lower_[r] = -0.5 * s * jacobian_[k - 1];
        lower_[r].diagonal().array() -= s * e_minus;
        upper_[r] = 0.5 * s * jacobian_[k + 1];
        upper_[r].diagonal().array() -= s * e_plus;
        diag_[r].setIdentity();
        diag_[r].diagonal().array() += s * (e_minus + e_plus);
        rhs_[r] = rhs[l.at(k)];
      }
    }

    static double* record(structured_field<state_type>& f, int flat) { return f.data()->data() + std::ptrdiff_t{n} * flat; }
    /// The puts of solve: a group's rows into f; a line solved alone is there already.
    static auto store_into(structured_field<state_type>& f) {
      return [&f](int node, std::ptrdiff_t s, int real, const lanes_t<lanes> (&dq)[n]) {
        lanes::store_records_strided<lanes, n>(record(f, node), s, dq, real);
      };
    }
    static void stored_already(const line&) {}
    static void nothing_before(int, int) {}
    static const double* record(const structured_field<state_type>& f, int flat) {
      return f.data()->data() + std::ptrdiff_t{n} * flat;
    }

    /// The blocks of a group's lines (lane w: the line through lead.at(k) + w·s, the lanes from
    /// `real` on repeating the last line), with the Jacobians evaluated for all lanes at once (the
    /// flux's jacobian_entries on vectors): the same arithmetic as assemble(). Each row is
    /// eliminated as it is assembled, so only U'_k and r'_k are stored (1.3 KB per row, against
    /// 2.4 KB when L_k, D_k and U_k were stored first and eliminated in a second pass). Returns
    /// solve_block_tridiagonal_lanes's verdict; the solution is left in lane_rhs_.
    [[nodiscard]] bool assemble_and_eliminate_lanes(const implicit_system<Flux>& sys, const structured_field<state_type>& rhs,
                                                    const line& lead, std::ptrdiff_t s, int real) {
      using pack = lanes_t<lanes>;
      const bool xi = lead.along == direction::xi;
      static_assert(Flux::dim == 2, "block_tridiagonal: the grid's faces are two-dimensional");
      auto& at = fields_;
      at.begin(sys, lead, s, real);
      using field = typename line_fields<Flux, lanes>::field;
      const int length = lead.length;
      // Jacobians of nodes k−1 and k+1 for row r = k − 1: a window of three, filled in order.
      lane_matrix<n, lanes> window[3];
      const auto jacobian_at = [&](int k) {
        pack q[n];
        lanes::load_records_strided<lanes, n>(record(sys.q, lead.at(k)), s, real, q);
        const pack normal[2] = {at(field::normal_x, k), at(field::normal_y, k)};
        auto& jac = window[k % 3].v;
        sys.flux.jacobian_entries(q, normal, at(field::speed, k), [&](int r, int c, pack v) { jac[r][c] = v; });
      };
      jacobian_at(0);
      jacobian_at(1);
      // e of face k + ½ is row k's e₊ and row k + 1's e₋: evaluated once, carried to the next row.
      const auto face_e = [&](int k) {
        return at(field::second, k) + sys.implicit_second * at(field::fourth, k);
      };
      const node_prefetch<Flux> prefetch(sys, rhs, lead, s, real);
      pack e_minus = face_e(0);
      const auto row = [&](int r, pack (&lo)[n][n], pack (&d)[n][n], pack (&up)[n][n], pack (&x)[n]) {
        const int k = r + 1;
        if (xi && k + 1 + prefetch_distance < length) prefetch(k + 1 + prefetch_distance);
        jacobian_at(k + 1);
        const pack s_k = at(field::scale, k);
        const pack e_plus = face_e(k);
        const pack diagonal = 1.0 + s_k * (e_minus + e_plus);
        const pack half_minus = -0.5 * s_k, half_plus = 0.5 * s_k;
        const auto& below = window[(k - 1) % 3].v;
        const auto& above = window[(k + 1) % 3].v;
        for (int a = 0; a < n; ++a) {
          for (int b = 0; b < n; ++b) {
            lo[a][b] = half_minus * below[a][b];
            up[a][b] = half_plus * above[a][b];
            d[a][b] = a == b ? diagonal : pack{};
          }
          lo[a][a] -= s_k * e_minus;
          up[a][a] -= s_k * e_plus;
        }
        lanes::load_records_strided<lanes, n>(record(rhs, lead.at(k)), s, real, x);
        e_minus = e_plus;
      };
      return detail::eliminate_rows<n, lanes>(length - 2, row, lane_upper_.data(), lane_rhs_.data());
    }

    /// The same blocks, with the same arithmetic, into lane w of the side-by-side arrays (for a
    /// flux without jacobian_entries): assembled one line at a time, then copied.
    void assemble_lane(const implicit_system<Flux>& sys, const structured_field<state_type>& rhs, const line& l, int w) {
      assemble(sys, rhs, l);
      for (int r = 0; r < l.length - 2; ++r) {
        lane_diagonal_[r][w] = diag_[r](0, 0);  // D = (1 + s (e₋ + e₊)) I
        for (int a = 0; a < n; ++a) {
          for (int b = 0; b < n; ++b) {
            lane_lower_[r].v[a][b][w] = lower_[r](a, b);
            lane_upper_[r].v[a][b][w] = upper_[r](a, b);
          }
          lane_rhs_[r].v[a][w] = rhs_[r](a);
        }
      }
    }

    void solve_line(const implicit_system<Flux>& sys, structured_field<state_type>& rhs, const line& l) {
      assemble(sys, rhs, l);
      const int unknowns = l.length - 2;
      solve_block_tridiagonal<n>(unknowns, lower_.data(), diag_.data(), upper_.data(), rhs_.data());
      for (int r = 0; r < unknowns; ++r) rhs[l.at(r + 1)] = rhs_[r];
    }

    std::vector<matrix_type> jacobian_, lower_, diag_, upper_;
    std::vector<state_type> rhs_;
    std::vector<lane_matrix<n, lanes>> lane_lower_, lane_upper_;
    std::vector<lanes_t<lanes>> lane_diagonal_;  // the diagonal blocks are multiples of I
    std::vector<lane_vector<n, lanes>> lane_rhs_;
    line_fields<Flux, lanes> fields_;  // the scalar fields of the pack of lines being assembled
  };
};

// The entry points, out of the class so that an `extern template` (adi/instances.hpp) keeps the
// sweep out of the translation units of every solver type.
template <class Flux>
void block_tridiagonal::solver<Flux>::resize(int ni, int nj) {
  const auto m = static_cast<std::size_t>(std::max(ni, nj));
  jacobian_.resize(m);
  lower_.resize(m);
  diag_.resize(m);
  upper_.resize(m);
  rhs_.resize(m);
  if constexpr (!has_lane_jacobian<Flux>) {  // the lane path assembles L and D as it eliminates
    lane_lower_.resize(m);
    lane_diagonal_.resize(m);
  }
  lane_upper_.resize(m);
  lane_rhs_.resize(m);
}

template <class Flux>
void block_tridiagonal::solver<Flux>::solve(const implicit_system<Flux>& sys, structured_field<state_type>& rhs) {
  const int ni = sys.grid.ni(), nj = sys.grid.nj();
  sweep(sys, rhs, nj - 2, [&](int m) { return line::xi_line(sys.grid, m + 1); }, nothing_before, store_into(rhs), stored_already);
  sweep(sys, rhs, ni - 2, [&](int m) { return line::eta_line(sys.grid, m + 1); }, nothing_before, store_into(rhs), stored_already);
}

template <class Flux>
void block_tridiagonal::solver<Flux>::solve_and_update(const implicit_system<Flux>& sys, structured_field<state_type>& rhs,
                                                       state_update<Flux>& update, row_former rows)
  requires(state_update<Flux>::on_lanes)
{
  const int ni = sys.grid.ni(), nj = sys.grid.nj();
  // Each group's rows of rhs formed just before the group reads them (from the cache, then).
  sweep(
      sys, rhs, nj - 2, [&](int m) { return line::xi_line(sys.grid, m + 1); }, [&](int m, int real) { rows(m + 1, m + real); },
      store_into(rhs), stored_already);
  // The η lines of a group are adjacent (s = 1): their q records are one contiguous run, read
  // for the Jacobians as the rows were assembled and still in cache when the solution is put.
  sweep(
      sys, rhs, ni - 2, [&](int m) { return line::eta_line(sys.grid, m + 1); }, nothing_before,
      [&](int node, std::ptrdiff_t s, int real, const lanes_t<lanes> (&dq)[n]) { update.add_lanes(node, s, real, dq); },
      [&](const line& l) {
        for (int k = 1; k < l.length - 1; ++k) update.add_at(l.at(k), rhs[l.at(k)]);
      });
}

}  // namespace tdflutter::adi
