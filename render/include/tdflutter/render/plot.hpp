#pragma once
/// \file plot.hpp  Line plots drawn with OpenCV: axes with "nice" ticks, labels, a legend and
///                 several series (lines, dashed lines, markers), saved as PNG.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <string>
#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "tdflutter/core/error.hpp"
#include "tdflutter/io/atomic_file.hpp"

namespace tdflutter::render {

/// Tick positions at 1, 2 or 5 × 10ⁿ covering [low, high] with about `target` intervals.
inline std::vector<double> nice_ticks(double low, double high, int target = 6) {
  std::vector<double> ticks;
  if (!(high > low) || !std::isfinite(low) || !std::isfinite(high)) return ticks;
  const double raw = (high - low) / target, magnitude = std::pow(10.0, std::floor(std::log10(raw)));
  double step = magnitude;
  for (const double m : {1.0, 2.0, 5.0, 10.0})
    if (m * magnitude >= raw) {
      step = m * magnitude;
      break;
    }
  for (double t = std::ceil(low / step - 1e-9) * step; t <= high + 1e-9 * step; t += step)
    ticks.push_back(std::abs(t) < 1e-12 * step ? 0.0 : t);
  return ticks;
}

enum class line_style { solid, dashed, markers, solid_with_markers };

struct series {
  std::string name;
  std::vector<double> x, y;
  cv::Scalar colour{0, 0, 0};  ///< BGR
  line_style style = line_style::solid;
  int thickness = 2;
};

/// A 2-D line plot. Axis ranges follow the data (with 5 % margins) unless set.
class plot {
 public:
  plot(std::string title, std::string x_label, std::string y_label)
      : title_(std::move(title)), x_label_(std::move(x_label)), y_label_(std::move(y_label)) {}

  plot& add(series s) {
    if (s.x.size() != s.y.size()) throw invalid_input("plot: series '" + s.name + "' has x and y of different lengths");
    series_.push_back(std::move(s));
    return *this;
  }
  /// A horizontal reference line (e.g. zero damping), drawn thin and grey.
  plot& reference_y(double y) {
    reference_y_.push_back(y);
    return *this;
  }
  /// A vertical reference line (e.g. the release of the forced motion).
  plot& reference_x(double x) {
    reference_x_.push_back(x);
    return *this;
  }
  plot& x_range(double low, double high) {
    x_range_ = {low, high};
    return *this;
  }
  plot& y_range(double low, double high) {
    y_range_ = {low, high};
    return *this;
  }
  plot& note(std::string text) {
    notes_.push_back(std::move(text));
    return *this;
  }

