#pragma once
/// \file ideal_gas.hpp  Calorically perfect gas, p = (γ − 1)(e − ρ|u|²/2)  (paper eq. 6b).

#include <cmath>
#include <string>

#include "tdflutter/core/error.hpp"

namespace tdflutter {

/// Calorically perfect gas in the paper's nondimensional form: ρ by ρ₁, velocities by the
/// inlet speed of sound a₁, p by ρ₁a₁², so the inlet has ρ = 1, p = 1/γ, a = 1.
struct ideal_gas {
  double gamma = 1.4;

  explicit constexpr ideal_gas(double g = 1.4) : gamma(g) {}

  /// Checks 1 < γ ≤ 5/3 (monatomic limit); anything else is not an ideal gas we model.
  void validate() const {
    if (!(gamma > 1.0 && gamma <= 5.0 / 3.0 + 1e-12))
      throw invalid_input("ideal_gas: gamma = " + std::to_string(gamma) +
                          " is outside the allowed range 1 < gamma <= 5/3");
  }

  /// p from the total energy e and the kinetic energy density ρ|u|²/2.
  /// (T = double, or a pack of nodes; core/lanes.hpp)
  template <class T>
  [[nodiscard]] T pressure(T e, T kinetic_energy_density) const {
    return (gamma - 1.0) * (e - kinetic_energy_density);
  }
  [[nodiscard]] double sound_speed(double rho, double p) const { return std::sqrt(gamma * p / rho); }
  /// Total energy per unit volume from ρ, p and ρ|u|²/2.
  [[nodiscard]] double total_energy(double p, double kinetic_energy_density) const {
    return p / (gamma - 1.0) + kinetic_energy_density;
  }
};

}  // namespace tdflutter
