#pragma once
/// \file supersonic_cascade.hpp  Linearized unsteady aerodynamics of a cascade of flat plates in
///                               supersonic axial flow with a supersonic leading-edge locus (the
///                               problem of Lane 1957 and Kielb & Ramsey 1989, derived here).
///
/// **The problem.** Flat plates of chord c = 2b at zero incidence in a uniform flow U along their
/// chords, Mach M > 1; stagger θ, gap g along the blade row. In coordinates along the chord (x, in
/// semichords, 0 at blade 0's leading edge) and normal to it (y), blade n lies on y = n h,
/// n d ≤ x ≤ n d + 2, with h = 2(g/c) cos θ and d = 2(g/c) sin θ. Each blade moves harmonically,
/// z_n(x, t) = Re{z(x − n d) e^{i(kt + nσ)}} (blade n leads blade 0 by nσ; k = k_b = ωb/U, t in
/// b/U): pitch nose-up α about x_a, z = −α(x − x_a), and plunge h₀ (positive down), z = −h₀. The
/// disturbance potential φ = Re{Φ e^{ikt}} obeys the convected wave equation
///   B²Φ_xx + 2ikM²Φ_x − k²M²Φ − Φ_yy = 0,  B² = M² − 1,
/// with Φ_y = w = ikz + z_x on both sides of every plate, and p′ = −ρU(ik + ∂_x)Φ.
///
/// **The solution.** Φ = e^{−iμx}ψ, μ = kM²/B², and Y = By turn it into the Klein–Gordon equation
/// ψ_xx − ψ_YY + λ²ψ = 0, λ = kM/B², whose disturbances run only downstream along Y = ±x. The
/// leading-edge locus is supersonic (B h > |d|): no leading edge lies in another blade's zone of
/// influence, so the channel between blade 0 (its upper side, Y = 0) and blade 1 (its lower side,
/// Y = H = Bh) holds waves from those two walls only — what leaves the channel beyond a trailing
/// edge passes the wake (continuous p and normal velocity) and reaches no blade. Writing the
/// channel's ψ as waves sent by source densities g_L on Y = 0 and g_U on Y = H,
///   ψ(x, Y) = −∫ g_L(ξ) J₀(λ√((x−ξ)² − Y²)) dξ − ∫ g_U(ξ) J₀(λ√((x−ξ)² − (H−Y)²)) dξ
/// (each over its wall up to the characteristic through (x, Y)), the wall conditions become a
/// march in x (everything on the right lies upstream by at least H):
///   g_L(x) = e^{iμx}w_L(x)/B + g_U(x − H) − λ²H ∫ g_U(ξ) K dξ,
///   g_U(x) = −e^{iμx}w_U(x)/B + g_L(x − H) − λ²H ∫ g_L(ξ) K dξ,   K = J₁(λs)/(λs), s = √((x−ξ)² − H²).
/// Blade 0's lower side is blade 1's lower side moved back by (d, h), with the phase e^{−iσ}
/// (quasi-periodicity). So blade 0's loads are exactly C₀ + C₊₁e^{iσ} + C₋₁e^{−iσ}: only the two
/// neighbours act on a blade (C_k, the effect of blade k's motion on blade 0).
///
/// **Numerics.** Every discontinuity of g (the waves of both leading edges and their
/// reflections, at x = 0, d, and + multiples of H) is a node; between them the march and the
/// integrals are piecewise linear in g with smooth kernels (tabulated in s², so no square roots
/// are taken), second order; two resolutions are extrapolated (Richardson), which the tests hold
/// to 1e-4 against an independent finite-difference solution (theory/potential_marching.hpp).
///
/// Loads as tdflutter's (docs/conventions.md): c_l along the normal to the chord (the +y side),
/// per ½ρU²c; c_m nose-up about x'/c, per ½ρU²c²; per radian of pitch or per unit h₀/b of plunge;
/// e^{+ikt}, so Im{c_m} > 0 of pitch feeds the motion (unstable).

#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <functional>
#include <numbers>
#include <string>
#include <vector>

#include "tdflutter/core/config.hpp"
#include "tdflutter/core/error.hpp"

