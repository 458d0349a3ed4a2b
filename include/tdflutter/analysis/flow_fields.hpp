#pragma once
/// \file flow_fields.hpp  Derived fields of a conserved state for output: pressure coefficient,
///                        Mach number, entropy (the paper's nondimensional form, ρ₁ = a₁ = 1).

#include <cmath>
#include <string_view>

#include "tdflutter/core/state.hpp"

namespace tdflutter::analysis {

struct flow_fields {
  double gamma = 1.4;
  double mach = 2.61;  ///< M₁, for Cp = (p − p₁)/(½ρ₁V₁²) with p₁ = 1/γ, ½ρ₁V₁² = M₁²/2

  [[nodiscard]] double pressure(const conserved<2>& q) const {
    return (gamma - 1.0) * (q[3] - 0.5 * (q[1] * q[1] + q[2] * q[2]) / q[0]);
  }
  [[nodiscard]] double cp(const conserved<2>& q) const { return (pressure(q) - 1.0 / gamma) / (0.5 * mach * mach); }
  [[nodiscard]] double local_mach(const conserved<2>& q) const {
    const double speed = std::hypot(q[1], q[2]) / q[0];
    return speed / std::sqrt(gamma * pressure(q) / q[0]);
  }
  /// s/c_v relative to the inlet: ln(γp/ρ^γ).
  [[nodiscard]] double entropy(const conserved<2>& q) const { return std::log(gamma * pressure(q) / std::pow(q[0], gamma)); }
  /// By name: "cp", "mach", "density", "entropy" (anything else: cp).
  [[nodiscard]] double value(std::string_view field, const conserved<2>& q) const {
    if (field == "mach") return local_mach(q);
    if (field == "density") return q[0];
    if (field == "entropy") return entropy(q);
    return cp(q);
  }
};

}  // namespace tdflutter::analysis
