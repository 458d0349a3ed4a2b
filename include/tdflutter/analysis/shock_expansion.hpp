#pragma once
/// \file shock_expansion.hpp  Shock–expansion theory on a sharp-nosed surface in uniform
///                            supersonic flow: the exact reference for sharp sections.
///
/// At the nose the flow turns by the surface's angle to the free stream, δ₀: an attached oblique
/// shock (θ–β–M, weak solution) when δ₀ > 0, a Prandtl–Meyer expansion when δ₀ < 0. Along the
/// surface it then turns isentropically with it: ν(M(s)) = ν(M₀) + δ₀ − δ(s). This is exact up
/// to the waves the expansion sends back from the curved shock, which are of third order in
/// the turning (for the 3–5 % sections checked, below 0.1 % of p), and it holds only ahead of
/// the first wave that reaches the surface from elsewhere (a neighbouring blade).

// First: this header's unit in tests/compile then checks it alone as well.
#include "tdflutter/analysis/gas_dynamics.hpp"

#include <cmath>
#include <limits>

namespace tdflutter::analysis {

class shock_expansion {
 public:
  /// Free stream of Mach `mach`; `nose_deflection` δ₀ (radians, positive into the flow).
  shock_expansion(double mach, double nose_deflection, double gamma)
      : gamma_(gamma), nose_deflection_(nose_deflection) {
    if (nose_deflection > 0.0) {
      shock_angle_ = oblique_shock_angle(mach, nose_deflection, gamma);
      nose_mach_ = shock_downstream_mach(mach, shock_angle_, nose_deflection, gamma);
      nose_pressure_ = shock_pressure_ratio(mach, shock_angle_, gamma);
    } else {
      nose_mach_ = prandtl_meyer_mach(prandtl_meyer(mach, gamma) - nose_deflection, gamma);
      nose_pressure_ = isentropic_pressure_ratio(nose_mach_, gamma) / isentropic_pressure_ratio(mach, gamma);
    }
  }

  /// p/p₁ where the surface is turned by `deflection` (radians) into the free stream.
  [[nodiscard]] double pressure_ratio(double deflection) const {
    const double nu = prandtl_meyer(nose_mach_, gamma_) + nose_deflection_ - deflection;
    const double m = prandtl_meyer_mach(nu, gamma_);
    return nose_pressure_ * isentropic_pressure_ratio(m, gamma_) / isentropic_pressure_ratio(nose_mach_, gamma_);
  }

  /// The nose shock's angle to the free stream (radians); NaN for an expanding nose.
  [[nodiscard]] double shock_angle() const { return shock_angle_; }
  [[nodiscard]] double nose_pressure_ratio() const { return nose_pressure_; }
  [[nodiscard]] double nose_mach() const { return nose_mach_; }

 private:
  double gamma_, nose_deflection_;
  double shock_angle_ = std::numeric_limits<double>::quiet_NaN();
  double nose_mach_ = 0.0, nose_pressure_ = 1.0;
};

}  // namespace tdflutter::analysis
