#pragma once
/// \file euler_solver.hpp  Unsteady 2-D Euler equations in strong conservation form on a moving
///                         curvilinear grid (paper eqs. 6–10), advanced by approximate factorization.

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <sstream>
#include <type_traits>
#include <utility>
#include <vector>

#include "tdflutter/adi/beam_warming.hpp"
#include "tdflutter/adi/concepts.hpp"
#include "tdflutter/adi/implicit_system.hpp"
#include "tdflutter/adi/numerics.hpp"
#include "tdflutter/adi/steady_convergence.hpp"
#include "tdflutter/bc/concepts.hpp"
#include "tdflutter/core/error.hpp"
#include "tdflutter/core/lanes.hpp"
#include "tdflutter/core/structured_field.hpp"
#include "tdflutter/flux/concepts.hpp"
#include "tdflutter/grid/curvilinear_grid.hpp"
#include "tdflutter/motion/concepts.hpp"
#include "tdflutter/motion/stationary.hpp"

namespace tdflutter {

/// Finite-difference Euler solver on one structured grid.
///
/// Spatial operator at an interior node (second-order central, plus dissipation):
///   R = ½(F̂_{i+1} − F̂_{i−1}) + ½(Ĝ_{j+1} − Ĝ_{j−1}) − ∇_ξ d_ξ − ∇_η d_η − V S,
/// with F̂, Ĝ the flux policy's fluxes through the node's metric-weighted ξ and η faces
/// (including grid speed), d the scalar dissipation of flux::scalar_dissipation and S an
/// optional source (manufactured solutions). Time: (a₀Vⁿ⁺¹qⁿ⁺¹ + a₁Vⁿqⁿ + a₂Vⁿ⁻¹qⁿ⁻¹)/Δτ + R(qⁿ⁺¹) = 0,
/// linearized and factored as in adi::beam_warming, optionally Newton-iterated.
///
/// Geometric conservation: on a moving grid the node volumes V are not taken from the new
/// positions but advanced by the discrete GCL
///   a₀Vⁿ⁺¹ + a₁Vⁿ + a₂Vⁿ⁻¹ = −Δτ [½(ξ̂_t,i+1 − ξ̂_t,i−1) + ½(η̂_t,j+1 − η̂_t,j−1)],
/// with grid velocities x_τ = (a₀xⁿ⁺¹ + a₁xⁿ + a₂xⁿ⁻¹)/Δτ (Thomas & Lombard 1979). A uniform flow
/// then has a zero update on any moving, deforming grid. V differs from the geometric 1/J of the
/// new positions by truncation error in space and time (central differences have no discrete
/// product rule), 5e-4 relative after one cycle of a 3 % deformation in the tests.
///
/// \tparam Flux model of `flux_policy` with dim == 2
/// \tparam Scheme an adi::beam_warming<Sweep, TimeScheme>
/// \tparam Conditions a bc::bc_set (model of `boundary_condition`)
/// \tparam Motion model of `mesh_motion`
template <class Flux, class Scheme, class Conditions, class Motion = motion::stationary>
class euler_solver {
  static_assert(flux_policy<Flux>, "euler_solver: Flux must model tdflutter::flux_policy");
  static_assert(Flux::dim == 2, "euler_solver: the solver is two-dimensional (Flux::dim == 2)");
  static_assert(mesh_motion<Motion>, "euler_solver: Motion must model tdflutter::mesh_motion");
  static_assert(dissipation_policy<typename Scheme::dissipation_type, Flux>,
                "euler_solver: Scheme::dissipation_type must model tdflutter::dissipation_policy");
  static_assert(sweep_policy<typename Scheme::sweep_type, Flux>,
                "euler_solver: Scheme::sweep_type must model tdflutter::sweep_policy");
  static_assert(time_scheme<typename Scheme::time_scheme>, "euler_solver: Scheme::time_scheme must model tdflutter::time_scheme");
  static_assert(boundary_condition<Conditions, Flux>, "euler_solver: Conditions must model tdflutter::boundary_condition");

 public:
  using flux_type = Flux;
  using state_type = typename Flux::state_type;
  using sweep_solver = typename Scheme::sweep_type::template solver<Flux>;
  using time_scheme_type = typename Scheme::time_scheme;
  using dissipation_type = typename Scheme::dissipation_type;

  euler_solver(grid::curvilinear_grid g, Flux flux, Conditions conditions, adi::numerics num = {}, Motion motion = {});
  // Copy, move and destruction are the members' (defaulted below, out of the class, so that an
  // `extern template` of a solver type keeps them out of every unit that moves or destroys a
  // solver: implicit, they were compiled in each, about 250 kB of code in 46 of this project's).
  // The moves are noexcept when the policies' are (the library's own members' always are).
  static constexpr bool nothrow_movable =
      std::is_nothrow_move_constructible_v<Flux> && std::is_nothrow_move_constructible_v<Conditions> &&
      std::is_nothrow_move_constructible_v<Motion> && std::is_nothrow_move_constructible_v<sweep_solver> &&
      std::is_nothrow_move_assignable_v<Flux> && std::is_nothrow_move_assignable_v<Conditions> &&
      std::is_nothrow_move_assignable_v<Motion> && std::is_nothrow_move_assignable_v<sweep_solver>;
  euler_solver(const euler_solver&);
  euler_solver(euler_solver&&) noexcept(nothrow_movable);
  euler_solver& operator=(const euler_solver&);
  euler_solver& operator=(euler_solver&&) noexcept(nothrow_movable);
  ~euler_solver();

