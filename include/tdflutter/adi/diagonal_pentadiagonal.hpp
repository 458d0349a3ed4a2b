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

    /// The flux's frame of `lanes` nodes (an empty stand-in off the lane path).
    template <bool OnLanes, class = void>
    struct lane_frame_of {
      struct type {};
    };
    template <class Unused>
    struct lane_frame_of<true, Unused> {
      using type = decltype(std::declval<const Flux&>().characteristics_of(
          std::declval<const pack*>(), std::declval<const pack*>(), std::declval<pack>()));
    };
    using lane_frame = typename lane_frame_of<on_lanes>::type;

    /// The node transforms ride on the sweeps, where the frames are computed anyway: the ξ sweep
    /// loads T_ξ⁻¹ rhs; the η sweep loads T_η⁻¹ T_ξ (its result, T_ξ turned from the η frame)
    /// and stores T_η (its solution) with the η frame it kept from the load. Two frames per node
    /// and two passes over rhs, against six frames and five passes when the transforms were node
    /// passes of their own (the same transforms, bit for bit).
    void solve_on_lanes(const implicit_system<Flux>& sys, structured_field<state_type>& rhs) {
      const int ni = sys.grid.ni(), nj = sys.grid.nj();
      sweep_on_lanes(
          sys, rhs, nj - 2, [&](int m) { return line::xi_line(sys.grid, m + 1); },
          [](int, int, std::ptrdiff_t, int, const lane_frame& xi, const pack (&v)[n], pack (&w)[n]) {
            xi.to_characteristic(v, w);
          },
          [](int, const pack (&v)[n], pack (&w)[n]) { std::memcpy(w, v, sizeof w); });
      sweep_on_lanes(
          sys, rhs, ni - 2, [&](int m) { return line::eta_line(sys.grid, m + 1); },
          [&](int k, int flat, std::ptrdiff_t s, int real, const lane_frame& eta, const pack (&v)[n], pack (&w)[n]) {
            pack u[n];
            xi_frame_like(sys, eta, flat, s, real).from_characteristic(v, u);
            eta.to_characteristic(u, w);
            kept_frames_[k] = eta;
          },
          [&](int k, const pack (&v)[n], pack (&w)[n]) { kept_frames_[k].from_characteristic(v, w); });
    }

    /// The ξ frame of the nodes whose η frame is `eta`: turned from it where the flux's frame can
    /// be (the state's part, with its square root and divisions, is the same), else formed anew.
    static lane_frame xi_frame_like(const implicit_system<Flux>& sys, const lane_frame& eta, int first, std::ptrdiff_t s,
                                    int count) {
      if constexpr (requires(const pack* p, pack t) { eta.facing(p, t); }) {
        const auto& g = sys.grid;
        const pack normal[2] = {lanes::load_strided<lanes>(g.xi_x().data() + first, s, count),
                                lanes::load_strided<lanes>(g.xi_y().data() + first, s, count)};
        return eta.facing(normal, lanes::load_strided<lanes>(g.xi_t().data() + first, s, count));
      } else {
        return frame_at(sys, direction::xi, first, s, count);
      }
    }

    /// The `count` lines line_of(0 … count − 1), `lanes` at a time: at each node the frame of the
    /// line's direction gives the eigenvalues, and load(k, node, stride, lanes in use, frame, rhs,
    /// out) the systems' right-hand sides; rows from row_of; store(k, solution, out) what goes
    /// back into rhs.
    template <class LineOf, class Load, class Store>
    void sweep_on_lanes(const implicit_system<Flux>& sys, structured_field<state_type>& rhs, int count, LineOf&& line_of,
                        Load&& load, Store&& store) {
      for (int m = 0; m < count; m += lanes) {
        const int real = std::min(lanes, count - m);
        const line lead = line_of(m);
        const std::ptrdiff_t s = real > 1 ? line_of(m + 1).first - lead.first : 0;
        const auto& second = second_difference(sys, lead);
        const auto& fourth = fourth_difference(sys, lead);
        const auto lanes_of = [&](const structured_field<double>& f, int k) {
          return lanes::load_strided<lanes>(f.data() + lead.at(k), s, real);
        };
        const int unknowns = lead.length - 2;
        for (int k = 0; k < lead.length; ++k) {
          const auto frame = frame_at(sys, lead.along, lead.at(k), s, real);
          lane_u_[k] = frame.big_u, lane_ck_[k] = frame.ck;
          if (k == 0 || k > unknowns) continue;
          pack v[n];
          lanes::load_records_strided<lanes, n>(record(rhs, lead.at(k)), s, real, v);
          load(k, lead.at(k), s, real, frame, v, lane_rows_[k - 1].r);
        }
        // The face coefficients behind node k are those ahead of node k − 1: one gather each per row.
        pack second_behind = lanes_of(second, 0), fourth_behind = lanes_of(fourth, 0);
        for (int r = 0; r < unknowns; ++r) {
          const int k = r + 1;
          const pack s_k = lanes_of(sys.scale, k), second_ahead = lanes_of(second, k), fourth_ahead = lanes_of(fourth, k);
          const auto row = row_of<pack>(r, unknowns, s_k, second_behind, second_ahead, fourth_behind, fourth_ahead);
          second_behind = second_ahead, fourth_behind = fourth_ahead;
          const pack half = 0.5 * s_k;
          const pack before[systems] = {lane_u_[k - 1], lane_u_[k - 1] + lane_ck_[k - 1], lane_u_[k - 1] - lane_ck_[k - 1]};
          const pack after[systems] = {lane_u_[k + 1], lane_u_[k + 1] + lane_ck_[k + 1], lane_u_[k + 1] - lane_ck_[k + 1]};
          auto& out = lane_rows_[r];
          out.a = row.a, out.e = row.e;
          for (int y = 0; y < systems; ++y) {
            out.b[y] = -half * before[y] - row.b;
            out.c[y] = row.c;
            out.d[y] = half * after[y] - row.d;
          }
        }
        solve_lane_rows(unknowns);
        for (int r = 0; r < unknowns; ++r) {
          pack w[n];
          store(r + 1, lane_rows_[r].r, w);
          lanes::store_records_strided<lanes, n>(record(rhs, lead.at(r + 1)), s, w, real);
        }
      }
    }

    /// A lane pack's systems share a and e (the dissipation's), and b, c, d differ only through
    /// the eigenvalue: U for the Dim convective components, U ± c|k| for the acoustic ones. So
    /// three eliminations (solve_pentadiagonal's, without pivoting) serve the n right-hand sides.
    /// Each reduced pivot's reciprocal is formed once and multiplies: the recursion along the
    /// line then waits on one division per row, not two, and the back-substitution on none.
    static constexpr int systems = 3;
    static constexpr int system_of(int component) { return component < n - 2 ? 0 : component - (n - 3); }
    struct lane_row {
      pack a, e, b[systems], c[systems], d[systems], r[n];
      pack inverse_pivot[systems];  ///< 1 / c once the row is reduced
    };
    void solve_lane_rows(int count) {
      lane_row* row = lane_rows_.data();
      for (int k = 0; k < count; ++k) {
        for (int y = 0; y < systems; ++y) {
          if (k >= 2) {
            const pack m = row[k].a * row[k - 2].inverse_pivot[y];
            row[k].b[y] -= m * row[k - 2].d[y];
            row[k].c[y] -= m * row[k - 2].e;
            for (int a = 0; a < n; ++a)
              if (system_of(a) == y) row[k].r[a] -= m * row[k - 2].r[a];
          }
          if (k >= 1) {
            const pack m = row[k].b[y] * row[k - 1].inverse_pivot[y];
            row[k].c[y] -= m * row[k - 1].d[y];
            if (k + 1 < count) row[k].d[y] -= m * row[k - 1].e;
            for (int a = 0; a < n; ++a)
              if (system_of(a) == y) row[k].r[a] -= m * row[k - 1].r[a];
          }
          row[k].inverse_pivot[y] = 1.0 / row[k].c[y];
        }
      }
      for (int a = 0; a < n; ++a) {
        const int y = system_of(a);
        row[count - 1].r[a] *= row[count - 1].inverse_pivot[y];
        if (count >= 2) {
          lane_row& next_to_last = row[count - 2];
          next_to_last.r[a] = (next_to_last.r[a] - next_to_last.d[y] * row[count - 1].r[a]) * next_to_last.inverse_pivot[y];
        }
        for (int k = count - 3; k >= 0; --k)
          row[k].r[a] = (row[k].r[a] - row[k].d[y] * row[k + 1].r[a] - row[k].e * row[k + 2].r[a]) * row[k].inverse_pivot[y];
      }
    }

    std::vector<array_type> lambda_, a_, b_, c_, d_, e_, r_;
    std::vector<pack> lane_u_, lane_ck_;  ///< U and c|k| along a lane pack's lines
    std::vector<lane_row> lane_rows_;
    std::vector<lane_frame> kept_frames_;  ///< the η sweep's frames along its lines, from load to store
  };
};

// The entry points, out of the class so that an `extern template` (adi/instances.hpp) keeps the
// sweep out of the translation units of every solver type.
template <class Flux>
void diagonal_pentadiagonal::solver<Flux>::resize(int ni, int nj) {
  const auto m = static_cast<std::size_t>(std::max(ni, nj));
  if constexpr (on_lanes) {  // only the path in use gets work arrays
    lane_u_.resize(m), lane_ck_.resize(m), lane_rows_.resize(m);
    kept_frames_.resize(static_cast<std::size_t>(nj));
  } else
    for (auto* v : {&lambda_, &a_, &b_, &c_, &d_, &e_, &r_}) v->resize(m);
}

template <class Flux>
void diagonal_pentadiagonal::solver<Flux>::solve(const implicit_system<Flux>& sys, structured_field<state_type>& rhs) {
  if constexpr (on_lanes) solve_on_lanes(sys, rhs);
  else solve_one_line_at_a_time(sys, rhs);
}

}  // namespace tdflutter::adi
