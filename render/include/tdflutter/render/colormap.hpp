#pragma once
/// \file colormap.hpp  Value → colour maps for contour plots (no OpenCV or GL dependency).

#include <algorithm>
#include <array>
#include <cmath>

namespace tdflutter::render {

struct rgb {
  float r = 0, g = 0, b = 0;  ///< in [0, 1]
};

/// Moreland's cool-to-warm diverging map (blue – light grey – red), piecewise linear through
/// nine of its published control points: good for Cp, which has a natural midpoint.
inline rgb cool_warm(double t) {
  static constexpr std::array<std::array<float, 3>, 9> points{{{0.230f, 0.299f, 0.754f},
                                                               {0.348f, 0.466f, 0.888f},
                                                               {0.484f, 0.622f, 0.975f},
                                                               {0.619f, 0.744f, 0.999f},
                                                               {0.865f, 0.865f, 0.865f},
                                                               {0.958f, 0.693f, 0.566f},
                                                               {0.958f, 0.541f, 0.420f},
                                                               {0.892f, 0.376f, 0.282f},
                                                               {0.706f, 0.016f, 0.150f}}};
  t = std::clamp(std::isfinite(t) ? t : 0.5, 0.0, 1.0) * (points.size() - 1);
  const auto k = std::min(static_cast<std::size_t>(t), points.size() - 2);
  const auto s = static_cast<float>(t - static_cast<double>(k));
  const auto& a = points[k];
  const auto& b = points[k + 1];
  return {a[0] + s * (b[0] - a[0]), a[1] + s * (b[1] - a[1]), a[2] + s * (b[2] - a[2])};
}

/// A value range mapped onto [0, 1].
struct value_range {
  double low = 0.0, high = 1.0;
  [[nodiscard]] double unit(double v) const { return high > low ? (v - low) / (high - low) : 0.5; }
};

}  // namespace tdflutter::render
