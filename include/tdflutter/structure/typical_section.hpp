#pragma once
/// \file typical_section.hpp  Typical-section structural models as mass, damping and stiffness
///                            matrices in the paper's nondimensional time τ = t a₁/c.
///
/// Every model (of `structural_model`) has `dofs`, `mass()`, `damping()`, `stiffness()`
/// (fixed-size Eigen matrices), `forces(section_load)`, the generalized loads for the section's
/// lift and moment (core/rigid_pose.hpp: c_l normal to the mean chord, c_m nose-up about the
/// elastic axis, per ½ρ₁V₁²c and ½ρ₁V₁²c²), and the map between its coordinates and the
/// blade's rigid pose (pitch, plunge), which is what moves the grid.

#include <Eigen/Core>
#include <cmath>
#include <numbers>
#include <string>

#include "tdflutter/core/config.hpp"
#include "tdflutter/core/error.hpp"
#include "tdflutter/core/rigid_pose.hpp"

namespace tdflutter::structure {

/// The structural parameters of the paper's eq. 4 (μ = m/πρ₁b², r_α² = I_α/mb², ζ_α,
/// V* = V₁/bω_α) and the inlet Mach number M₁ that converts them to τ units.
struct section_parameters {
  double mass_ratio = 456.0;          ///< μ
  double radius_of_gyration = 0.4311;  ///< r_α
  double damping_ratio = 0.0;          ///< ζ_α
  double reduced_speed = 1.0;          ///< V*
  double mach = 2.61;                  ///< M₁ = V₁/a₁

  void validate() const;
  /// ω_α in τ units: 2b ω_α / a₁ = 2 M₁ / V*.
  [[nodiscard]] double pitch_frequency() const { return 2.0 * mach / reduced_speed; }
  /// 2M₁²/(πμ): the factor of c_m on the right of eq. 4.
  [[nodiscard]] double load_factor() const { return 2.0 * mach * mach / (std::numbers::pi * mass_ratio); }
};

#if TDFLUTTER_DEFINITIONS
TDFLUTTER_INLINE void section_parameters::validate() const {
  const auto need = [](bool ok, const std::string& what) {
    if (!ok) throw invalid_input("typical section: " + what);
  };
  need(mass_ratio > 0.0, "mass ratio mu = " + std::to_string(mass_ratio) + " must be > 0");
  need(radius_of_gyration > 0.0, "radius of gyration r_alpha = " + std::to_string(radius_of_gyration) + " must be > 0");
  need(damping_ratio >= 0.0 && damping_ratio < 1.0,
       "damping ratio zeta_alpha = " + std::to_string(damping_ratio) + " must lie in [0, 1)");
  need(reduced_speed > 0.0, "reduced speed V* = " + std::to_string(reduced_speed) + " must be > 0");
  need(mach > 0.0, "Mach number = " + std::to_string(mach) + " must be > 0");
}
#endif

/// Single-degree-of-freedom pitch, the paper's eq. 4:
/// (r_α/2)² α'' + (ζ_α r_α² M/V*) α' + (r_α M/V*)² α = 2 c_m M²/(π μ).
struct pitch_section {
  static constexpr int dofs = 1;
  using matrix = Eigen::Matrix<double, 1, 1>;
  using vector = Eigen::Matrix<double, 1, 1>;

  section_parameters p;

  explicit pitch_section(section_parameters parameters) : p(parameters) { p.validate(); }

  [[nodiscard]] matrix mass() const { return matrix::Constant(0.25 * p.radius_of_gyration * p.radius_of_gyration); }
  [[nodiscard]] matrix damping() const {
    return matrix::Constant(p.damping_ratio * p.radius_of_gyration * p.radius_of_gyration * p.mach / p.reduced_speed);
  }
  [[nodiscard]] matrix stiffness() const {
    const double s = p.radius_of_gyration * p.mach / p.reduced_speed;
    return matrix::Constant(s * s);
  }
  /// The pitch equation sees only the moment (the lift has no work on a pitch-only section).
  [[nodiscard]] vector forces(const section_load& l) const { return vector::Constant(p.load_factor() * l.moment); }
  /// x = (α): the pose has no plunge.
  [[nodiscard]] static rigid_pose pose(const vector& x) { return {x[0], 0.0}; }
  [[nodiscard]] static vector coordinates(const rigid_pose& pose) { return vector::Constant(pose.pitch); }
};

/// Pitch–plunge (bending–torsion) typical section, coordinates (ξ = h/b, α), h positive down
/// (so lift opposes it), scaled like eq. 4 (the paper's equations divided by 4):
///   ¼[1 x_α; x_α r_α²] q'' + C q' + diag((M ω̄/V*)², (r_α M/V*)²) q = [−M²c_l/(πμ), 2M²c_m/(πμ)],
/// with ω̄ = ω_h/ω_α, x_α the elastic axis to centre of gravity distance per semichord and
/// C = diag(ζ_h M ω̄/V*, ζ_α r_α² M/V*). With x_α = 0 the pitch row is eq. 4 exactly.
struct pitch_plunge_section {
  static constexpr int dofs = 2;
  using matrix = Eigen::Matrix2d;
  using vector = Eigen::Vector2d;

  section_parameters p;
  double static_unbalance = 0.0;   ///< x_α
  double frequency_ratio = 1.0;    ///< ω̄ = ω_h/ω_α
  double plunge_damping = 0.0;     ///< ζ_h

  pitch_plunge_section(section_parameters parameters, double x_alpha, double omega_ratio, double zeta_h = 0.0)
      : p(parameters), static_unbalance(x_alpha), frequency_ratio(omega_ratio), plunge_damping(zeta_h) {
    p.validate();
    if (!(omega_ratio > 0.0)) throw invalid_input("pitch-plunge section: omega_h/omega_alpha must be > 0");
    if (!(x_alpha * x_alpha < p.radius_of_gyration * p.radius_of_gyration))
      throw invalid_input("pitch-plunge section: |x_alpha| must be < r_alpha (positive-definite mass)");
  }

  [[nodiscard]] matrix mass() const {
    const double r2 = p.radius_of_gyration * p.radius_of_gyration;
    return 0.25 * (matrix() << 1.0, static_unbalance, static_unbalance, r2).finished();
  }
  [[nodiscard]] matrix damping() const {
    const double r2 = p.radius_of_gyration * p.radius_of_gyration, m = p.mach / p.reduced_speed;
    return vector(plunge_damping * m * frequency_ratio, p.damping_ratio * r2 * m).asDiagonal();
  }
  [[nodiscard]] matrix stiffness() const {
    const double m = p.mach / p.reduced_speed, h = m * frequency_ratio, a = p.radius_of_gyration * m;
    return vector(h * h, a * a).asDiagonal();
  }
  [[nodiscard]] vector forces(const section_load& l) const {
    return {-0.5 * p.load_factor() * l.lift, p.load_factor() * l.moment};
  }
  /// x = (h/b, α).
  [[nodiscard]] static rigid_pose pose(const vector& x) { return {x[1], x[0]}; }
  [[nodiscard]] static vector coordinates(const rigid_pose& pose) { return {pose.plunge, pose.pitch}; }
};

}  // namespace tdflutter::structure
