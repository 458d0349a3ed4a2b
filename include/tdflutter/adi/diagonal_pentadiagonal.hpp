#pragma once
/// \file diagonal_pentadiagonal.hpp  Pulliam–Chaussee (1981) diagonalized ADI sweep: scalar
///                                   pentadiagonal systems in characteristic variables.

// First: this header's unit in tests/compile then checks it alone as well.
#include "tdflutter/flux/dissipation.hpp"

#include <Eigen/Core>
#include <algorithm>
#include <cstring>
#include <utility>
#include <vector>

#include "tdflutter/adi/implicit_system.hpp"
#include "tdflutter/adi/pentadiagonal.hpp"
#include "tdflutter/adi/state_update.hpp"
#include "tdflutter/core/lanes.hpp"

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
    using pack = lanes_t<lanes>;
    static constexpr bool on_lanes =
        flux::has_lane_characteristics<Flux> && Flux::dim == 2 &&
        requires(const pack* v, pack t, pack* out) { std::declval<const Flux&>().characteristics_of(v, v, t).to_characteristic(v, out); };
    static constexpr bool updates_on_lanes = on_lanes && state_update<Flux>::on_lanes;

   public:
    static constexpr int n = Flux::nvars;
    using state_type = typename Flux::state_type;
    using array_type = Eigen::Array<double, n, 1>;

    void resize(int ni, int nj);
    /// Overwrites rhs at the interior nodes with Δq of [ξ factor][η factor] Δq = rhs.
    void solve(const implicit_system<Flux>& sys, structured_field<state_type>& rhs);
    /// solve, and q ← q + Δq by `update` as the η sweep stores Δq (rhs is left with the ξ
    /// sweep's solution): the update's pass over memory is gone. `rows` forms each pack's rows of
    /// rhs just before the ξ sweep reads them (from the cache, then). Offered on the lane path;
    /// elsewhere the solver updates in a pass of its own.
    void solve_and_update(const implicit_system<Flux>& sys, structured_field<state_type>& rhs, state_update<Flux>& update,
                          row_former rows)
      requires(updates_on_lanes);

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

    // ---- The lane path: 8 lines side by side, the frames of 8 nodes at once (on_lanes) ----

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
    /// put(node, stride, lanes in use, Δq) takes the η sweep's solution (the ξ sweep's goes into
    /// rhs).
    template <class Put>
    void solve_on_lanes(const implicit_system<Flux>& sys, structured_field<state_type>& rhs, Put&& put, row_former rows = {}) {
      const int ni = sys.grid.ni(), nj = sys.grid.nj();
      sweep_on_lanes(
          sys, rhs, nj - 2, [&](int m) { return line::xi_line(sys.grid, m + 1); },
          [&](int m, int real) { rows(m + 1, m + real); },
          [](int, int, std::ptrdiff_t, int, const lane_frame& xi, const pack (&v)[n], pack (&w)[n]) {
            xi.to_characteristic(v, w);
          },
          [](int, const pack (&v)[n], pack (&w)[n]) { std::memcpy(w, v, sizeof w); }, store_into(rhs));
      sweep_on_lanes(
          sys, rhs, ni - 2, [&](int m) { return line::eta_line(sys.grid, m + 1); }, [](int, int) {},
          [&](int k, int flat, std::ptrdiff_t s, int real, const lane_frame& eta, const pack (&v)[n], pack (&w)[n]) {
            pack u[n];
            xi_frame_like(sys, eta, flat, s, real).from_characteristic(v, u);
            eta.to_characteristic(u, w);
            kept_frames_[k] = eta;
          },
          [&](int k, const pack (&v)[n], pack (&w)[n]) { kept_frames_[k].from_characteristic(v, w); }, put);
    }
    /// A put that writes the solution into f.
    static auto store_into(structured_field<state_type>& f) {
      return [&f](int node, std::ptrdiff_t s, int real, const pack (&w)[n]) {
        lanes::store_records_strided<lanes, n>(record(f, node), s, w, real);
      };
    }

    /// The ξ frame of the nodes whose η frame is `eta`, for from_characteristic (its one use):
    /// turned from it where the flux's frame can be (the state's part, with its square root and
    /// divisions, is the same), else formed anew. from_characteristic reads the face's direction
    /// but not its eigenvalues, so the turned frame's U omits the grid speed ξ_t, and the η
    /// sweep does not stream that field (1000 × 100: −3.5 %, bench/RESULTS.md).
    static lane_frame xi_frame_like(const implicit_system<Flux>& sys, const lane_frame& eta, int first, std::ptrdiff_t s,
                                    int count) {
      if constexpr (requires(const pack* p, pack t) { eta.facing(p, t); }) {
        const auto& g = sys.grid;
        const pack normal[2] = {lanes::load_strided<lanes>(g.xi_x().data() + first, s, count),
                                lanes::load_strided<lanes>(g.xi_y().data() + first, s, count)};
        return eta.facing(normal, pack{});
      } else {
        return frame_at(sys, direction::xi, first, s, count);
      }
    }

    /// The `count` lines line_of(0 … count − 1), `lanes` at a time: at each node the frame of the
    /// line's direction gives the eigenvalues, and load(k, node, stride, lanes in use, frame, rhs,
    /// out) the systems' right-hand sides; rows from row_of; store(k, solution, out) the node's
    /// Δq, which put(node, stride, lanes in use, Δq) takes; before_pack(m, lanes in use) runs
    /// before a pack's lines are read. Two passes along a pack of lines: forward, each node's
    /// frame and load, and the row of the node behind it (whose eigenvalues need this node's)
    /// built and reduced at once; backward, the solution, its store and put. Only what the
    /// back-substitution reads is kept per row (reduced_row: 704 bytes, so a 1000-node line's
    /// rows fit in the 1 MB L2), where the rows were assembled whole and then reduced and solved
    /// in four passes more.
    template <class LineOf, class BeforePack, class Load, class Store, class Put>
    void sweep_on_lanes(const implicit_system<Flux>& sys, structured_field<state_type>& rhs, int count, LineOf&& line_of,
                        BeforePack&& before_pack, Load&& load, Store&& store, Put&& put) {
      for (int m = 0; m < count; m += lanes) {
        const int real = std::min(lanes, count - m);
        before_pack(m, real);
        const line lead = line_of(m);
        const std::ptrdiff_t s = real > 1 ? line_of(m + 1).first - lead.first : 0;
        const auto& second = second_difference(sys, lead);
        const auto& fourth = fourth_difference(sys, lead);
        const auto lanes_of = [&](const structured_field<double>& f, int k) {
          return lanes::load_strided<lanes>(f.data() + lead.at(k), s, real);
        };
        const int unknowns = lead.length - 2;
        // U and c|k| two nodes and one node behind; the right-hand side one node behind; the face
        // coefficients behind that node (those ahead of the node before it: one gather each).
        pack u_two_behind{}, ck_two_behind{}, u_behind{}, ck_behind{};
        pack rhs_behind[n] = {}, rhs_here[n] = {};
        pack second_behind = lanes_of(second, 0), fourth_behind = lanes_of(fourth, 0);
        const bool xi = lead.along == direction::xi;
        const node_prefetch<Flux> prefetch(sys, rhs, lead, s, real);
        for (int k = 0; k < lead.length; ++k) {
          if (xi && k + prefetch_distance < lead.length) prefetch(k + prefetch_distance);
          const auto frame = frame_at(sys, lead.along, lead.at(k), s, real);
          if (k >= 1 && k <= unknowns) {
            pack v[n];
            lanes::load_records_strided<lanes, n>(record(rhs, lead.at(k)), s, real, v);
            load(k, lead.at(k), s, real, frame, v, rhs_here);
          }
          if (k >= 2) {
            const int r = k - 2;  // the row of node k − 1
            const pack s_r = lanes_of(sys.scale, k - 1), second_ahead = lanes_of(second, k - 1),
                       fourth_ahead = lanes_of(fourth, k - 1);
            const auto terms = row_of<pack>(r, unknowns, s_r, second_behind, second_ahead, fourth_behind, fourth_ahead);
            second_behind = second_ahead, fourth_behind = fourth_ahead;
            const pack half = 0.5 * s_r;
            const pack before[systems] = {u_two_behind, u_two_behind + ck_two_behind, u_two_behind - ck_two_behind};
            const pack after[systems] = {frame.big_u, frame.big_u + frame.ck, frame.big_u - frame.ck};
            pack b[systems], c[systems], d[systems];
            for (int y = 0; y < systems; ++y) {
              b[y] = -half * before[y] - terms.b;
              c[y] = terms.c;
              d[y] = half * after[y] - terms.d;
            }
            reduce_row(r, unknowns, terms.a, terms.e, b, c, d, rhs_behind);
          }
          u_two_behind = u_behind, ck_two_behind = ck_behind;
          u_behind = frame.big_u, ck_behind = frame.ck;
          std::memcpy(rhs_behind, rhs_here, sizeof rhs_behind);
        }
        for (int r = unknowns - 1; r >= 0; --r) {
          back_substitute(r, unknowns);
          pack w[n];
          store(r + 1, reduced_rows_[r].r, w);
          put(lead.at(r + 1), s, real, w);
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
    /// A row after the forward elimination: what the back-substitution needs (e is not reduced).
    struct reduced_row {
      pack e, d[systems], inverse_pivot[systems], r[n];
    };
    /// Row r of `count` (a, e and each system's b, c, d; right-hand sides rhs) reduced by the two
    /// rows before it, into reduced_rows_[r].
    void reduce_row(int r, int count, pack a, pack e, pack (&b)[systems], pack (&c)[systems], pack (&d)[systems],
                    const pack (&rhs)[n]) {
      reduced_row& out = reduced_rows_[r];
      std::memcpy(out.r, rhs, sizeof out.r);
      for (int y = 0; y < systems; ++y) {
        if (r >= 2) {
          const reduced_row& two_back = reduced_rows_[r - 2];
          const pack m = a * two_back.inverse_pivot[y];
          b[y] -= m * two_back.d[y];
          c[y] -= m * two_back.e;
          for (int v = 0; v < n; ++v)
            if (system_of(v) == y) out.r[v] -= m * two_back.r[v];
        }
        if (r >= 1) {
          const reduced_row& back = reduced_rows_[r - 1];
          const pack m = b[y] * back.inverse_pivot[y];
          c[y] -= m * back.d[y];
          if (r + 1 < count) d[y] -= m * back.e;
          for (int v = 0; v < n; ++v)
            if (system_of(v) == y) out.r[v] -= m * back.r[v];
        }
        out.inverse_pivot[y] = 1.0 / c[y];
        out.d[y] = d[y];
      }
      out.e = e;
    }
    /// Row r's solution, from the solutions of the rows after it (every component at once).
    void back_substitute(int r, int count) {
      reduced_row& row = reduced_rows_[r];
      for (int v = 0; v < n; ++v) {
        const int y = system_of(v);
        if (r == count - 1) row.r[v] *= row.inverse_pivot[y];
        else if (r == count - 2) row.r[v] = (row.r[v] - row.d[y] * reduced_rows_[r + 1].r[v]) * row.inverse_pivot[y];
        else
          row.r[v] = (row.r[v] - row.d[y] * reduced_rows_[r + 1].r[v] - row.e * reduced_rows_[r + 2].r[v]) * row.inverse_pivot[y];
      }
    }

    std::vector<array_type> lambda_, a_, b_, c_, d_, e_, r_;
    std::vector<reduced_row> reduced_rows_;  ///< a lane pack's rows, from the forward pass to the backward
    std::vector<lane_frame> kept_frames_;  ///< the η sweep's frames along its lines, from load to store
  };
};

// The entry points, out of the class so that an `extern template` (adi/instances.hpp) keeps the
// sweep out of the translation units of every solver type.
template <class Flux>
void diagonal_pentadiagonal::solver<Flux>::resize(int ni, int nj) {
  const auto m = static_cast<std::size_t>(std::max(ni, nj));
  if constexpr (on_lanes) {  // only the path in use gets work arrays
    reduced_rows_.resize(m);
    kept_frames_.resize(static_cast<std::size_t>(nj));
  } else
    for (auto* v : {&lambda_, &a_, &b_, &c_, &d_, &e_, &r_}) v->resize(m);
}

template <class Flux>
void diagonal_pentadiagonal::solver<Flux>::solve(const implicit_system<Flux>& sys, structured_field<state_type>& rhs) {
  if constexpr (on_lanes) solve_on_lanes(sys, rhs, store_into(rhs));
  else solve_one_line_at_a_time(sys, rhs);
}

template <class Flux>
void diagonal_pentadiagonal::solver<Flux>::solve_and_update(const implicit_system<Flux>& sys, structured_field<state_type>& rhs,
                                                            state_update<Flux>& update, row_former rows)
  requires(updates_on_lanes)
{
  // The η lines of a pack are adjacent (s = 1): their q records are one contiguous run, read
  // for the frames in the forward pass and still in cache in the backward one.
  solve_on_lanes(
      sys, rhs, [&](int node, std::ptrdiff_t s, int real, const pack (&dq)[n]) { update.add_lanes(node, s, real, dq); }, rows);
}

}  // namespace tdflutter::adi
