#pragma once
/// \file potential_marching.hpp  The linearized potential of the supersonic flat-plate cascade by a
///                               second, independent method: finite differences on a grid of
///                               characteristics, marched downstream (no Bessel kernels, no change
///                               of variables), to check theory/supersonic_cascade.hpp.
///
/// In α = x − By, β = x + By the equation B²Φ_xx + 2ikM²Φ_x − k²M²Φ − Φ_yy = 0 reads
///   Φ_αβ = −(2ikM²(Φ_α + Φ_β) − k²M²Φ)/(4B²),
/// and over any grid cell [α, α + Δα] × [β, β + Δβ]
///   Φ_N − Φ_W − Φ_E + Φ_S = ∫∫ Φ_αβ ≈ Δα Δβ · (right side at the cell's centre),
/// which gives the downstream corner N from S, W, E (second order; exact for k = 0). The channel
/// between blade 0 (Y = By = 0) and blade 1 (Y = H) is the band 0 ≤ β − α ≤ 2H. The α and β grids
/// are one set, periodic with period 2H, that contains every leading and trailing edge's α and β:
/// so both walls are grid diagonals, every edge is a node, and every wave front (an edge's
/// characteristic and its reflections) is a grid line — the solution is smooth inside every
/// cell. On a wall the node below it is the mirror of the one above, Φ(−Y) = Φ(Y) − 2Y w/B (the
/// Neumann condition Φ_y = w to third order). Upstream of both leading edges Φ = 0; beyond a
/// trailing edge the band's edge is open and its condition reaches no blade (`wake` lets a test
/// change it and see that nothing on the blades moves). Loads by parts, from Φ on the walls:
/// ∫Cp f dx = −2[ik∫Φ f dx + Φ f|ends − ∫Φ f′ dx].

#include <algorithm>
#include <cmath>
#include <complex>
#include <numbers>
#include <vector>

#include "tdflutter/theory/supersonic_cascade.hpp"
#include "tdflutter/core/config.hpp"

namespace tdflutter::theory {

/// What the open edge of the band beyond a trailing edge does (it must not matter).
enum class wake_condition { mirror, zero };

class potential_marching {
 public:
  potential_marching(flat_plate_cascade c, int nodes_per_semichord = 400, wake_condition wake = wake_condition::mirror)
      : c_(c), n_(nodes_per_semichord), wake_(wake) {
    c_.validate();
  }

  /// The influence coefficients of one motion at k_b (as supersonic_cascade::solve), with
  /// Richardson extrapolation of n and n/2 nodes per semichord.
  [[nodiscard]] influence solve(double k, const section_motion& m) const {
    return second_order_limit(solve_at(k, m, n_), solve_at(k, m, n_ / 2));
  }

  /// Φ on both walls of the channel for wall velocities w_L (blade 0) and w_U (blade 1).
  struct walls {
    std::vector<double> lower_x, upper_x;
    std::vector<complex> lower, upper;
  };
  [[nodiscard]] walls channel(double k, const std::function<complex(double)>& w_lower,
                              const std::function<complex(double)>& w_upper, int per_semichord) const;

 private:
  [[nodiscard]] influence solve_at(double k, const section_motion& m, int per_semichord) const;