namespace tdflutter::theory {

using complex = std::complex<double>;

/// A cascade of flat plates: Mach number along the chord, stagger, gap per chord.
struct flat_plate_cascade {
  double mach = 2.61;
  double stagger_deg = 28.0;
  double gap = 0.311;

  [[nodiscard]] double beta() const { return std::sqrt(mach * mach - 1.0); }
  /// Normal spacing h and streamwise offset d of the upper neighbour, in semichords.
  [[nodiscard]] double normal_spacing() const { return 2.0 * gap * std::cos(stagger_deg * std::numbers::pi / 180.0); }
  [[nodiscard]] double offset() const { return 2.0 * gap * std::sin(stagger_deg * std::numbers::pi / 180.0); }

  void validate() const {
    if (!(mach > 1.0)) throw invalid_input("theory: the Mach number " + std::to_string(mach) + " must be > 1");
    if (!(gap > 0.0)) throw invalid_input("theory: the gap g/c = " + std::to_string(gap) + " must be > 0");
    if (!(std::abs(stagger_deg) < 89.0)) throw invalid_input("theory: the stagger must lie within (-89, 89) deg");
    if (!(beta() * normal_spacing() > std::abs(offset())))
      throw invalid_input("theory: the leading-edge locus is subsonic (B h = " + std::to_string(beta() * normal_spacing()) +
                          " <= |d| = " + std::to_string(std::abs(offset())) +
                          "): the axial Mach number must exceed 1 for this theory");
  }
};

/// A blade's motion: pitch (per radian, nose-up, about x'/c = pivot) and plunge (per h/b,
/// positive down), complex amplitudes relative to e^{ikt}.
struct section_motion {
  complex pitch = 1.0;
  complex plunge = 0.0;
  double pivot = 0.3;  ///< x'/c of the pitch axis (also the moment's)
};

/// First-harmonic lift (normal to the chord) and moment (nose-up about the pivot).
struct load_coefficients {
  complex lift = 0.0, moment = 0.0;

  load_coefficients& operator+=(const load_coefficients& o) {
    lift += o.lift;
    moment += o.moment;
    return *this;
  }
  friend load_coefficients operator+(load_coefficients a, const load_coefficients& b) { return a += b; }
};

/// Blade 0's loads for one motion at one k_b, by the blade that moves: C_k (k = −1, 0, +1), and
/// summed for an interblade phase angle.
struct influence {
  double reduced_frequency = 0.0;
  std::array<load_coefficients, 3> by_blade;  ///< [0]: C₋₁, [1]: C₀, [2]: C₊₁

  [[nodiscard]] const load_coefficients& of(int k) const { return by_blade[static_cast<std::size_t>(k + 1)]; }
  /// c(σ) = Σ_k C_k e^{ikσ} (blade k leads blade 0 by kσ).
  [[nodiscard]] load_coefficients at(double sigma_rad) const {
    load_coefficients c;
    for (int k = -1; k <= 1; ++k) {
      const complex phase = std::polar(1.0, k * sigma_rad);
      c += {of(k).lift * phase, of(k).moment * phase};
    }
    return c;
  }
};

/// Richardson's limit of a second-order method from spacings h (fine) and 2h (coarse).
[[nodiscard]] TDFLUTTER_INLINE influence second_order_limit(const influence& fine, const influence& coarse)
#if TDFLUTTER_DEFINITIONS
{
  influence r = fine;
  for (std::size_t b = 0; b < 3; ++b) {
    r.by_blade[b].lift = (4.0 * fine.by_blade[b].lift - coarse.by_blade[b].lift) / 3.0;
    r.by_blade[b].moment = (4.0 * fine.by_blade[b].moment - coarse.by_blade[b].moment) / 3.0;
  }
  return r;
}
#else
;
#endif

/// Nodes per semichord of the finer of the two marches (the coarser has half as many).
struct theory_resolution {
  int nodes_per_semichord = 200;  // ~2e-6 of the extrapolated limit on the paper's flat plate, 18 ms a solve
  bool extrapolate = true;  ///< Richardson on the two marches (fourth order); false: the finer alone
};

namespace detail {

/// f(s²) on [0, q_max] by cubic Lagrange interpolation of a uniform table in q = s²: J₀(λ√q) and
/// J₁(λ√q)/(λ√q) are entire functions of q, so the table is smooth and no root is taken.
class kernel_table {
 public:
  kernel_table(std::function<double(double)> f, double q_max, int points) : step_(q_max / (points - 3)), values_(points + 1) {
    for (int n = 0; n <= points; ++n) values_[static_cast<std::size_t>(n)] = f((n - 1) * step_);
  }
  [[nodiscard]] double operator()(double q) const {
    const double t = q / step_ + 1.0;
    int n = static_cast<int>(t);
    n = std::clamp(n, 1, static_cast<int>(values_.size()) - 3);
    const double u = t - n;
    const double* v = values_.data() + n - 1;
    // Cubic through nodes n−1 … n+2 (u = 0 at node n).
    return v[1] + 0.5 * u * (v[2] - v[0] + u * (2.0 * v[0] - 5.0 * v[1] + 4.0 * v[2] - v[3] + u * (3.0 * (v[1] - v[2]) + v[3] - v[0])));
  }

