#pragma once
/// \file diagonal_pentadiagonal.hpp  Pulliam–Chaussee (1981) diagonalized ADI sweep: scalar
///                                   pentadiagonal systems in characteristic variables.

#include <Eigen/Core>
#include <algorithm>
#include <cstring>
#include <utility>
#include <vector>

#include "tdflutter/adi/implicit_system.hpp"
#include "tdflutter/adi/pentadiagonal.hpp"
#include "tdflutter/core/lanes.hpp"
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
  /// Lines solved side by side, and nodes transformed at once, on the lane path (8 doubles fill
  /// an AVX-512 register).
  static constexpr int lanes = 8;

  template <class Flux>
  class solver {
   public:
    static constexpr int n = Flux::nvars;
    using state_type = typename Flux::state_type;
    using array_type = Eigen::Array<double, n, 1>;

    void resize(int ni, int nj);
    void solve(const implicit_system<Flux>& sys, structured_field<state_type>& rhs);

   private:
    void solve_one_line_at_a_time(const implicit_system<Flux>& sys, structured_field<state_type>& rhs) {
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
        const auto row = row_of(r, unknowns, s, c2m, c2p, c4m, c4p);
        a_[r] = array_type::Constant(row.a);
        b_[r] = -0.5 * s * lambda_[k - 1] - row.b;
        c_[r] = array_type::Constant(row.c);
        d_[r] = 0.5 * s * lambda_[k + 1] - row.d;
        e_[r] = array_type::Constant(row.e);
        r_[r] = rhs[idx].array();
      }
      solve_pentadiagonal(unknowns, a_.data(), b_.data(), c_.data(), d_.data(), e_.data(), r_.data());
      for (int r = 0; r < unknowns; ++r) rhs[l.at(r + 1)] = r_[r].matrix();
    }

    /// Row r of a line's systems without the convective terms: a, c, e, and the dissipative
    /// parts of b and d (b = −½ s λ_{k−1} − row.b, d = ½ s λ_{k+1} − row.d), for T = double or a
    /// pack of lines.
    template <class T>
    struct row_terms {
      T a, b, c, d, e;
    };
    template <class T>
    static row_terms<T> row_of(int r, int unknowns, T s, T c2m, T c2p, T c4m, T c4p) {
      row_terms<T> t{s * c4m, s * (c2m + c4p + 3.0 * c4m), 1.0 + s * (c2p + c2m + 3.0 * c4p + 3.0 * c4m),
                     s * (c2p + 3.0 * c4p + c4m), s * c4p};
      // Ghost nodes beyond the boundary are linear extrapolations (as on the explicit side);
      // with Δq = 0 on the boundary, Δq_ghost = −Δq_first-interior: fold it into the diagonal.
      if (r == 0) t.c -= t.a, t.a = T{};
      if (r == unknowns - 1) t.c -= t.e, t.e = T{};
      return t;
    }

    // ---- The lane path: 8 lines side by side, the frames of 8 nodes at once ----
    using pack = lanes_t<lanes>;
    /// n systems × `lanes` lines, element a·lanes + w = component a of line w: the unit of
    /// solve_pentadiagonal on the lane path (Eigen vectorizes its element-wise arithmetic).
    using lane_block = Eigen::Array<double, n * lanes, 1>;
    static constexpr bool on_lanes =
        flux::has_lane_characteristics<Flux> && Flux::dim == 2 &&
        requires(const pack* v, pack t, pack* out) { std::declval<const Flux&>().characteristics_of(v, v, t).to_characteristic(v, out); };

    static double* record(structured_field<state_type>& f, int flat) { return f.data()->data() + std::ptrdiff_t{n} * flat; }
    static const double* record(const structured_field<state_type>& f, int flat) {
      return f.data()->data() + std::ptrdiff_t{n} * flat;
    }
    /// The frame of a face direction at lanes nodes: first + w·s, lanes from count on repeating.
    static auto frame_at(const implicit_system<Flux>& sys, direction along, int first, std::ptrdiff_t s, int count) {
      const auto& g = sys.grid;
      const bool xi = along == direction::xi;
      pack q[n];
      lanes::load_records_strided<lanes, n>(record(sys.q, first), s, count, q);
      const pack normal[2] = {lanes::load_strided<lanes>((xi ? g.xi_x() : g.eta_x()).data() + first, s, count),
                              lanes::load_strided<lanes>((xi ? g.xi_y() : g.eta_y()).data() + first, s, count)};
      return sys.flux.characteristics_of(q, normal, lanes::load_strided<lanes>((xi ? g.xi_t() : g.eta_t()).data() + first, s, count));
    }

    void solve_on_lanes(const implicit_system<Flux>& sys, structured_field<state_type>& rhs) {
      const int ni = sys.grid.ni(), nj = sys.grid.nj();
      // rhs ← T_ξ⁻¹ rhs, ξ-lines, then rhs ← T_η⁻¹ T_ξ rhs, η-lines, then rhs ← T_η rhs; the node
      // transforms run along the rows, lanes consecutive nodes at a time.
      const auto along_rows = [&](auto&& op) {
        for (int j = 1; j < nj - 1; ++j)
          for (int i = 1; i < ni - 1; i += lanes) {
            const int count = std::min(lanes, ni - 1 - i), flat = j * ni + i;
            pack v[n], w[n];
            lanes::load_records_strided<lanes, n>(record(rhs, flat), 1, count, v);
            op(flat, count, v, w);
            lanes::store_records<lanes, n>(record(rhs, flat), w, count);
          }
      };
      along_rows([&](int flat, int count, const pack (&v)[n], pack (&w)[n]) {
        frame_at(sys, direction::xi, flat, 1, count).to_characteristic(v, w);
      });
      sweep_on_lanes(sys, rhs, nj - 2, [&](int m) { return line::xi_line(sys.grid, m + 1); });
      along_rows([&](int flat, int count, const pack (&v)[n], pack (&w)[n]) {
        pack u[n];
        frame_at(sys, direction::xi, flat, 1, count).from_characteristic(v, u);
        frame_at(sys, direction::eta, flat, 1, count).to_characteristic(u, w);
      });
      sweep_on_lanes(sys, rhs, ni - 2, [&](int m) { return line::eta_line(sys.grid, m + 1); });
      along_rows([&](int flat, int count, const pack (&v)[n], pack (&w)[n]) {
        frame_at(sys, direction::eta, flat, 1, count).from_characteristic(v, w);
      });
    }

    /// The `count` lines line_of(0 … count − 1), `lanes` at a time: eigenvalues from the frames,
    /// rows from row_of, one solve_pentadiagonal on lane_blocks.
    template <class LineOf>
    void sweep_on_lanes(const implicit_system<Flux>& sys, structured_field<state_type>& rhs, int count, LineOf&& line_of) {
      const auto blocks_of = [](const pack (&v)[n], lane_block& out) {
        for (int a = 0; a < n; ++a) std::memcpy(out.data() + a * lanes, &v[a], sizeof(pack));
      };
      const auto block_of = [&](pack v) {
        lane_block out;
        for (int a = 0; a < n; ++a) std::memcpy(out.data() + a * lanes, &v, sizeof(pack));
        return out;
      };
      for (int m = 0; m < count; m += lanes) {
        const int real = std::min(lanes, count - m);
        const line lead = line_of(m);
        const std::ptrdiff_t s = real > 1 ? line_of(m + 1).first - lead.first : 0;
        const auto& second = second_difference(sys, lead);
        const auto& fourth = fourth_difference(sys, lead);
        const auto lanes_of = [&](const structured_field<double>& f, int k) {
          return lanes::load_strided<lanes>(f.data() + lead.at(k), s, real);
        };
        for (int k = 0; k < lead.length; ++k) {
          const auto frame = frame_at(sys, lead.along, lead.at(k), s, real);
          const pack eigenvalues[n] = {frame.big_u, frame.big_u, frame.big_u + frame.ck, frame.big_u - frame.ck};
          blocks_of(eigenvalues, lane_lambda_[k]);
        }
        const int unknowns = lead.length - 2;
        for (int r = 0; r < unknowns; ++r) {
          const int k = r + 1;
          const pack s_k = lanes_of(sys.scale, k);
          const auto row = row_of<pack>(r, unknowns, s_k, lanes_of(second, k - 1), lanes_of(second, k),
                                        lanes_of(fourth, k - 1), lanes_of(fourth, k));
          const lane_block half = block_of(0.5 * s_k);
          lane_a_[r] = block_of(row.a);
          lane_b_[r] = -half * lane_lambda_[k - 1] - block_of(row.b);
          lane_c_[r] = block_of(row.c);
          lane_d_[r] = half * lane_lambda_[k + 1] - block_of(row.d);
          lane_e_[r] = block_of(row.e);
          pack v[n];
          lanes::load_records_strided<lanes, n>(record(rhs, lead.at(k)), s, real, v);
          blocks_of(v, lane_r_[r]);
        }
        solve_pentadiagonal(unknowns, lane_a_.data(), lane_b_.data(), lane_c_.data(), lane_d_.data(), lane_e_.data(),
                            lane_r_.data());
        for (int r = 0; r < unknowns; ++r) {
          pack v[n];
          for (int a = 0; a < n; ++a) std::memcpy(&v[a], lane_r_[r].data() + a * lanes, sizeof(pack));
          lanes::store_records_strided<lanes, n>(record(rhs, lead.at(r + 1)), s, v, real);
        }
      }
    }

    std::vector<array_type> lambda_, a_, b_, c_, d_, e_, r_;
    std::vector<lane_block> lane_lambda_, lane_a_, lane_b_, lane_c_, lane_d_, lane_e_, lane_r_;
  };
};

// The entry points, out of the class so that an `extern template` (adi/instances.hpp) keeps the
// sweep out of the translation units of every solver type.
template <class Flux>
void diagonal_pentadiagonal::solver<Flux>::resize(int ni, int nj) {
  const auto m = static_cast<std::size_t>(std::max(ni, nj));
  if constexpr (on_lanes)  // only the path in use gets work arrays
    for (auto* v : {&lane_lambda_, &lane_a_, &lane_b_, &lane_c_, &lane_d_, &lane_e_, &lane_r_}) v->resize(m);
  else
    for (auto* v : {&lambda_, &a_, &b_, &c_, &d_, &e_, &r_}) v->resize(m);
}

template <class Flux>
void diagonal_pentadiagonal::solver<Flux>::solve(const implicit_system<Flux>& sys, structured_field<state_type>& rhs) {
  if constexpr (on_lanes) solve_on_lanes(sys, rhs);
  else solve_one_line_at_a_time(sys, rhs);
}

}  // namespace tdflutter::adi