  /// Sets every node to `uniform`, then applies the boundary conditions.
  void initialize(const state_type& uniform) {
    q_.fill(uniform);
    finish_initialization();
  }
  /// Sets every node from a field of the grid's size (e.g. a converged solution), then applies
  /// the boundary conditions.
  void initialize(const structured_field<state_type>& q) {
    if (q.ni() != grid_.ni() || q.nj() != grid_.nj())
      throw invalid_input("euler_solver::initialize: the state field does not have the grid's size");
    q_ = q;
    finish_initialization();
  }
  /// Sets node (i, j) to state_at(x, y), then applies the boundary conditions.
  template <class F>
  void initialize_with(F&& state_at) {
    for (int j = 0; j < grid_.nj(); ++j)
      for (int i = 0; i < grid_.ni(); ++i) q_(i, j) = state_at(grid_.x()(i, j), grid_.y()(i, j));
    finish_initialization();
  }

  /// A source S(x, y) per unit volume added to the equations (q_τ + F_x + G_y = S); set once.
  void set_source(structured_field<state_type> source) {
    if (source.ni() != grid_.ni() || source.nj() != grid_.nj())
      throw invalid_input("euler_solver::set_source: source field size differs from the grid");
    source_ = std::move(source);
  }

  /// Marks interior node (i, j) as set from outside the scheme (a ghost line filled by an
  /// interface exchange, an inlet node held by a boundary condition): its right-hand side is
  /// zero, so the factored operator sees Δq = 0 there and a converged iteration has R = 0 at
  /// every other node; it is neither updated nor counted in the residual norm.
  void hold(int i, int j) {
    if (i < 0 || j < 0 || i >= grid_.ni() || j >= grid_.nj()) throw invalid_input("euler_solver::hold: node outside the grid");
    if (held_.size() == 0) held_.resize(grid_.ni(), grid_.nj(), 0);
    held_(i, j) = 1;
  }
  [[nodiscard]] bool held(int i, int j) const { return held_.size() != 0 && held_(i, j) != 0; }
  [[nodiscard]] bool held(std::size_t flat) const { return held_.size() != 0 && held_[flat] != 0; }
  /// The held marks by flat index, or null where no node is held (for loops that test them).
  [[nodiscard]] const unsigned char* held_mask() const { return held_.size() != 0 ? held_.data() : nullptr; }

  /// One steady-state iteration with local time steps (Euler implicit in pseudo-time).
  /// Returns the L2 norm of the density residual R_ρ/V over the interior before the update.
  double iterate();

  /// Iterates until the density residual dropped by `orders` decades or `max_iterations`.
  steady_convergence converge(long max_iterations, double orders) {
    return converge_steady([this] { return iterate(); }, max_iterations, orders, "euler_solver");
  }

  /// One physical time step of size dtau: moves the grid (if the motion policy moves it),
  /// updates metrics and GCL volumes, then solves for qⁿ⁺¹ with the configured sub-iterations.
  /// Returns max|Δq| of the last sub-iteration.
  double advance(double dtau) {
    begin_step(dtau);
    double change = 0.0;
    for (int m = 0; m < numerics_.subiterations; ++m) {
      change = subiterate(dtau);
      if (change < numerics_.subiteration_tolerance) break;
    }
    end_step(dtau);
    return change;
  }

  /// advance() in its three parts, for a caller that exchanges data between sub-iterations (a
  /// passage group): begin_step moves the grid and shifts the time levels, each subiterate is
  /// one Newton sub-iteration towards qⁿ⁺¹ (returns max|Δq|), end_step closes the step.
  void begin_step(double dtau);
  double subiterate(double dtau);
  void end_step(double dtau) {
    tau_ += dtau;
    ++step_;
  }

  /// Everything a continued run depends on — q and positions at the three time levels, grid
  /// velocities, GCL volumes, τ and the step counters — into a checkpoint writer (io/checkpoint).
  /// Metrics and every work array are recomputed, so a loaded solver continues bit for bit.
  template <class Writer>
  void save(Writer& w) const {
    for (const auto* f : {&q_, &q_n_, &q_nm1_}) w.field(*f);
    for (const auto* f : {&volume_, &volume_n_, &volume_nm1_}) w.field(*f);
    for (const auto* a : {&grid_.x(), &grid_.y(), &grid_.x_velocity(), &grid_.y_velocity(), &x_n_, &y_n_, &x_nm1_, &y_nm1_})
      w.array(*a);
    w.value(tau_), w.value(step_), w.value(iteration_);
  }
  template <class Reader>
  void load(Reader& r) {
    for (auto* f : {&q_, &q_n_, &q_nm1_}) r.field(*f);
    for (auto* f : {&volume_, &volume_n_, &volume_nm1_}) r.field(*f);
    for (auto* a : {&grid_.x(), &grid_.y(), &grid_.x_velocity(), &grid_.y_velocity(), &x_n_, &y_n_, &x_nm1_, &y_nm1_})
      r.array(*a);
    tau_ = r.template value<double>(), step_ = r.template value<long>(), iteration_ = r.template value<long>();
    grid_.update_metrics();
  }

  /// The last completed time level (qⁿ and its node positions): what is left intact when an
  /// update to n+1 fails, for writing the last good state.
  [[nodiscard]] const structured_field<state_type>& previous_state() const { return q_n_; }
  [[nodiscard]] const Eigen::ArrayXXd& previous_x() const { return x_n_; }
  [[nodiscard]] const Eigen::ArrayXXd& previous_y() const { return y_n_; }

  [[nodiscard]] const grid::curvilinear_grid& grid() const { return grid_; }
  [[nodiscard]] const Flux& flux() const { return flux_; }
  [[nodiscard]] const structured_field<state_type>& state() const { return q_; }
  [[nodiscard]] structured_field<state_type>& state() { return q_; }
  /// Node volumes Vⁿ⁺¹ used in the time derivative (GCL-advanced on moving grids).
  [[nodiscard]] const structured_field<double>& volume() const { return volume_; }
  /// The spatial residual R of the last iterate() at interior nodes (an unsteady sub-iteration
  /// forms R in rhs, where it becomes the right-hand side).
  [[nodiscard]] const structured_field<state_type>& residual() const { return residual_; }
  [[nodiscard]] double pressure(int i, int j) const { return flux_.pressure(q_(i, j)); }
  [[nodiscard]] double tau() const { return tau_; }
  [[nodiscard]] long steps() const { return step_; }
  [[nodiscard]] const adi::numerics& numerics() const { return numerics_; }