  flat_plate_cascade c_;
  int n_;
  wake_condition wake_;
};

#if TDFLUTTER_DEFINITIONS
TDFLUTTER_INLINE potential_marching::walls potential_marching::channel(double k, const std::function<complex(double)>& w_lower,
                                                                       const std::function<complex(double)>& w_upper,
                                                                       int per_semichord) const {
  const double b = c_.beta(), d = c_.offset(), big_h = b * c_.normal_spacing(), period = 2.0 * big_h;
  const double m2 = c_.mach * c_.mach;
  const complex i(0.0, 1.0);
  // The residues (mod 2H) every grid must contain, then uniform points between them.
  const auto residue = [&](double v) { return v - period * std::floor(v / period); };
  std::vector<double> marks{0.0, residue(2.0), residue(d + big_h), residue(d + 2.0 + big_h)};
  std::sort(marks.begin(), marks.end());
  marks.push_back(period);
  std::vector<double> base;  // one period of the grid, [0, 2H)
  for (std::size_t n = 0; n + 1 < marks.size(); ++n) {
    if (marks[n + 1] - marks[n] < 1e-12) continue;
    const int pieces = std::max(1, static_cast<int>(std::ceil((marks[n + 1] - marks[n]) * per_semichord - 1e-9)));
    for (int p = 0; p < pieces; ++p) base.push_back(marks[n] + (marks[n + 1] - marks[n]) * p / pieces);
  }
  // The grid: periods covering α from −2H (the band upstream of x = 0 starts at α = −H) to beyond the last trailing edge.
  const double end = std::max(2.0, d + 2.0) + 1e-9;
  std::vector<double> grid;
  for (int p = -1;; ++p) {
    bool past = false;
    for (const double v : base) {
      const double g = p * period + v;
      if (g > end + period) {
        past = true;
        break;
      }
      grid.push_back(g);
    }
    if (past) break;
  }
  const int n = static_cast<int>(grid.size());
  const int per = static_cast<int>(base.size());  // nodes per period: β = α + 2H is index + per
  // Φ(α_a, β_b) on the band 0 ≤ b − a ≤ per (Y = 0 … H), stored by (a, b − a).
  std::vector<complex> phi(static_cast<std::size_t>(n) * static_cast<std::size_t>(per + 1), 0.0);
  const auto at = [&](int a, int bb) -> complex& { return phi[static_cast<std::size_t>(a) * (per + 1) + (bb - a)]; };
  const auto x_of = [&](int a, int bb) { return 0.5 * (grid[a] + grid[bb]); };
  const auto y_of = [&](int a, int bb) { return 0.5 * (grid[bb] - grid[a]); };
  const double lower_wall_end = 2.0, upper_wall_begin = d, upper_wall_end = d + 2.0;
  // The value at node (a, bb) that lies just outside the band: the mirror image in the wall.
  const auto outside = [&](int a, int bb) -> complex {
    if (bb < a) {  // below Y = 0: mirror of (bb, a)
      const double x = x_of(a, bb), y = y_of(bb, a);
      if (x < 0.0) return 0.0;
      if (x > lower_wall_end + 1e-12) return wake_ == wake_condition::zero ? complex(0.0) : at(bb, a);
      return at(bb, a) - 2.0 * y * w_lower(x) / b;
    }
    // above Y = H: the mirror of (a, bb) in β − α = 2H is (bb − per, a + per)
    const int ma = bb - per, mb = a + per;
    const double x = x_of(a, bb), y = y_of(ma, mb) - big_h;  // distance below the wall of the mirror node (≤ 0)
    if (x < upper_wall_begin) return 0.0;
    if (x > upper_wall_end + 1e-12) return wake_ == wake_condition::zero ? complex(0.0) : at(ma, mb);
    return at(ma, mb) + 2.0 * (-y) * w_upper(x) / b;
  };
  const auto value = [&](int a, int bb) -> complex {
    if (a < 0 || bb < 0 || a >= n || bb >= n) return 0.0;
    if (bb < a || bb - a > per) return outside(a, bb);
    return at(a, bb);
  };
  // March: N = (a+1, b+1) from S = (a, b), W = (a+1, b), E = (a, b+1), in increasing a + b.
  const double c_alpha_beta = 1.0 / (4.0 * b * b);
  for (int sum = 2; sum < 2 * n; ++sum)
    for (int a1 = std::max(1, sum - (n - 1)); a1 <= std::min(n - 1, sum - 1); ++a1) {
      const int b1 = sum - a1;
      if (b1 < a1 || b1 - a1 > per) continue;  // outside the band
      const int a = a1 - 1, bb = b1 - 1;
      const double da = grid[a1] - grid[a], db = grid[b1] - grid[bb];
      const complex s = value(a, bb), w = value(a1, bb), e = value(a, b1);
      // Centre values: Φ ≈ (S + W + E + N)/4, Φ_α ≈ (W − S + N − E)/(2Δα), Φ_β ≈ (E − S + N − W)/(2Δβ).
      // Φ_N − W − E + S = ΔαΔβ·(−c)[2ikM²(Φ_α + Φ_β) − k²M²Φ], solved for Φ_N.
      const complex gk = 2.0 * i * k * m2, kk = k * k * m2;
      const double area = da * db;
      const complex coef_n = 1.0 + area * c_alpha_beta * (gk * (1.0 / (2.0 * da) + 1.0 / (2.0 * db)) - kk * 0.25);
      const complex rest = w + e - s -
                           area * c_alpha_beta *
                               (gk * ((w - s - e) / (2.0 * da) + (e - s - w) / (2.0 * db)) - kk * 0.25 * (s + w + e));
      at(a1, b1) = rest / coef_n;
    }
  walls r;
  for (int a = 0; a < n; ++a) {
    const double x = grid[a];
    if (x >= -1e-12 && x <= lower_wall_end + 1e-12) r.lower_x.push_back(x), r.lower.push_back(at(a, a));
    if (a + per < n) {
      const double xu = x_of(a, a + per);
      if (xu >= upper_wall_begin - 1e-12 && xu <= upper_wall_end + 1e-12) r.upper_x.push_back(xu), r.upper.push_back(at(a, a + per));
    }
  }
  return r;
}

TDFLUTTER_INLINE influence potential_marching::solve_at(double k, const section_motion& m, int per_semichord) const {
  const double d = c_.offset(), pivot = 2.0 * m.pivot;
  const complex i(0.0, 1.0);
  const auto w = [&](double x) { return -m.pitch * (1.0 + i * k * (x - pivot)) - i * k * m.plunge; };
  const auto none = [](double) { return complex(0.0); };
  const auto own = channel(k, w, none, per_semichord);
  const auto above = channel(k, none, [&](double x) { return w(x - d); }, per_semichord);
  // ∫Cp dx and ∫Cp (x − x_a) dx over one wall by parts, Cp = −2(ikΦ + Φ_x), x shifted by `shift`.
  const auto loads = [&](const std::vector<double>& xs, const std::vector<complex>& phi, double shift, double sign) {
    complex i0 = 0.0, i1 = 0.0;  // ∫Φ, ∫Φ(x − x_a)
    for (std::size_t n = 0; n + 1 < xs.size(); ++n) {
      const double a = xs[n] - shift, e = xs[n + 1] - shift, h = e - a;
      i0 += 0.5 * h * (phi[n] + phi[n + 1]);
      i1 += 0.5 * h * (phi[n] * ((2.0 * a + e) / 3.0 - pivot) + phi[n + 1] * ((a + 2.0 * e) / 3.0 - pivot));
    }
    const double a = xs.front() - shift, e = xs.back() - shift;
    const complex cp0 = -2.0 * (i * k * i0 + phi.back() - phi.front());
    const complex cp1 = -2.0 * (i * k * i1 + phi.back() * (e - pivot) - phi.front() * (a - pivot) - i0);
    load_coefficients c;
    c.lift = sign * 0.5 * cp0;
    c.moment = -sign * 0.25 * cp1;
    return c;
  };
  influence r;
  r.reduced_frequency = k;
  r.by_blade[1] = loads(above.upper_x, above.upper, d, 1.0) + loads(own.lower_x, own.lower, 0.0, -1.0);
  r.by_blade[2] = loads(above.lower_x, above.lower, 0.0, -1.0);
  r.by_blade[0] = loads(own.upper_x, own.upper, d, 1.0);
  return r;
}
#endif

}  // namespace tdflutter::theory
