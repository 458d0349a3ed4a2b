#pragma once
/// \file flutter.hpp  The flutter point from responses at several reduced speeds V*: the paper's
///                    linear interpolation of damping between two V*, and an automatic search.

#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "tdflutter/core/error.hpp"

namespace tdflutter::analysis {

/// One response: its V*, damping ratio ζ (> 0 decays) and frequency ratio ω/ω_α.
struct response_point {
  double reduced_speed = 0.0;
  double damping_ratio = 0.0;
  double frequency_ratio = 0.0;
};

/// The neutral point: V*_F, ω_F/ω_α and k_b,F = (ω_F/ω_α)/V*_F (eq. 5).
struct flutter_point {
  double reduced_speed = 0.0;
  double frequency_ratio = 0.0;
  double reduced_frequency = 0.0;
  int responses = 0;  ///< responses computed to find it
  bool bracketed = false;
};

/// ζ and ω/ω_α linearly interpolated to ζ = 0 between two responses (the paper's method).
inline flutter_point interpolate_flutter(const response_point& a, const response_point& b) {
  flutter_point f;
  f.responses = 2;
  f.bracketed = (a.damping_ratio > 0.0) != (b.damping_ratio > 0.0);
  if (a.damping_ratio == b.damping_ratio)
    throw invalid_input("interpolate_flutter: both responses have the same damping; no zero crossing to interpolate");
  const double s = a.damping_ratio / (a.damping_ratio - b.damping_ratio);
  f.reduced_speed = a.reduced_speed + s * (b.reduced_speed - a.reduced_speed);
  f.frequency_ratio = a.frequency_ratio + s * (b.frequency_ratio - a.frequency_ratio);
  f.reduced_frequency = f.frequency_ratio / f.reduced_speed;
  return f;
}

/// Regula falsi (Illinois variant) on ζ(V*) from a bracket [a, b] with ζ of opposite signs,
/// until a response has |ζ| ≤ damping_tolerance (the flutter point is that response) or the
/// bracket is narrower than speed_tolerance·V* (the point is interpolated between its ends), or
/// max_responses new responses. `respond(V*)` computes one response; each is appended to
/// `history` when given.
inline flutter_point search_flutter(const std::function<response_point(double)>& respond, response_point a,
                                    response_point b, double damping_tolerance, double speed_tolerance,
                                    int max_responses, std::vector<response_point>* history = nullptr) {
  if ((a.damping_ratio > 0.0) == (b.damping_ratio > 0.0))
    throw invalid_input("search_flutter: the responses at V* = " + std::to_string(a.reduced_speed) + " and " +
                        std::to_string(b.reduced_speed) + " do not bracket zero damping");
  double fa = a.damping_ratio, fb = b.damping_ratio;  // Illinois: the retained end's value is halved
  flutter_point f = interpolate_flutter(a, b);
  for (int n = 0; n < max_responses; ++n) {
    const double v = b.reduced_speed - fb * (b.reduced_speed - a.reduced_speed) / (fb - fa);
    const response_point c = respond(v);
    if (history != nullptr) history->push_back(c);
    if ((c.damping_ratio > 0.0) == (b.damping_ratio > 0.0)) {
      fa *= 0.5;
    } else {
      a = b;
      fa = fb;
    }
    b = c;
    fb = c.damping_ratio;
    const int count = f.responses + 1;
    if (std::abs(c.damping_ratio) <= damping_tolerance) {
      f = {c.reduced_speed, c.frequency_ratio, c.frequency_ratio / c.reduced_speed, count, true};
      return f;
    }
    f = interpolate_flutter(a, b);
    f.responses = count;
    if (std::abs(b.reduced_speed - a.reduced_speed) <= speed_tolerance * std::abs(f.reduced_speed)) return f;
  }
  return f;
}

}  // namespace tdflutter::analysis