 private:
  void finish_initialization() {
    conditions_.apply(q_, grid_, flux_);
    q_n_ = q_;
    q_nm1_ = q_;
  }

  void move_grid(double dtau, const adi::time_coefficients& a) {
    // The three levels of positions rotate without a copy: the motion writes every node's
    // position at τ (mesh_motion's contract) into the buffer that held xⁿ⁻¹ (copying xⁿ out of
    // the grid first was two passes over memory more per coordinate).
    x_nm1_.swap(x_n_);
    y_nm1_.swap(y_n_);
    x_n_.swap(grid_.x());
    y_n_.swap(grid_.y());
    mark_positions_unwritten();
    motion_.displace(grid_, tau_ + dtau);
    check_positions_written(tau_ + dtau);
    // A two-level scheme (a₂ = 0: Euler implicit, BDF2's first step) reads nothing of level
    // n−1: the term it would add is ±0, which changes no sum's value (at most an exact zero's sign).
    const bool two_levels = a.a2 == 0.0;
    node_rates(grid_.x(), x_n_, x_nm1_, grid_.x_velocity(), grid_.x_acceleration(), dtau, a, two_levels);
    node_rates(grid_.y(), y_n_, y_nm1_, grid_.y_velocity(), grid_.y_acceleration(), dtau, a, two_levels);
    grid_.update_metrics();
    // Vⁿ⁺¹ by the GCL, Vⁿ taken from the V it replaces in the same pass (a copy of the field
    // first was a pass more over memory); the edges keep their volumes.
    std::swap(volume_nm1_, volume_n_);
    const int ni = grid_.ni(), nj = grid_.nj();
    const double *x_t = grid_.xi_t().data(), *e_t = grid_.eta_t().data();
    double *__restrict v = volume_.data(), *__restrict v_n = volume_n_.data();
    const double* v_nm1 = volume_nm1_.data();
    const double a0 = a.a0, a1 = a.a1, a2 = a.a2;
    std::copy_n(v, ni, v_n);
    std::copy_n(v + (nj - 1) * ni, ni, v_n + (nj - 1) * ni);
    by_levels(two_levels, [&](auto with_level_nm1) {
      for (int j = 1; j < nj - 1; ++j) {
        v_n[j * ni] = v[j * ni];
        v_n[(j + 1) * ni - 1] = v[(j + 1) * ni - 1];
        for (int k = j * ni + 1; k < (j + 1) * ni - 1; ++k) {
          const double divergence = 0.5 * (x_t[k + 1] - x_t[k - 1]) + 0.5 * (e_t[k + ni] - e_t[k - ni]);
          const double now = v[k];
          v_n[k] = now;
          if constexpr (with_level_nm1) v[k] = (-a1 * now - a2 * v_nm1[k] - dtau * divergence) / a0;
          else v[k] = (-a1 * now - dtau * divergence) / a0;
        }
      }
    });
    if (const auto node = first_non_positive_volume()) {  // checked after the loop above, which then vectorizes
      const auto [i, j] = *node;
      std::ostringstream m;
      m << "euler_solver: the moving grid folded: GCL volume " << volume_(i, j) << " at node (" << i << ", " << j
        << ") at tau = " << tau_ + dtau;
      throw divergence_error(m.str());
    }
  }

  /// One coordinate's node velocities x_τ = (a₀xⁿ⁺¹ + a₁xⁿ + a₂xⁿ⁻¹)/Δτ and their change over
  /// the step, the nodes' acceleration (first order in Δτ: a wall condition multiplies it by the
  /// first spacing; kept out of checkpoints, the next step makes it), in one pass: as six array
  /// expressions they were six passes over memory, which on grids beyond the caches cost.
  /// Level n−1 is read only when the scheme has one (two_levels false).
  static void node_rates(const Eigen::ArrayXXd& x, const Eigen::ArrayXXd& x_n, const Eigen::ArrayXXd& x_nm1,
                         Eigen::ArrayXXd& velocity, Eigen::ArrayXXd& acceleration, double dtau, const adi::time_coefficients& a,
                         bool two_levels) {
    acceleration.resize(x.rows(), x.cols());  // sized on the first step only
    const double *p = x.data(), *p_n = x_n.data(), *p_nm1 = x_nm1.data();
    double *__restrict v = velocity.data(), *__restrict acc = acceleration.data();
    by_levels(two_levels, [&](auto with_level_nm1) {
      for (Eigen::Index k = 0, n = x.size(); k < n; ++k) {
        const double previous = v[k];
        if constexpr (with_level_nm1) v[k] = (a.a0 * p[k] + a.a1 * p_n[k] + a.a2 * p_nm1[k]) / dtau;
        else v[k] = (a.a0 * p[k] + a.a1 * p_n[k]) / dtau;
        acc[k] = -previous / dtau + v[k] / dtau;
      }
    });
  }

  /// Debug builds only (a pass over the positions): a motion that leaves nodes would move them
  /// back two levels, so the buffer it gets is NaN first and a node still NaN after is named.
  void mark_positions_unwritten() {
#ifndef NDEBUG
    grid_.x().setConstant(std::numeric_limits<double>::quiet_NaN());
    grid_.y().setConstant(std::numeric_limits<double>::quiet_NaN());
#endif
  }
  void check_positions_written([[maybe_unused]] double tau) const {
#ifndef NDEBUG
    for (int j = 0; j < grid_.nj(); ++j)
      for (int i = 0; i < grid_.ni(); ++i)
        if (std::isnan(grid_.x()(i, j)) || std::isnan(grid_.y()(i, j))) {
          std::ostringstream m;
          m << "euler_solver: the mesh motion left node (" << i << ", " << j << ") unwritten at tau = " << tau
            << " (displace must write every node: mesh_motion)";
          throw invalid_input(m.str());
        }
#endif
  }

