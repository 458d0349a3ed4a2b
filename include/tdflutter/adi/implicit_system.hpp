#pragma once
/// \file implicit_system.hpp  What an ADI sweep needs to know about the current iterate.

#include <algorithm>
#include <array>

#include "tdflutter/core/lanes.hpp"
#include "tdflutter/core/structured_field.hpp"
#include "tdflutter/grid/curvilinear_grid.hpp"

namespace tdflutter::adi {

/// The factored operator [I + s δ_ξ(Â·) − s ∇_ξ D_ξ][I + s δ_η(B̂·) − s ∇_η D_η] of one
/// iterate, in the form the sweeps read: the state q at every node, the grid (metrics), the
/// per-node scaling s = Δτ/(a₀ V) and the face dissipation coefficients λ̄ε₂, λ̄ε₄ (face i+½
/// stored at node i for ξ, face j+½ at node j for η). Boundary nodes carry Δq = 0: boundary
/// conditions are applied explicitly after each update (the paper's treatment).
template <class Flux>
struct implicit_system {
  using state_type = typename Flux::state_type;
  const Flux& flux;
  const grid::curvilinear_grid& grid;
  const structured_field<state_type>& q;
  const structured_field<double>& scale;
  const structured_field<double>& second_xi;
  const structured_field<double>& fourth_xi;
  const structured_field<double>& second_eta;
  const structured_field<double>& fourth_eta;
  double implicit_second;  ///< multiplier of λ̄ε₄ in a tridiagonal implicit operator
};

/// The right-hand side's rows formed on demand: rows(first, last) fills rhs (and s) at the interior
/// nodes of grid rows first … last. A ξ sweep that takes one forms each pack's rows just before
/// it reads them, so they come from the cache; none (form == nullptr) means rhs is formed.
struct row_former {
  void (*form)(const void* context, int first, int last) = nullptr;
  const void* context = nullptr;
  void operator()(int first, int last) const {
    if (form) form(context, first, last);
  }
};

enum class direction { xi, eta };

/// One grid line, so that one routine serves ξ-lines (stride 1) and η-lines (stride ni).
struct line {
  direction along;
  int first;   ///< flat index of node 0 of the line
  int stride;  ///< flat-index step between consecutive nodes
  int length;  ///< nodes on the line, boundary nodes included

  [[nodiscard]] static line xi_line(const grid::curvilinear_grid& g, int j) { return {direction::xi, g.ni() * j, 1, g.ni()}; }
  [[nodiscard]] static line eta_line(const grid::curvilinear_grid& g, int i) { return {direction::eta, i, g.ni(), g.nj()}; }
  [[nodiscard]] int at(int k) const { return first + stride * k; }
  /// The metric-weighted face of node k in the line's own direction.
  [[nodiscard]] tdflutter::face<2> face(const grid::curvilinear_grid& g, int k) const {
    return along == direction::xi ? g.xi_face(at(k)) : g.eta_face(at(k));
  }
};

/// The face dissipation coefficients of the system in a line's direction.
template <class Flux>
[[nodiscard]] const structured_field<double>& second_difference(const implicit_system<Flux>& s, const line& l) {
  return l.along == direction::xi ? s.second_xi : s.second_eta;
}
template <class Flux>
[[nodiscard]] const structured_field<double>& fourth_difference(const implicit_system<Flux>& s, const line& l) {
  return l.along == direction::xi ? s.fourth_xi : s.fourth_eta;
}

/// The six scalar fields a sweep reads at a node of a line in l's direction: the face metrics
/// (normal x, normal y, grid speed), the scale and the two dissipation coefficients, in the order
/// of line_fields::field.
template <class Flux>
[[nodiscard]] std::array<const double*, 6> sweep_scalar_fields(const implicit_system<Flux>& s, const line& l) {
  const bool xi = l.along == direction::xi;
  const auto& g = s.grid;
  return {(xi ? g.xi_x() : g.eta_x()).data(), (xi ? g.xi_y() : g.eta_y()).data(), (xi ? g.xi_t() : g.eta_t()).data(),
          s.scale.data(),                     second_difference(s, l).data(),     fourth_difference(s, l).data()};
}

/// The nodes a ξ sweep asks for ahead of its loads (2 and 8 gained less; bench/RESULTS.md).
inline constexpr int prefetch_distance = 4;

/// Requests the cache lines of node k of `count` lines `stride` nodes apart, led by l: the fields
/// a sweep reads there (q, rhs, the face metrics of l's direction, the scale, the dissipation
/// coefficients). Along ξ a pack's lines are grid rows ni nodes apart, a stream per line and field,
/// 64 for eight lines, more than the hardware prefetchers follow; along η the lines are adjacent
/// and requests of our own changed nothing, so the sweeps use this on ξ only. Its gain at
/// 1000 × 100 was 6–9 % in one set of interleaved runs and 0–1 % in others; it never cost.
/// Made once per pack of lines: the field pointers are chosen once, not per node.
template <class Flux>
class node_prefetch {
 public:
  node_prefetch(const implicit_system<Flux>& s, const structured_field<typename Flux::state_type>& rhs, const line& l,
                std::ptrdiff_t stride, int count)
      : l_(l), stride_(stride), count_(count), q_(s.q.data()->data()), rhs_(rhs.data()->data()),
        fields_(sweep_scalar_fields(s, l)) {}
  void operator()(int k) const {
    constexpr int n = Flux::nvars;
    const int at = l_.at(k);
    lanes::prefetch_strided<n>(q_ + std::ptrdiff_t{n} * at, stride_, count_);
    lanes::prefetch_strided<n>(rhs_ + std::ptrdiff_t{n} * at, stride_, count_);
    for (const double* f : fields_) lanes::prefetch_strided<1>(f + at, stride_, count_);
  }

