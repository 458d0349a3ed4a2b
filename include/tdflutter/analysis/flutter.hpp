#pragma once
/// \file flutter.hpp  The flutter point from responses at several reduced speeds V*: the paper's
///                    linear interpolation of damping between two V*, and an automatic search.

#include <algorithm>
#include <cmath>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "tdflutter/core/config.hpp"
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
TDFLUTTER_INLINE flutter_point interpolate_flutter(const response_point& a, const response_point& b)
#if TDFLUTTER_DEFINITIONS
{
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
#else
;
#endif

/// Regula falsi (Illinois variant) on ζ(V*) from a bracket [a, b] with ζ of opposite signs,
/// until a response has |ζ| ≤ damping_tolerance (the flutter point is that response) or the
/// bracket is narrower than speed_tolerance·V* (the point is interpolated between its ends), or
/// max_responses new responses. `respond(V*)` computes one response; each is appended to
/// `history` when given.
TDFLUTTER_INLINE flutter_point search_flutter(const std::function<response_point(double)>& respond, response_point a,
                                              response_point b, double damping_tolerance, double speed_tolerance,
                                              int max_responses, std::vector<response_point>* history = nullptr)
#if TDFLUTTER_DEFINITIONS
{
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
#else
;
#endif

/// How flutter_search ended.
enum class search_ending {
  neutral_response,   ///< a response had |ζ| ≤ damping_tolerance: it is the flutter point
  converged,          ///< regula falsi narrowed the bracket to speed_tolerance
  responses_used_up,  ///< max_responses spent with a bracket: V*_F interpolated in it
  no_bracket          ///< max_responses spent without a sign change of ζ
};

struct search_result {
  std::optional<flutter_point> point;  ///< empty only with no_bracket
  search_ending ending = search_ending::no_bracket;
  response_point low, high;            ///< the last bracket (or, without one, the last two ends)
  int responses = 0;                   ///< responses the search added
};

/// The automatic flutter search from the responses at the given V* (`given`, any order; at
/// least one), adding at most `max_responses`: a finite `predicted_v_star` (e.g. the frequency
/// domain's k_b,F as a V*) is the first response when it lies inside the given bracket or when
/// the given V* do not bracket ζ = 0; without a bracket V* is stepped away — up while the
/// responses converge, down while they diverge — by 25 % from the given V*, by 5 % growing to
/// 25 % from the prediction (usually within a few per cent); then Illinois regula falsi
/// (search_flutter). Any response with |ζ| ≤ damping_tolerance is the flutter point.
TDFLUTTER_INLINE search_result flutter_search(const std::function<response_point(double)>& respond,
                                              std::vector<response_point> given, double predicted_v_star,
                                              double damping_tolerance, double speed_tolerance, int max_responses)
#if TDFLUTTER_DEFINITIONS
{
  if (given.empty()) throw invalid_input("flutter_search: needs at least one response at a given V*");
  std::sort(given.begin(), given.end(), [](const auto& a, const auto& b) { return a.reduced_speed < b.reduced_speed; });
  const auto opposite = [](const response_point& a, const response_point& b) { return (a.damping_ratio > 0.0) != (b.damping_ratio > 0.0); };
  const auto neutral = [&](const response_point& p) { return std::abs(p.damping_ratio) <= damping_tolerance; };
  search_result r;
  const auto add = [&](double v) {
    ++r.responses;
    return respond(v);
  };
  const auto finish_neutral = [&](const response_point& p) {
    r.point = flutter_point{p.reduced_speed, p.frequency_ratio, p.frequency_ratio / p.reduced_speed,
                            static_cast<int>(given.size()) + r.responses, true};
    r.ending = search_ending::neutral_response;
    r.low = r.high = p;
    return r;
  };
  for (const auto& p : given)
    if (neutral(p)) return finish_neutral(p);
  // The paper's bracket: the first two neighbouring given V* whose ζ change sign.
  response_point lo = given.front(), hi = given.back();
  for (std::size_t k = 1; k < given.size(); ++k)
    if (opposite(given[k - 1], given[k])) {
      lo = given[k - 1], hi = given[k];
      break;
    }
  double step = 1.25;
  const bool inside = std::isfinite(predicted_v_star) && predicted_v_star > lo.reduced_speed && predicted_v_star < hi.reduced_speed;
  if (r.responses < max_responses && std::isfinite(predicted_v_star) && predicted_v_star > 0.0 && (!opposite(lo, hi) || inside)) {
    const auto p = add(predicted_v_star);
    if (neutral(p)) return finish_neutral(p);
    if (opposite(lo, hi)) {
      (opposite(p, lo) ? hi : lo) = p;
    } else {
      // The given V* all have one sign: p brackets with the nearest of them if its sign is the
      // other; else the steps go on from p.
      lo = hi = p;
      if (opposite(p, given.front())) {
        const auto nearest = *std::min_element(given.begin(), given.end(), [&](const auto& x, const auto& y) {
          return std::abs(x.reduced_speed - p.reduced_speed) < std::abs(y.reduced_speed - p.reduced_speed);
        });
        (nearest.reduced_speed < p.reduced_speed ? lo : hi) = nearest;
      }
      step = 1.05;
    }
  }
  while (!opposite(lo, hi) && r.responses < max_responses) {
    const auto q = hi.damping_ratio > 0.0 ? add(hi.reduced_speed * step) : add(lo.reduced_speed / step);
    if (neutral(q)) return finish_neutral(q);
    if (hi.damping_ratio > 0.0)
      lo = hi, hi = q;
    else
      hi = lo, lo = q;
    step = std::min(1.25, step * step);
  }
  r.low = lo, r.high = hi;
  if (!opposite(lo, hi)) return r;  // no_bracket
  if (r.responses < max_responses) {
    std::vector<response_point> history;
    const auto f = search_flutter(respond, lo, hi, damping_tolerance, speed_tolerance, max_responses - r.responses, &history);
    r.responses += static_cast<int>(history.size());
    r.point = f;
    r.point->responses = static_cast<int>(given.size()) + r.responses;
    // The final bracket as regula falsi kept it: the newest response and the newest before it
    // of the other sign.
    std::vector<response_point> seq{lo, hi};
    seq.insert(seq.end(), history.begin(), history.end());
    const auto last = seq.back();
    const auto other = *std::find_if(seq.rbegin(), seq.rend(), [&](const auto& q) { return opposite(q, last); });
    r.low = last.reduced_speed < other.reduced_speed ? last : other;
    r.high = last.reduced_speed < other.reduced_speed ? other : last;
    r.ending = neutral(last) ? search_ending::neutral_response
               : std::abs(r.high.reduced_speed - r.low.reduced_speed) <= speed_tolerance * std::abs(f.reduced_speed)
                   ? search_ending::converged
                   : search_ending::responses_used_up;
    return r;
  }
  r.point = interpolate_flutter(lo, hi);
  r.point->responses = static_cast<int>(given.size()) + r.responses;
  r.ending = search_ending::responses_used_up;
  return r;
}
#else
;
#endif

}  // namespace tdflutter::analysis