  /// loop(std::true_type) when level n−1 enters (a₂ ≠ 0), else loop(std::false_type): the loops
  /// over nodes test the scheme's levels at compile time.
  template <class Loop>
  static void by_levels(bool two_levels, Loop&& loop) {
    if (two_levels) loop(std::false_type{});
    else loop(std::true_type{});
  }

  /// The first interior node whose volume V is not positive, if any.
  [[nodiscard]] std::optional<std::pair<int, int>> first_non_positive_volume() const {
    for (int j = 1; j < grid_.nj() - 1; ++j)
      for (int i = 1; i < grid_.ni() - 1; ++i)
        if (!(volume_(i, j) > 0.0)) return std::pair{i, j};
    return std::nullopt;
  }

  /// R at interior nodes, into `out`; also leaves the spectral radii and face dissipation
  /// coefficients (and p, for the pressure switch of the face-by-face path).
  void compute_spatial_residual(structured_field<state_type>& out) {
    const int ni = grid_.ni(), nj = grid_.nj();
    // Row j's central differences take F̂ of row j and Ĝ of rows j ± 1, so the node terms run one
    // row ahead of them into a ring of three rows, which stays in the cache: F̂ and Ĝ are not
    // grid-sized fields (64 bytes per node that a step neither streams nor keeps; bench/RESULTS.md).
    for (int j = 0; j < nj; ++j) {
      if constexpr (on_lanes) node_terms_of_row(j);
      else node_terms_by_node(j);
      if (j >= 2) central_differences_of_row(j - 1, out);
    }
    if constexpr (on_lanes) {
      for (int j = 1; j < nj - 1; ++j) add_xi_dissipation_on_lanes(j, out);
      for (int i = 1; i < ni - 1; i += lanes_per_group) add_eta_dissipation_on_lanes(i, std::min(lanes_per_group, ni - 1 - i), out);
    } else {
      for (int j = 1; j < nj - 1; ++j) add_line_dissipation(adi::line::xi_line(grid_, j), lambda_xi_, second_xi_, fourth_xi_, out);
      for (int i = 1; i < ni - 1; ++i) add_line_dissipation(adi::line::eta_line(grid_, i), lambda_eta_, second_eta_, fourth_eta_, out);
    }
    if (source_.size() != 0)
      for (int j = 1; j < nj - 1; ++j)
        for (int i = 1; i < ni - 1; ++i) out(i, j) -= volume_(i, j) * source_(i, j);
  }

  /// p, F̂, Ĝ (into row j's slot of the ring), λ_ξ, λ_η at the nodes of row j, one at a time.
  void node_terms_by_node(int j) {
    const auto& g = grid_;
    state_type *f_row = ring_slot(flux_xi_ring_, j), *g_row = ring_slot(flux_eta_ring_, j);
    for (int i = 0; i < g.ni(); ++i) {
      const state_type& q = q_(i, j);
      const auto fx = g.xi_face(i, j);
      const auto fe = g.eta_face(i, j);
      pressure_(i, j) = flux_.pressure(q);
      f_row[i] = flux_.flux(q, fx);
      g_row[i] = flux_.flux(q, fe);
      lambda_xi_(i, j) = flux_.spectral_radius(q, fx);
      lambda_eta_(i, j) = flux_.spectral_radius(q, fe);
    }
  }

  // ---- The lane path: the flux and a dissipation policy that evaluate packs of nodes/faces ----

  /// Nodes or faces evaluated at once (one per lane; 8 doubles fill an AVX-512 register). The
  /// face-by-face frame and limiter were 36 % of the step, bound by their chain of divisions and
  /// square roots; on packs they run side by side (bench/RESULTS.md).
  static constexpr int lanes_per_group = 8;
  static constexpr bool on_lanes = flux::has_lane_dissipation<dissipation_type, Flux> &&
                                   requires(const Flux& f, const lanes_t<lanes_per_group>* v, lanes_t<lanes_per_group> t,
                                            lanes_t<lanes_per_group>* out) {
                                     f.flux_of(v, v, t, out);
                                     f.spectral_radius_of(v, v, t);
                                   };
  using pack = lanes_t<lanes_per_group>;
  static constexpr int nv = Flux::nvars;
  [[nodiscard]] const double* node_data(int flat) const { return q_.data()->data() + static_cast<std::ptrdiff_t>(nv) * flat; }
  static double* record(structured_field<state_type>& f, int flat) { return f.data()->data() + static_cast<std::ptrdiff_t>(nv) * flat; }

  /// F̂, Ĝ (into row j's slot of the ring) and λ_ξ, λ_η at the nodes of row j, lanes_per_group
  /// consecutive nodes at a time. A row's last pack runs on into the next row (its F̂, Ĝ land in
  /// the slot's padding, its λ there are not stored), so only the grid's last nodes go one by
  /// one, with the same code on doubles. p is not kept: the limited policy has no switch.
  void node_terms_of_row(int j) {
    constexpr int W = lanes_per_group;
    const auto& g = grid_;
    const int ni = g.ni(), count = g.size(), first = j * ni, end = first + ni;
    const double *xx = g.xi_x().data(), *xy = g.xi_y().data(), *xt = g.xi_t().data();
    const double *ex = g.eta_x().data(), *ey = g.eta_y().data(), *et = g.eta_t().data();
    double *lambda_xi = lambda_xi_.data(), *lambda_eta = lambda_eta_.data();
    double* f_row = ring_slot(flux_xi_ring_, j)->data();
    double* g_row = ring_slot(flux_eta_ring_, j)->data();
    int k = first;
    for (; k < end && k + W <= count; k += W) {
      pack q[nv], f[nv];
      lanes::load_records<W, nv>(node_data(k), q);
      const pack xi_normal[2] = {lanes::load<W>(xx + k), lanes::load<W>(xy + k)}, xi_speed = lanes::load<W>(xt + k);
      const pack eta_normal[2] = {lanes::load<W>(ex + k), lanes::load<W>(ey + k)}, eta_speed = lanes::load<W>(et + k);
      flux_.flux_of(q, xi_normal, xi_speed, f);
      lanes::store_records<W, nv>(f_row + std::ptrdiff_t{nv} * (k - first), f);
      flux_.flux_of(q, eta_normal, eta_speed, f);
      lanes::store_records<W, nv>(g_row + std::ptrdiff_t{nv} * (k - first), f);
      lanes::store_first<W>(lambda_xi + k, flux_.spectral_radius_of(q, xi_normal, xi_speed), end - k);
      lanes::store_first<W>(lambda_eta + k, flux_.spectral_radius_of(q, eta_normal, eta_speed), end - k);
    }
    for (; k < end; ++k) {
      const double* q = node_data(k);
      const double xi_normal[2] = {xx[k], xy[k]}, eta_normal[2] = {ex[k], ey[k]};
      flux_.flux_of(q, xi_normal, xt[k], f_row + std::ptrdiff_t{nv} * (k - first));
      flux_.flux_of(q, eta_normal, et[k], g_row + std::ptrdiff_t{nv} * (k - first));
      lambda_xi[k] = flux_.spectral_radius_of(q, xi_normal, xt[k]);
      lambda_eta[k] = flux_.spectral_radius_of(q, eta_normal, et[k]);
    }
  }

