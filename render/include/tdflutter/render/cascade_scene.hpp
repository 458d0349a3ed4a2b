#pragma once
/// \file cascade_scene.hpp  One frame of a (fluttering) cascade: smoothly shaded contours of a
///                          nodal field on every passage's current grid, blades filled, optional
///                          grid lines, a colour bar with values and a label — rendered through
///                          OSMesa at 2× and filtered down (anti-aliasing), annotated with OpenCV.

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include <opencv2/imgproc.hpp>

#include "tdflutter/render/colormap.hpp"
#include "tdflutter/render/frames.hpp"
#include "tdflutter/render/offscreen_context.hpp"

namespace tdflutter::render {

struct scene_settings {
  int width = 1280, height = 720;
  int supersample = 2;     ///< render at this factor and filter down (anti-aliasing)
  int blades_shown = 6;    ///< passage p shows group passage p mod NGG shifted by p·gap
  double gap = 0.311;
  value_range range{-0.2, 0.2};
  std::string field_label = "Cp";
  std::string title;
  bool grid_lines = false;
};

/// Renders frames; owns the off-screen context (create it on the thread that renders).
class cascade_renderer {
 public:
  explicit cascade_renderer(scene_settings s)
      : s_(std::move(s)), context_(s_.width * s_.supersample, s_.height * s_.supersample) {}