 private:
  double step_;
  std::vector<double> values_;
};

/// One wall of the channel: piecewise-linear values on segments between discontinuities.
struct wall_function {
  std::vector<double> x;                    ///< nodes, ascending; a discontinuity appears as a repeated node
  std::vector<complex> value;               ///< at each node (the one-sided limit of its segment)
  [[nodiscard]] double begin() const { return x.front(); }
  [[nodiscard]] double end() const { return x.back(); }
  /// Value at `at` (0 outside the wall); at a repeated node, the limit from below (from_below)
  /// or from above.
  [[nodiscard]] complex operator()(double at, bool from_below = true) const;
};

/// Nodes on [a, b] with every point of `breaks` inside it doubled (left and right limits) and at
/// most `spacing` between nodes.
TDFLUTTER_INLINE std::vector<double> wall_nodes(double a, double b, std::vector<double> breaks, double spacing);

}  // namespace detail

/// The channel between blade 0's upper side and blade 1's lower side, solved for given wall
/// velocities w_L (blade 0, x ∈ [0, 2]) and w_U (blade 1, x ∈ [d, d + 2]): the pressure
/// coefficient on both walls (Cp per ½ρU², on each wall's nodes).
struct channel_solution {
  detail::wall_function lower_cp, upper_cp;
};

class supersonic_cascade {
 public:
  explicit supersonic_cascade(flat_plate_cascade c, theory_resolution r = {}) : c_(c), r_(r) { c_.validate(); }

  [[nodiscard]] const flat_plate_cascade& cascade() const { return c_; }

  /// The influence coefficients of one motion at k_b.
  [[nodiscard]] influence solve(double reduced_frequency, const section_motion& m) const;

  /// The channel for wall velocities w_L(x), w_U(x) at k_b, marched with `per_semichord` nodes.
  [[nodiscard]] channel_solution channel(double reduced_frequency, const std::function<complex(double)>& w_lower,
                                         const std::function<complex(double)>& w_upper, int per_semichord) const;