  /// out = ½ (F̂_{i+1} − F̂_{i−1} + Ĝ_{j+1} − Ĝ_{j−1}) at the interior nodes of row j, from the ring.
  void central_differences_of_row(int j, structured_field<state_type>& out) {
    const int ni = grid_.ni();
    const state_type* f = ring_slot(flux_xi_ring_, j);
    const state_type *g_below = ring_slot(flux_eta_ring_, j - 1), *g_above = ring_slot(flux_eta_ring_, j + 1);
    state_type* r = out.data() + std::ptrdiff_t{j} * ni;
    for (int i = 1; i < ni - 1; ++i) r[i] = 0.5 * (f[i + 1] - f[i - 1] + g_above[i] - g_below[i]);
  }

  /// Row j's slot in a ring of three rows of node fluxes (ni rounded up to whole packs).
  static state_type* ring_slot(structured_field<state_type>& ring, int j) {
    return ring.data() + std::ptrdiff_t{j % 3} * ring.ni();
  }

  /// The implicit coefficients of `count` faces whose nodes are consecutive from `flat`.
  static void store_face_coefficients(const flux::lane_face_dissipation<Flux::dim, lanes_per_group>& r,
                                      structured_field<double>& second, structured_field<double>& fourth, int flat,
                                      int count) {
    lanes::store_first<lanes_per_group>(&second[flat], r.implicit_second, count);
    lanes::store_first<lanes_per_group>(&fourth[flat], r.implicit_fourth, count);
  }

  /// −∇_ξ d along ξ-line j, faces in groups of lanes_per_group along the line. Beyond the ends
  /// the state is extrapolated linearly (third difference → second), as in the face-by-face loop.
  void add_xi_dissipation_on_lanes(int j, structured_field<state_type>& out) {
    constexpr int W = lanes_per_group;
    const auto& g = grid_;
    const int ni = g.ni(), faces = ni - 1, row = j * ni;
    const double* line = node_data(row);
    const double *xx = g.xi_x().data() + row, *xy = g.xi_y().data() + row, *xt = g.xi_t().data() + row;
    const double* lam = lambda_xi_.data() + row;
    // Lanes at node −1 or ni: the extrapolation, at a row's two ends only, so out of line (left
    // to the inliner, this function was 9.1 kB in one unit and 17.7–19.1 kB in the others).
    const auto ghost = [&](pack (&q)[nv], int first) __attribute__((noinline)) {
      for (int w = 0; w < W; ++w) {
        const int k = first + w;
        if (k != -1 && k != ni) continue;
        const int end = k < 0 ? 0 : ni - 1, inner = k < 0 ? 1 : ni - 2;
        for (int a = 0; a < nv; ++a) q[a][w] = 2.0 * line[nv * end + a] - line[nv * inner + a];
      }
    };
    for (int f0 = 0; f0 < faces; f0 += W) {
      const int count = std::min(W, faces - f0);
      flux::lane_face_stencil<Flux::dim, W> s;
      lanes::load_records_clamped<W, nv>(line, f0 - 1, ni, s.q_m);
      lanes::load_records_clamped<W, nv>(line, f0, ni, s.q_0);
      lanes::load_records_clamped<W, nv>(line, f0 + 1, ni, s.q_1);
      lanes::load_records_clamped<W, nv>(line, f0 + 2, ni, s.q_2);
      if (f0 == 0) ghost(s.q_m, f0 - 1);
      if (f0 + W + 1 >= ni) ghost(s.q_2, f0 + 2);
      s.normal_0[0] = lanes::load_clamped<W>(xx, f0, ni), s.normal_1[0] = lanes::load_clamped<W>(xx, f0 + 1, ni);
      s.normal_0[1] = lanes::load_clamped<W>(xy, f0, ni), s.normal_1[1] = lanes::load_clamped<W>(xy, f0 + 1, ni);
      s.speed_0 = lanes::load_clamped<W>(xt, f0, ni), s.speed_1 = lanes::load_clamped<W>(xt, f0 + 1, ni);
      s.lambda_bar = 0.5 * (lanes::load_clamped<W>(lam, f0, ni) + lanes::load_clamped<W>(lam, f0 + 1, ni));
      const auto r = dissipation_type::apply_lanes(flux_, numerics_.dissipation, s);
      store_face_coefficients(r, second_xi_, fourth_xi_, row + f0, count);
      // Node k receives + d_{k−½}, then − d_{k+½} (the order of the face-by-face loop); only
      // interior nodes receive.
      if (f0 >= 1 && f0 + W <= ni - 2) {
        add_records<true>(out, row + f0 + 1, r.flux);
        add_records<false>(out, row + f0, r.flux);
      } else {
        for (int w = 0; w < count; ++w) {
          const int f = f0 + w;
          if (f + 1 <= ni - 2)
            for (int a = 0; a < nv; ++a) out[row + f + 1][a] += r.flux[a][w];
          if (f >= 1)
            for (int a = 0; a < nv; ++a) out[row + f][a] -= r.flux[a][w];
        }
      }
    }
  }