  [[nodiscard]] cv::Mat draw(int width = 1000, int height = 620) const {
    cv::Mat image(height, width, CV_8UC3, cv::Scalar(255, 255, 255));
    const auto [xl, xh] = range(true);
    const auto [yl, yh] = range(false);
    const int left = 95, right = 25, top = 50, bottom = 70;
    const cv::Rect area(left, top, width - left - right, height - top - bottom);
    const auto px = [&](double x) { return area.x + (x - xl) / (xh - xl) * area.width; };
    const auto py = [&](double y) { return area.y + area.height - (y - yl) / (yh - yl) * area.height; };
    const auto font = cv::FONT_HERSHEY_SIMPLEX;
    // Grid and ticks.
    for (const double t : nice_ticks(xl, xh)) {
      const int x = static_cast<int>(std::lround(px(t)));
      cv::line(image, {x, area.y}, {x, area.y + area.height}, cv::Scalar(232, 232, 232), 1);
      text_centred(image, format(t), {x, area.y + area.height + 22}, 0.5);
    }
    for (const double t : nice_ticks(yl, yh)) {
      const int y = static_cast<int>(std::lround(py(t)));
      cv::line(image, {area.x, y}, {area.x + area.width, y}, cv::Scalar(232, 232, 232), 1);
      const std::string s = format(t);
      int base = 0;
      const cv::Size size = cv::getTextSize(s, font, 0.5, 1, &base);
      cv::putText(image, s, {area.x - 8 - size.width, y + size.height / 2}, font, 0.5, cv::Scalar(40, 40, 40), 1, cv::LINE_AA);
    }
    for (const double y : reference_y_)
      if (y >= yl && y <= yh)
        cv::line(image, {area.x, static_cast<int>(py(y))}, {area.x + area.width, static_cast<int>(py(y))},
                 cv::Scalar(120, 120, 120), 1, cv::LINE_AA);
    cv::rectangle(image, area, cv::Scalar(40, 40, 40), 1);
    // Series, clipped to the plot area.
    cv::Mat clip = image(area);
    for (const auto& s : series_) {
      std::vector<cv::Point> points;
      constexpr int shift = 4;  // sub-pixel positions for anti-aliased lines
      for (std::size_t k = 0; k < s.x.size(); ++k)
        if (std::isfinite(s.x[k]) && std::isfinite(s.y[k]))
          points.emplace_back(static_cast<int>(std::lround((px(s.x[k]) - area.x) * (1 << shift))),
                              static_cast<int>(std::lround((py(s.y[k]) - area.y) * (1 << shift))));
      const bool lines = s.style != line_style::markers, marks = s.style == line_style::markers ||
                                                                s.style == line_style::solid_with_markers;
      if (lines) {
        // Dashes by drawn length (12 px on, 8 px off), not by sample count.
        double run = 0.0;
        for (std::size_t k = 1; k < points.size(); ++k) {
          const double length = std::hypot(points[k].x - points[k - 1].x, points[k].y - points[k - 1].y) / (1 << shift);
          const bool on = s.style != line_style::dashed || std::fmod(run, 20.0) < 12.0;
          run += length;
          if (on) cv::line(clip, points[k - 1], points[k], s.colour, s.thickness, cv::LINE_AA, shift);
        }
      }
      if (marks)
        for (const auto& p : points) cv::circle(clip, p, 5 << shift, s.colour, 2, cv::LINE_AA, shift);
    }
    // Labels, title, legend, notes.
    text_centred(image, title_, {width / 2, 30}, 0.7);
    text_centred(image, x_label_, {area.x + area.width / 2, height - 18}, 0.6);
    {
      int base = 0;
      const cv::Size size = cv::getTextSize(y_label_, font, 0.6, 1, &base);
      cv::Mat label(size.height + base + 6, size.width + 6, CV_8UC3, cv::Scalar(255, 255, 255));
      cv::putText(label, y_label_, {3, size.height + 2}, font, 0.6, cv::Scalar(20, 20, 20), 1, cv::LINE_AA);
      cv::Mat rotated;
      cv::rotate(label, rotated, cv::ROTATE_90_COUNTERCLOCKWISE);
      const int y0 = std::max(0, area.y + area.height / 2 - rotated.rows / 2);
      if (rotated.rows + y0 <= height && rotated.cols + 8 <= left) rotated.copyTo(image(cv::Rect(8, y0, rotated.cols, rotated.rows)));
    }
    for (const double x : reference_x_)
      if (x >= xl && x <= xh)
        cv::line(image, {static_cast<int>(px(x)), area.y}, {static_cast<int>(px(x)), area.y + area.height},
                 cv::Scalar(120, 120, 120), 1, cv::LINE_AA);
    int named = 0;
    for (const auto& s : series_) named += s.name.empty() ? 0 : 1;
    if (named > 0)  // the legend on a white box so curves do not run through it
      cv::rectangle(image, cv::Rect(area.x + area.width - 258, area.y + 6, 250, 22 * named + 6), cv::Scalar(255, 255, 255),
                    cv::FILLED);
    int row = area.y + 22;
    for (const auto& s : series_) {
      if (s.name.empty()) continue;
      const int x = area.x + area.width - 250;
      if (s.style == line_style::markers) cv::circle(image, {x + 15, row - 5}, 5, s.colour, 2, cv::LINE_AA);
      else cv::line(image, {x, row - 5}, {x + 30, row - 5}, s.colour, s.thickness, cv::LINE_AA);
      cv::putText(image, s.name, {x + 38, row}, font, 0.5, cv::Scalar(20, 20, 20), 1, cv::LINE_AA);
      row += 22;
    }
    row = area.y + area.height - 12 - 20 * static_cast<int>(notes_.size() - (notes_.empty() ? 0 : 1));
    for (const auto& n : notes_) {
      int base = 0;
      const cv::Size size = cv::getTextSize(n, font, 0.5, 1, &base);
      cv::rectangle(image, cv::Rect(area.x + 6, row - size.height - 4, size.width + 8, size.height + base + 6),
                    cv::Scalar(255, 255, 255), cv::FILLED);
      cv::putText(image, n, {area.x + 10, row}, font, 0.5, cv::Scalar(20, 20, 20), 1, cv::LINE_AA);
      row += 20;
    }
    return image;
  }

  void save(const std::filesystem::path& file, int width = 1000, int height = 620) const {
    const auto tmp = io::temporary_for(file);  // complete or absent, never half a PNG
    if (!cv::imwrite(tmp.string(), draw(width, height))) throw invalid_input("plot: could not write " + file.string());
    io::publish(tmp, file);
  }

 private:
  [[nodiscard]] std::pair<double, double> range(bool x) const {
    const auto& fixed = x ? x_range_ : y_range_;
    if (fixed.first < fixed.second) return fixed;
    double low = std::numeric_limits<double>::infinity(), high = -low;
    for (const auto& s : series_)
      for (const double v : x ? s.x : s.y)
        if (std::isfinite(v)) low = std::min(low, v), high = std::max(high, v);
    if (!x)
      for (const double v : reference_y_) low = std::min(low, v), high = std::max(high, v);
    if (!(high > low)) {
      const double c = std::isfinite(low) ? low : 0.0, h = std::max(1.0, std::abs(c)) * 0.5;
      return {c - h, c + h};
    }
    const double m = 0.05 * (high - low);
    return {x ? low : low - m, x ? high : high + m};
  }
  static std::string format(double v) {
    char b[32];
    std::snprintf(b, sizeof b, "%g", v);
    return b;
  }
  static void text_centred(cv::Mat& image, const std::string& s, cv::Point at, double scale) {
    int base = 0;
    const cv::Size size = cv::getTextSize(s, cv::FONT_HERSHEY_SIMPLEX, scale, 1, &base);
    cv::putText(image, s, {at.x - size.width / 2, at.y}, cv::FONT_HERSHEY_SIMPLEX, scale, cv::Scalar(20, 20, 20), 1,
                cv::LINE_AA);
  }

  std::string title_, x_label_, y_label_;
  std::vector<series> series_;
  std::vector<double> reference_y_, reference_x_;
  std::vector<std::string> notes_;
  std::pair<double, double> x_range_{0.0, 0.0}, y_range_{0.0, 0.0};
};

/// Distinct colours (BGR) for series k.
inline cv::Scalar series_colour(int k) {
  static const cv::Scalar palette[] = {{180, 100, 30}, {40, 40, 200}, {60, 150, 40}, {150, 60, 150},
                                       {0, 140, 230}, {120, 120, 120}, {200, 170, 0}, {90, 60, 20}};
  return palette[static_cast<std::size_t>(k) % (sizeof palette / sizeof palette[0])];
}

}  // namespace tdflutter::render