 private:
  [[nodiscard]] influence solve_at(double reduced_frequency, const section_motion& m, int per_semichord) const;
  flat_plate_cascade c_;
  theory_resolution r_;
};

// ---- definitions -------------------------------------------------------------------------------

namespace detail {

#if TDFLUTTER_DEFINITIONS
TDFLUTTER_INLINE complex wall_function::operator()(double at, bool from_below) const {
  // Points closer than `tie` are the same point: a break shifted by H and back differs from
  // itself in the last bits.
  constexpr double tie = 1e-11;
  if (x.empty() || at < x.front() - tie || at > x.back() + tie) return 0.0;
  // Outside the wall the value is 0: so is the limit from below at its first node, from above at its last.
  if ((from_below && at <= x.front() + tie) || (!from_below && at >= x.back() - tie)) return 0.0;
  if (from_below) {  // the first node ≥ at − tie ends the segment from below
    const std::size_t hi = static_cast<std::size_t>(std::lower_bound(x.begin(), x.end(), at - tie) - x.begin());
    if (x[hi] <= at + tie) return value[hi];
    const std::size_t lo = hi - 1;
    return value[lo] + (at - x[lo]) / (x[hi] - x[lo]) * (value[hi] - value[lo]);
  }
  // from above: the last node ≤ at + tie starts the segment
  const std::size_t lo = static_cast<std::size_t>(std::upper_bound(x.begin(), x.end(), at + tie) - x.begin()) - 1;
  if (x[lo] >= at - tie) return value[lo];
  const std::size_t hi = lo + 1;
  return value[lo] + (at - x[lo]) / (x[hi] - x[lo]) * (value[hi] - value[lo]);
}
#endif

TDFLUTTER_INLINE std::vector<double> wall_nodes(double a, double b, std::vector<double> breaks, double spacing)
#if TDFLUTTER_DEFINITIONS
{
  breaks.push_back(a);
  breaks.push_back(b);
  std::sort(breaks.begin(), breaks.end());
  std::vector<double> points;
  for (const double p : breaks)
    if (p >= a && p <= b && (points.empty() || p - points.back() > 1e-12)) points.push_back(p);
  std::vector<double> nodes;
  for (std::size_t n = 0; n + 1 < points.size(); ++n) {
    const int pieces = std::max(1, static_cast<int>(std::ceil((points[n + 1] - points[n]) / spacing - 1e-9)));
    for (int m = 0; m < pieces; ++m) nodes.push_back(points[n] + (points[n + 1] - points[n]) * m / pieces);
    nodes.push_back(points[n + 1]);  // exactly: the next segment starts at the same double
  }
  return nodes;  // interior break points appear twice (the end of one segment, the start of the next)
}
#else
;
#endif

}  // namespace detail

#if TDFLUTTER_DEFINITIONS
TDFLUTTER_INLINE channel_solution supersonic_cascade::channel(double k, const std::function<complex(double)>& w_lower,
                                                              const std::function<complex(double)>& w_upper, int per_semichord) const {
  const double b = c_.beta(), d = c_.offset(), big_h = b * c_.normal_spacing();
  const double m2 = c_.mach * c_.mach, mu = k * m2 / (b * b), lambda = k * c_.mach / (b * b);
  const complex i(0.0, 1.0);
  // Discontinuities: both leading and trailing edges, and what the waves carry across the
  // channel (each crossing adds H).
  std::vector<double> lower_breaks{0.0, 2.0}, upper_breaks{d, d + 2.0};
  for (int pass = 0; pass < 64; ++pass) {
    const std::size_t before = lower_breaks.size() + upper_breaks.size();
    for (const double p : std::vector<double>(upper_breaks))
      if (p + big_h > 0.0 && p + big_h < 2.0 &&
          std::none_of(lower_breaks.begin(), lower_breaks.end(), [&](double q) { return std::abs(q - p - big_h) < 1e-12; }))
        lower_breaks.push_back(p + big_h);
    for (const double p : std::vector<double>(lower_breaks))
      if (p + big_h > d && p + big_h < d + 2.0 &&
          std::none_of(upper_breaks.begin(), upper_breaks.end(), [&](double q) { return std::abs(q - p - big_h) < 1e-12; }))
        upper_breaks.push_back(p + big_h);
    if (lower_breaks.size() + upper_breaks.size() == before) break;
  }
  const double spacing = 1.0 / per_semichord;
  detail::wall_function g_lower{detail::wall_nodes(0.0, 2.0, lower_breaks, spacing), {}};
  detail::wall_function g_upper{detail::wall_nodes(d, d + 2.0, upper_breaks, spacing), {}};
  g_lower.value.assign(g_lower.x.size(), 0.0);
  g_upper.value.assign(g_upper.x.size(), 0.0);
  // Kernels in q = s²: J₀(λ√q) and J₁(λ√q)/(λ√q) (→ ½ as q → 0).
  const double reach = 2.0 + std::abs(d) + 2.0;
  const double q_max = reach * reach;
  // λ²Δq ≤ 0.01: the tables resolve J₀(λ√q) near q = 0 at any k (capped at 2e6 entries).
  const int table = static_cast<int>(std::clamp(q_max * lambda * lambda / 0.01, 4096.0, 2e6));
  // (The table's first node lies at q < 0: the analytic continuation, I₀ and I₁(z)/z.)
  const detail::kernel_table j0(
      [&](double q) {
        const double z = lambda * std::sqrt(std::abs(q));
        return q < 0.0 ? std::cyl_bessel_i(0.0, z) : std::cyl_bessel_j(0.0, z);
      },
      q_max, table);
  const detail::kernel_table k1(
      [&](double q) {
        const double z = lambda * std::sqrt(std::abs(q));
        if (z < 1e-6) return 0.5 + (q < 0.0 ? 1.0 : -1.0) * z * z / 16.0;
        return q < 0.0 ? std::cyl_bessel_i(1.0, z) / z : std::cyl_bessel_j(1.0, z) / z;
      },
      q_max, table);
  // ∫ over the other wall's nodes up to x − H of f(ξ)·kernel((x − ξ)² − H²), trapezoidal on its
  // piecewise-linear values (zero-length segments at discontinuities contribute nothing).
  const auto across = [&](const detail::wall_function& other, double x, const auto& kernel, const auto& weight) {
    complex sum = 0.0;
    const double top = x - big_h;
    for (std::size_t n = 0; n + 1 < other.x.size(); ++n) {
      const double a = other.x[n], e = std::min(other.x[n + 1], top);
      if (a >= top) break;
      if (e <= a) continue;
      const complex va = other.value[n], ve = other(e, true);
      const double qa = (x - a) * (x - a) - big_h * big_h, qe = (x - e) * (x - e) - big_h * big_h;
      sum += 0.5 * (e - a) * (va * kernel(std::max(qa, 0.0)) * weight(x, a) + ve * kernel(std::max(qe, 0.0)) * weight(x, e));
    }
    return sum;
  };
  const auto one = [](double, double) { return 1.0; };
  // The march: nodes of both walls in x order; a node needs the other wall up to x − H only.
  std::size_t nl = 0, nu = 0;
  while (nl < g_lower.x.size() || nu < g_upper.x.size()) {
    const bool lower_next = nu >= g_upper.x.size() || (nl < g_lower.x.size() && g_lower.x[nl] <= g_upper.x[nu]);
    if (lower_next) {
      const double x = g_lower.x[nl];
      const bool right_of_break = nl > 0 && g_lower.x[nl - 1] == x;
      const complex reflected = g_upper(x - big_h, !right_of_break) - lambda * lambda * big_h * across(g_upper, x, k1, one);
      g_lower.value[nl] = std::exp(i * mu * x) * w_lower(x) / b + reflected;
      ++nl;
    } else {
      const double x = g_upper.x[nu];
      const bool right_of_break = nu > 0 && g_upper.x[nu - 1] == x;
      const complex reflected = g_lower(x - big_h, !right_of_break) - lambda * lambda * big_h * across(g_lower, x, k1, one);
      g_upper.value[nu] = -std::exp(i * mu * x) * w_upper(x) / b + reflected;
      ++nu;
    }
  }
  // ψ and ψ_x on each wall, then Cp = −2e^{−iμx}(i(k − μ)ψ + ψ_x). The own wall's two integrals
  // (of J₀ for ψ, of λ²r·k1 for ψ_x) in one pass, each kernel once per node: a segment's end is
  // the next one's start (this march is most of the theory's time).
  struct own_integrals {
    complex psi = 0.0, psi_x = 0.0;
  };
  const auto own = [&](const detail::wall_function& g, std::size_t at, double x) {
    own_integrals sum;
    if (at == 0) return sum;
    const auto j0_at = [&](double xi) { return j0((x - xi) * (x - xi)); };
    const auto k1_at = [&](double xi) {
      const double r = x - xi;
      return lambda * lambda * r * k1(r * r);
    };
    double j0_a = j0_at(g.x[0]), k1_a = k1_at(g.x[0]);
    for (std::size_t n = 0; n < at; ++n) {
      const double a = g.x[n], e = g.x[n + 1];
      const double j0_e = j0_at(e), k1_e = k1_at(e);
      if (e > a) {
        sum.psi += 0.5 * (e - a) * (g.value[n] * j0_a + g.value[n + 1] * j0_e);
        sum.psi_x += 0.5 * (e - a) * (g.value[n] * k1_a + g.value[n + 1] * k1_e);
      }
      j0_a = j0_e;
      k1_a = k1_e;
    }
    return sum;
  };
  const auto cp_on = [&](const detail::wall_function& g, const detail::wall_function& other) {
    detail::wall_function cp{g.x, std::vector<complex>(g.x.size())};
    const auto dist = [](double x, double xi) { return x - xi; };
    for (std::size_t n = 0; n < g.x.size(); ++n) {
      const double x = g.x[n];
      const bool right_of_break = n > 0 && g.x[n - 1] == x;
      // The own wall's integral runs to this node: the segments before it (a right limit at a
      // repeated node has the same integral as its left one).
      const own_integrals on_own = own(g, n, x);
      const complex psi = -on_own.psi - across(other, x, j0, one);
      const complex psi_x = -g.value[n] + on_own.psi_x - other(x - big_h, !right_of_break) +
                            lambda * lambda * across(other, x, k1, dist);
      cp.value[n] = -2.0 * std::exp(-i * mu * x) * (i * (k - mu) * psi + psi_x);
    }
    return cp;
  };
  return {cp_on(g_lower, g_upper), cp_on(g_upper, g_lower)};
}

TDFLUTTER_INLINE influence supersonic_cascade::solve_at(double k, const section_motion& m, int per_semichord) const {
  const double d = c_.offset(), pivot = 2.0 * m.pivot;
  const complex i(0.0, 1.0);
  // w = ikz + z_x of z = −pitch (x − x_a) − plunge, on blade 0 in its own coordinate.
  const auto w = [&](double x) { return -m.pitch * (1.0 + i * k * (x - pivot)) - i * k * m.plunge; };
  const auto none = [](double) { return complex(0.0); };
  const auto own = channel(k, w, none, per_semichord);                                              // blade 0 moves
  const auto above = channel(k, none, [&](double x) { return w(x - d); }, per_semichord);           // blade 1 moves
  // c_l = ½∫ΔCp dx, c_m = −¼∫ΔCp (x − x_a) dx over the chord, ΔCp = Cp(lower side) − Cp(upper side).
  const auto loads = [&](const detail::wall_function& cp, double shift, double sign) {
    load_coefficients c;
    for (std::size_t n = 0; n + 1 < cp.x.size(); ++n) {
      const double a = cp.x[n] - shift, e = cp.x[n + 1] - shift, h = e - a;
      if (h <= 0.0) continue;
      const complex fa = cp.value[n], fe = cp.value[n + 1];
      c.lift += sign * 0.25 * h * (fa + fe);
      // ∫ f (x − x_a) over the segment with f linear, exactly: (h/2)[f_a((2a+e)/3 − x_a) + f_e((a+2e)/3 − x_a)].
      c.moment += -sign * 0.125 * h * (fa * ((2.0 * a + e) / 3.0 - pivot) + fe * ((a + 2.0 * e) / 3.0 - pivot));
    }
    return c;
  };
  influence r;
  r.reduced_frequency = k;
  r.by_blade[1] = loads(above.upper_cp, d, 1.0) + loads(own.lower_cp, 0.0, -1.0);  // C₀: own upper side, own lower side
  r.by_blade[2] = loads(above.lower_cp, 0.0, -1.0);                                      // C₊₁: blade 1 on blade 0's upper side
  r.by_blade[0] = loads(own.upper_cp, d, 1.0);                                           // C₋₁: blade −1 on blade 0's lower side
  return r;
}

TDFLUTTER_INLINE influence supersonic_cascade::solve(double k, const section_motion& m) const {
  if (!(k >= 0.0)) throw invalid_input("theory: k_b = " + std::to_string(k) + " must be >= 0");
  const int n = r_.nodes_per_semichord;
  const influence fine = solve_at(k, m, n);
  if (!r_.extrapolate) return fine;
  return second_order_limit(fine, solve_at(k, m, n / 2));
}
#endif

}  // namespace tdflutter::theory