  /// out at the consecutive nodes flat, …, flat + count − 1 += d (Add) or −= d, lane w to node
  /// flat + w.
  template <bool Add>
  static void add_records(structured_field<state_type>& out, int flat, const pack (&d)[nv], int count = lanes_per_group) {
    if (count < lanes_per_group) {
      for (int w = 0; w < count; ++w)
        for (int a = 0; a < nv; ++a) out[flat + w][a] = Add ? out[flat + w][a] + d[a][w] : out[flat + w][a] - d[a][w];
      return;
    }
    pack r[nv];
    double* p = record(out, flat);
    lanes::load_records<lanes_per_group, nv>(p, r);
    for (int a = 0; a < nv; ++a) r[a] = Add ? r[a] + d[a] : r[a] - d[a];
    lanes::store_records<lanes_per_group, nv>(p, r);
  }

  /// −∇_η d along the η-lines i0 … i0 + count − 1 side by side (lane w = line i0 + w): their nodes
  /// at one j are consecutive in memory, so every stencil is whole-register loads.
  void add_eta_dissipation_on_lanes(int i0, int count, structured_field<state_type>& out) {
    constexpr int W = lanes_per_group;
    const auto& g = grid_;
    const int ni = g.ni(), nj = g.nj();
    // Beyond the ends (rows −1 and nj, twice per group of lines) the linear extrapolation, out of
    // line; inside, the load itself, in line. Left to the inliner, the choice moved with whatever
    // else the unit compiled: the same function was 9.7, 14.8 or 20.8 kB in different units, and
    // took a quarter longer than this form (bench/RESULTS.md, session q).
    const auto extrapolated_row = [&](int j, pack (&q)[nv]) __attribute__((noinline)) {
      const int end = j < 0 ? 0 : nj - 1, inner = j < 0 ? 1 : nj - 2;
      pack qe[nv], qi[nv];
      lanes::load_records_clamped<W, nv>(node_data(end * ni), i0, ni, qe);
      lanes::load_records_clamped<W, nv>(node_data(inner * ni), i0, ni, qi);
      for (int a = 0; a < nv; ++a) q[a] = 2.0 * qe[a] - qi[a];
    };
    const auto row_of = [&](int j, pack (&q)[nv]) __attribute__((always_inline)) {
      if (j < 0 || j >= nj) extrapolated_row(j, q);
      else lanes::load_records_clamped<W, nv>(node_data(j * ni), i0, ni, q);
    };
    const auto load_row = [&](const double* field, int j) { return lanes::load_clamped<W>(field + j * ni, i0, ni); };
    const double *ex = g.eta_x().data(), *ey = g.eta_y().data(), *et = g.eta_t().data();
    const double* lam = lambda_eta_.data();
    flux::lane_face_stencil<Flux::dim, W> s;
    row_of(-1, s.q_m);
    row_of(0, s.q_0);
    row_of(1, s.q_1);
    for (int j = 0; j < nj - 1; ++j) {
      row_of(j + 2, s.q_2);
      s.normal_0[0] = load_row(ex, j), s.normal_1[0] = load_row(ex, j + 1);
      s.normal_0[1] = load_row(ey, j), s.normal_1[1] = load_row(ey, j + 1);
      s.speed_0 = load_row(et, j), s.speed_1 = load_row(et, j + 1);
      s.lambda_bar = 0.5 * (load_row(lam, j) + load_row(lam, j + 1));
      const auto r = dissipation_type::apply_lanes(flux_, numerics_.dissipation, s);
      store_face_coefficients(r, second_eta_, fourth_eta_, j * ni + i0, count);
      if (j + 1 <= nj - 2) add_records<true>(out, (j + 1) * ni + i0, r.flux, count);
      if (j >= 1) add_records<false>(out, j * ni + i0, r.flux, count);
      for (int a = 0; a < nv; ++a) s.q_m[a] = s.q_0[a], s.q_0[a] = s.q_1[a], s.q_1[a] = s.q_2[a];
    }
  }

  /// Adds −∇d along one grid line, interior nodes only, one face at a time (with the pressure
  /// switch of the JST forms); stores λ̄ε₂, λ̄ε₄ per face.
  void add_line_dissipation(const adi::line& l, const structured_field<double>& lambda, structured_field<double>& second,
                            structured_field<double>& fourth, structured_field<state_type>& out) {
    const int n = l.length;
    const auto& d = numerics_.dissipation;
    for (int k = 1; k < n - 1; ++k)
      sensor_[k] = d.pressure_sensor(pressure_[l.at(k - 1)], pressure_[l.at(k)], pressure_[l.at(k + 1)]);
    sensor_[0] = sensor_[1];
    sensor_[n - 1] = sensor_[n - 2];
    for (int f = 0; f < n - 1; ++f) {
      const int i0 = l.at(f), i1 = l.at(f + 1);
      // Beyond the boundary the state is extrapolated linearly (third difference → second).
      const state_type qm = f > 0 ? q_[l.at(f - 1)] : state_type(2.0 * q_[i0] - q_[i1]);
      const state_type q2 = f + 2 < n ? q_[l.at(f + 2)] : state_type(2.0 * q_[i1] - q_[i0]);
      const auto [eps2, eps4] =
          d.face_coefficients(sensor_[std::max(f - 1, 0)], sensor_[f], sensor_[f + 1], sensor_[std::min(f + 2, n - 1)]);
      const auto face0 = l.face(grid_, f), face1 = l.face(grid_, f + 1);
      const flux::face_stencil<Flux> stencil{qm, q_[i0], q_[i1], q2, face0, face1, 0.5 * (lambda[i0] + lambda[i1]), eps2, eps4};
      const auto face_d = dissipation_type::apply(flux_, d, stencil);
      second[i0] = face_d.implicit_second;
      fourth[i0] = face_d.implicit_fourth;
      const state_type& flux_d = face_d.flux;
      if (f >= 1) out[i0] -= flux_d;
      if (f + 1 <= n - 2) out[i1] += flux_d;
    }
  }