 private:
  line l_;
  std::ptrdiff_t stride_;
  int count_;
  const double* q_;
  const double* rhs_;
  std::array<const double*, 6> fields_;
};

/// The six scalar fields a sweep reads at node k of a pack of `count` lines `stride` nodes apart,
/// led by `lead` (the face metrics of the lead's direction, the scale, the dissipation
/// coefficients), as packs. Along η the lanes are adjacent nodes and each pack is one load. Along
/// ξ they are grid rows ni apart, and a pack is eight scalars from eight rows: those are gathered
/// `chunk` nodes at a time, field by field, by 8 × 8 transposes (lanes::load_columns: 8 loads and
/// 24 permutes for 8 nodes, where the strided loads are 64 broadcasts interleaved with the
/// recursion), into two alternating buffers. Reads must advance along the line: after node k,
/// only nodes ≥ k − 1 (the buffer of the chunk before k's is still there).
/// The block sweep reads through this: −6 … −11 % per step at 1000 × 100, the same on small
/// grids. The diagonal sweep does not: there it cost 1–3 % on small grids and its gain at 1000 ×
/// 100 did not stand out of this VM's drift (bench/RESULTS.md).
template <class Flux, int W>
class line_fields {
 public:
  enum field { normal_x, normal_y, speed, scale, second, fourth };
  static constexpr int fields = 6, chunk = 32;

  void begin(const implicit_system<Flux>& s, const line& lead, std::ptrdiff_t stride, int count) {
    field_ = sweep_scalar_fields(s, lead);
    lead_ = lead, stride_ = stride, count_ = count;
    gathered_ = lead.along == direction::xi && stride != 1;
    end_ = 0;
  }
  [[nodiscard, gnu::always_inline]] lanes_t<W> operator()(field f, int k) {
    if (!gathered_) return lanes::load_strided<W>(field_[f] + lead_.at(k), stride_, count_);
    while (k >= end_) gather_next();
    return buffer_[(k / chunk) & 1][f][k % chunk];
  }

 private:
  [[gnu::noinline]] void gather_next() {
    const int first = end_, nodes = std::min(chunk, lead_.length - first);
    auto& to = buffer_[(first / chunk) & 1];
    for (int f = 0; f < fields; ++f) {
      int k = 0;
      if constexpr (W == 8)
        for (; k + 8 <= nodes; k += 8)
          lanes::load_columns<8>(field_[f] + lead_.at(first + k), stride_, count_, &to[f][k]);
      for (; k < nodes; ++k) to[f][k] = lanes::load_strided<W>(field_[f] + lead_.at(first + k), stride_, count_);
    }
    end_ = first + chunk;
  }

  std::array<const double*, fields> field_{};
  line lead_{};
  std::ptrdiff_t stride_ = 1;
  int count_ = W;
  bool gathered_ = false;
  int end_ = 0;
  lanes_t<W> buffer_[2][fields][chunk];
};

}  // namespace tdflutter::adi