  [[nodiscard]] cv::Mat render(const cascade_frame& f) {
    if (f.passages.empty()) throw invalid_input("cascade_renderer: a frame without passages");
    context_.make_current();
    const int w = context_.width(), h = context_.height();
    glViewport(0, 0, w, h);
    glClearColor(1.0f, 1.0f, 1.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glDisable(GL_DEPTH_TEST);
    glShadeModel(GL_SMOOTH);
    // Camera: the replicated passages' bounding box, the colour bar's strip kept free on the right.
    double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
    const int ngg = static_cast<int>(f.passages.size());
    for (int p = 0; p < s_.blades_shown; ++p) {
      const auto& q = f.passages[static_cast<std::size_t>(p % ngg)];
      x0 = std::min(x0, q.x.minCoeff()), x1 = std::max(x1, q.x.maxCoeff());
      y0 = std::min(y0, q.y.minCoeff() + p * s_.gap), y1 = std::max(y1, q.y.maxCoeff() + p * s_.gap);
    }
    const double plot_fraction = 0.86;  // of the width; the rest holds the colour bar
    const double aspect = (plot_fraction * w) / (0.9 * h);
    double cx = 0.5 * (x0 + x1), cy = 0.5 * (y0 + y1), half_w = 0.52 * (x1 - x0), half_h = 0.52 * (y1 - y0);
    if (half_w / half_h > aspect) half_h = half_w / aspect; else half_w = half_h * aspect;
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    // Map [cx − half_w, cx + half_w] onto the left plot_fraction of the viewport.
    const double right = cx + half_w + (1.0 - plot_fraction) / plot_fraction * 2.0 * half_w;
    glOrtho(cx - half_w, right, cy - half_h / 0.9, cy + half_h / 0.9, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();

    for (int p = 0; p < s_.blades_shown; ++p) draw_passage(f.passages[static_cast<std::size_t>(p % ngg)], p * s_.gap);

    // Filtered down in RGBA, then reordered to BGR: the same pixels as reordering first (the
    // filter averages each channel alone), a quarter of the reordering, and no full-size copy.
    cv::resize(context_.pixels(), filtered_, cv::Size(s_.width, s_.height), 0, 0, cv::INTER_AREA);
    cv::Mat frame;
    cv::cvtColor(filtered_, frame, cv::COLOR_RGBA2BGR);
    annotate(frame, f);
    return frame;
  }

  [[nodiscard]] const scene_settings& settings() const { return s_; }

 private:
  void draw_passage(const passage_snapshot& q, double dy) const {
    const int ni = static_cast<int>(q.x.rows()), nj = static_cast<int>(q.x.cols());
    const auto vertex = [&](int i, int j) {
      const rgb c = cool_warm(s_.range.unit(q.value(i, j)));
      glColor3f(c.r, c.g, c.b);
      glVertex2d(q.x(i, j), q.y(i, j) + dy);
    };
    for (int j = 0; j + 1 < nj; ++j) {
      glBegin(GL_TRIANGLE_STRIP);
      for (int i = 0; i < ni; ++i) {
        vertex(i, j);
        vertex(i, j + 1);
      }
      glEnd();
    }
    if (s_.grid_lines) {
      glColor4f(0.2f, 0.2f, 0.2f, 1.0f);
      glLineWidth(1.0f);
      for (int j = 0; j < nj; ++j) {
        glBegin(GL_LINE_STRIP);
        for (int i = 0; i < ni; ++i) glVertex2d(q.x(i, j), q.y(i, j) + dy);
        glEnd();
      }
      for (int i = 0; i < ni; ++i) {
        glBegin(GL_LINE_STRIP);
        for (int j = 0; j < nj; ++j) glVertex2d(q.x(i, j), q.y(i, j) + dy);
        glEnd();
      }
    }
    // The blade: a strip between matching lower and upper surface nodes (robust for cambered,
    // non-convex sections), dark grey, with a black outline.
    const int lo = q.trailing_edge_lower, up = q.trailing_edge_upper;
    glColor3f(0.25f, 0.25f, 0.27f);
    glBegin(GL_TRIANGLE_STRIP);
    for (int m = 0; lo + m <= up - m; ++m) {
      glVertex2d(q.x(lo + m, 0), q.y(lo + m, 0) + dy);
      glVertex2d(q.x(up - m, 0), q.y(up - m, 0) + dy);
    }
    glEnd();
    glColor3f(0.0f, 0.0f, 0.0f);
    glLineWidth(static_cast<float>(s_.supersample));
    glBegin(GL_LINE_LOOP);
    for (int i = lo; i <= up; ++i) glVertex2d(q.x(i, 0), q.y(i, 0) + dy);
    glEnd();
  }

  void annotate(cv::Mat& image, const cascade_frame& f) const {
    const int w = image.cols, h = image.rows;
    const auto font = cv::FONT_HERSHEY_SIMPLEX;
    const double scale = h / 720.0;
    // Colour bar.
    const int bar_x = static_cast<int>(0.89 * w), bar_w = static_cast<int>(0.025 * w);
    const int bar_top = static_cast<int>(0.12 * h), bar_bottom = static_cast<int>(0.88 * h);
    for (int y = bar_top; y <= bar_bottom; ++y) {
      const rgb c = cool_warm(1.0 - static_cast<double>(y - bar_top) / (bar_bottom - bar_top));
      cv::line(image, {bar_x, y}, {bar_x + bar_w, y}, cv::Scalar(255 * c.b, 255 * c.g, 255 * c.r));
    }
    cv::rectangle(image, {bar_x, bar_top}, {bar_x + bar_w, bar_bottom}, cv::Scalar(0, 0, 0), 1);
    for (int k = 0; k <= 4; ++k) {
      const double v = s_.range.low + k * (s_.range.high - s_.range.low) / 4.0;
      const int y = bar_bottom - k * (bar_bottom - bar_top) / 4;
      char label[32];
      std::snprintf(label, sizeof label, "%+.3f", v);
      cv::line(image, {bar_x + bar_w, y}, {bar_x + bar_w + 5, y}, cv::Scalar(0, 0, 0), 1);
      cv::putText(image, label, {bar_x + bar_w + 8, y + 5}, font, 0.45 * scale, cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
    }
    cv::putText(image, s_.field_label, {bar_x, bar_top - 12}, font, 0.6 * scale, cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
    // Title and the time / blade label.
    cv::putText(image, s_.title, {20, static_cast<int>(32 * scale)}, font, 0.7 * scale, cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
    char line[256];
    int n = f.cycle >= 0 ? std::snprintf(line, sizeof line, "tau = %7.3f   cycle %d   alpha (deg):", f.tau, f.cycle)
                         : std::snprintf(line, sizeof line, "tau = %7.3f   alpha (deg):", f.tau);
    for (std::size_t k = 0; k < f.passages.size() && n < 200; ++k)
      n += std::snprintf(line + n, sizeof line - static_cast<std::size_t>(n), "  %zu: %+.3f", k + 1, f.passages[k].alpha_deg);
    cv::putText(image, line, {20, h - static_cast<int>(18 * scale)}, font, 0.55 * scale, cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
  }

  scene_settings s_;
  offscreen_context context_;
  cv::Mat filtered_;  // the filtered-down RGBA frame, its buffer reused
};

}  // namespace tdflutter::render