  [[nodiscard]] double residual_norm() const {
    double sum = 0.0;
    long count = 0;
    const int ni = grid_.ni(), nj = grid_.nj();
    for (int j = 1; j < nj - 1; ++j)
      for (int i = 1; i < ni - 1; ++i) {
        if (held(i, j)) continue;
        const double r = residual_(i, j)[0] / volume_(i, j);
        sum += r * r;
        ++count;
      }
    return std::sqrt(sum / static_cast<double>(std::max(count, 1L)));
  }

  /// Sweeps, adds Δq at interior nodes (checking ρ > 0, p > 0), applies boundary conditions.
  /// A sweep that can adds Δq as it stores it (adi/state_update.hpp): one pass over memory fewer;
  /// `rows` forms rhs row by row (unsteady sub-iterations), each pack of rows just before the
  /// ξ sweep reads it where the sweep takes it, else all rows first.
  double solve_and_update(adi::row_former rows = {}) {
    const adi::implicit_system<Flux> sys{flux_,      grid_,       q_,          scale_,
                                         second_xi_, fourth_xi_,  second_eta_, fourth_eta_,
                                         numerics_.dissipation.implicit_second};
    const int ni = grid_.ni();
    adi::state_update<Flux> update(flux_, q_, held_mask());
    if constexpr (requires { sweep_.solve_and_update(sys, rhs_, update, rows); }) sweep_.solve_and_update(sys, rhs_, update, rows);
    else {
      rows(1, grid_.nj() - 2);
      sweep_.solve(sys, rhs_);
      update.add(rhs_);
    }
    if (update.first_unphysical() != update.no_node) unphysical(update.first_unphysical() % ni, update.first_unphysical() / ni);
    const double change = update.change();
    conditions_.apply(q_, grid_, flux_);
    return change;
  }

  /// rhs and s of an unsteady sub-iteration (eq. in beam_warming.hpp) at the interior nodes of
  /// rows first … last: called by the ξ sweep for each pack of rows just before it reads them.
  void form_rhs_rows(double dtau, const adi::time_coefficients& a, int first, int last);

  [[noreturn]] void unphysical(int i, int j) const {
    std::ostringstream m;
    m << "euler_solver diverged at step " << step_ << " (iteration " << iteration_ << "), tau = " << tau_
      << ", node (i, j) = (" << i << ", " << j << "), x = " << grid_.x()(i, j) << ", y = " << grid_.y()(i, j)
      << ": rho = " << q_(i, j)[0] << ", p = " << flux_.pressure(q_(i, j));
    throw divergence_error(m.str());
  }

  grid::curvilinear_grid grid_;
  Flux flux_;
  Conditions conditions_;
  adi::numerics numerics_;
  Motion motion_;
  sweep_solver sweep_;

  structured_field<state_type> q_, q_n_, q_nm1_, rhs_, residual_, source_;
  structured_field<state_type> flux_xi_ring_, flux_eta_ring_;  ///< F̂, Ĝ of three rows (compute_spatial_residual)
  structured_field<double> pressure_, lambda_xi_, lambda_eta_, scale_;
  structured_field<double> second_xi_, fourth_xi_, second_eta_, fourth_eta_;
  structured_field<double> volume_, volume_n_, volume_nm1_;
  Eigen::ArrayXXd x_n_, y_n_, x_nm1_, y_nm1_;
  structured_field<unsigned char> held_;
  std::vector<double> sensor_;
  double tau_ = 0.0;
  long step_ = 0;
  long iteration_ = 0;
};


// The constructor and the entry points of a step, defined out of the class so that an
// `extern template` of a solver type (cascade/instances.hpp) keeps them out of the translation
// units that only call them: they are compiled once per solver type, where it is explicitly
// instantiated.

template <class Flux, class Scheme, class Conditions, class Motion>
euler_solver<Flux, Scheme, Conditions, Motion>::euler_solver(grid::curvilinear_grid g, Flux flux, Conditions conditions,
                                                           adi::numerics num, Motion motion)
    : grid_(std::move(g)), flux_(std::move(flux)), conditions_(std::move(conditions)), numerics_(num),
      motion_(std::move(motion)) {
  numerics_.validate();
  grid_.check_positive_volume();
  conditions_.validate(grid_, flux_);
  motion_.attach(grid_);
  // The motion defines the grid at every τ, τ = 0 included: a blade that starts at phase kσ
  // starts on its displaced grid (the paper's "grids at multiples of σ"), not on the mean one.
  if constexpr (Motion::moves) {
    motion_.displace(grid_, 0.0);
    grid_.update_metrics();
    grid_.check_positive_volume();
  }
  const int ni = grid_.ni(), nj = grid_.nj();
  // residual_ is steady iterations' only (time steps form R in rhs); made here all the same, so
  // that no iteration allocates.
  for (auto* f : {&q_, &q_n_, &q_nm1_, &rhs_, &residual_}) f->resize(ni, nj, state_type::Zero());
  // The node fluxes' ring: three rows, padded to whole packs for the lane path's last pack.
  const int padded = (ni + lanes_per_group - 1) / lanes_per_group * lanes_per_group;
  for (auto* f : {&flux_xi_ring_, &flux_eta_ring_}) f->resize(padded, 3, state_type::Zero());
  for (auto* f : {&lambda_xi_, &lambda_eta_, &scale_, &second_xi_, &fourth_xi_, &second_eta_, &fourth_eta_, &volume_,
                  &volume_n_, &volume_nm1_})
    f->resize(ni, nj, 0.0);
  if constexpr (!on_lanes) pressure_.resize(ni, nj, 0.0);  // for the pressure switch
  // The flux balance's own volumes (curvilinear_grid::control_volumes), which the GCL then carries.
  const Eigen::ArrayXXd control = grid_.control_volumes();
  for (std::size_t k = 0; k < volume_.size(); ++k) volume_[k] = control.data()[k];
  if (const auto node = first_non_positive_volume()) {
    const auto [i, j] = *node;
    std::ostringstream m;
    m << "euler_solver: the control volume of node (" << i << ", " << j << ") is " << volume_(i, j)
      << ": the quadrilateral of its four diagonal neighbours folds (x = " << grid_.x()(i, j) << ", y = " << grid_.y()(i, j) << ")";
    throw invalid_input(m.str());
  }
  volume_n_ = volume_;
  volume_nm1_ = volume_;
  x_n_ = x_nm1_ = grid_.x();
  y_n_ = y_nm1_ = grid_.y();
  sensor_.resize(static_cast<std::size_t>(std::max(ni, nj)));
  sweep_.resize(ni, nj);
}

template <class Flux, class Scheme, class Conditions, class Motion>
euler_solver<Flux, Scheme, Conditions, Motion>::euler_solver(const euler_solver&) = default;
template <class Flux, class Scheme, class Conditions, class Motion>
euler_solver<Flux, Scheme, Conditions, Motion>::euler_solver(euler_solver&&) noexcept(nothrow_movable) = default;
template <class Flux, class Scheme, class Conditions, class Motion>
auto euler_solver<Flux, Scheme, Conditions, Motion>::operator=(const euler_solver&) -> euler_solver& = default;
template <class Flux, class Scheme, class Conditions, class Motion>
auto euler_solver<Flux, Scheme, Conditions, Motion>::operator=(euler_solver&&) noexcept(nothrow_movable) -> euler_solver& = default;
template <class Flux, class Scheme, class Conditions, class Motion>
euler_solver<Flux, Scheme, Conditions, Motion>::~euler_solver() = default;

template <class Flux, class Scheme, class Conditions, class Motion>
double euler_solver<Flux, Scheme, Conditions, Motion>::iterate() {
  compute_spatial_residual(residual_);
  const double norm = residual_norm();
  const int ni = grid_.ni(), nj = grid_.nj();
  for (int j = 1; j < nj - 1; ++j)
    for (int i = 1; i < ni - 1; ++i) {
      const double v = volume_(i, j);
      const double dt = numerics_.cfl * v / (lambda_xi_(i, j) + lambda_eta_(i, j));
      scale_(i, j) = dt / v;
      rhs_(i, j) = held(i, j) ? state_type::Zero().eval() : (-scale_(i, j) * residual_(i, j)).eval();
    }
  solve_and_update();
  ++iteration_;
  return norm;
}

template <class Flux, class Scheme, class Conditions, class Motion>
void euler_solver<Flux, Scheme, Conditions, Motion>::begin_step(double dtau) {
  if (!(dtau > 0.0)) throw invalid_input("euler_solver::advance: dtau must be > 0");
  if constexpr (Motion::moves) move_grid(dtau, time_scheme_type::coefficients(step_));
  std::swap(q_nm1_, q_n_);  // qⁿ⁻¹ ← qⁿ without a copy; qⁿ is overwritten next
  q_n_ = q_;
}

template <class Flux, class Scheme, class Conditions, class Motion>
double euler_solver<Flux, Scheme, Conditions, Motion>::subiterate(double dtau) {
  const auto a = time_scheme_type::coefficients(step_);
  // R straight into rhs, which form_rhs_rows turns into the right-hand side in place: a field of
  // 32 bytes per node fewer for a step to stream and to keep in the cache (bench/RESULTS.md).
  compute_spatial_residual(rhs_);
  struct rows_of_this_step {
    euler_solver* solver;
    double dtau;
    adi::time_coefficients a;
  } const context{this, dtau, a};
  return solve_and_update({[](const void* c, int first, int last) {
                             const auto& x = *static_cast<const rows_of_this_step*>(c);
                             x.solver->form_rhs_rows(x.dtau, x.a, first, last);
                           },
                           &context});
}

template <class Flux, class Scheme, class Conditions, class Motion>
void euler_solver<Flux, Scheme, Conditions, Motion>::form_rhs_rows(double dtau, const adi::time_coefficients& a, int first,
                                                                   int last) {
  const int ni = grid_.ni();
  // The fields as local pointers (Eigen's packet stores may alias anything, so members would be
  // loaded again after every store).
  const unsigned char* held_nodes = held_mask();
  const double *v_now = volume_.data(), *v_n = volume_n_.data(), *v_nm1 = volume_nm1_.data();
  const state_type *q = q_.data(), *q_n = q_n_.data(), *q_nm1 = q_nm1_.data();
  double* scale = scale_.data();
  state_type* rhs = rhs_.data();
  const state_type* r = rhs;  // R (subiterate), replaced node by node
  const double a0 = a.a0, a1 = a.a1, a2 = a.a2;
  // A two-level scheme (a₂ = 0) reads nothing of level n−1 (move_grid): 40 bytes per node less.
  by_levels(a2 == 0.0, [&](auto with_level_nm1) {
    for (int j = first; j <= last; ++j)
      for (int k = j * ni + 1; k < (j + 1) * ni - 1; ++k) {  // interior nodes of row j, by flat index
        const double v = v_now[k];
        scale[k] = dtau / (a0 * v);
        if (held_nodes && held_nodes[k]) rhs[k] = state_type::Zero();
        else if constexpr (with_level_nm1)
          rhs[k] = ((dtau * r[k] + a0 * v * q[k] + a1 * v_n[k] * q_n[k] + a2 * v_nm1[k] * q_nm1[k]) / (-a0 * v)).eval();
        else rhs[k] = ((dtau * r[k] + a0 * v * q[k] + a1 * v_n[k] * q_n[k]) / (-a0 * v)).eval();
      }
  });
}

}  // namespace tdflutter
