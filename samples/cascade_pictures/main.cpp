// samples/cascade_pictures — PNG pictures for the documentation, drawn with OpenCV: each of
// the paper's default grids (three passages stacked, as the flow solver sees a group) and the
// steady surface pressure of the rotor section (the paper's fig. 9a).
//
//   cascade_pictures OUTPUT_DIR

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <numbers>
#include <string>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <tdflutter/tdflutter.hpp>

namespace {

using namespace tdflutter;
constexpr double degree = std::numbers::pi / 180.0;

/// Maps a data window onto an image with a margin.
struct frame {
  double x0, x1, y0, y1;
  int width, height, margin;
  [[nodiscard]] cv::Point at(double x, double y) const {
    return {margin + static_cast<int>((x - x0) / (x1 - x0) * (width - 2 * margin)),
            height - margin - static_cast<int>((y - y0) / (y1 - y0) * (height - 2 * margin))};
  }
};

void draw_grid(const cascade::cascade_case& c, const std::filesystem::path& file) {
  const auto g = grid::make_c_grid(c.section, c.grid);
  const double x_min = g.grid.x().minCoeff(), x_max = g.grid.x().maxCoeff();
  const double y_min = g.grid.y().minCoeff() - c.grid.gap, y_max = g.grid.y().maxCoeff() + c.grid.gap;
  const int width = 1100, margin = 25;
  const int height = static_cast<int>((width - 2 * margin) * (y_max - y_min) / (x_max - x_min)) + 2 * margin;
  const frame f{x_min, x_max, y_min, y_max, width, height, margin};
  cv::Mat image(height, width, CV_8UC3, cv::Scalar(255, 255, 255));
  const cv::Scalar colour[3] = {{200, 120, 40}, {40, 40, 200}, {40, 150, 40}};
  for (int k = -1; k <= 1; ++k) {
    const double dy = k * c.grid.gap;
    const auto p = [&](int i, int j) { return f.at(g.grid.x()(i, j), g.grid.y()(i, j) + dy); };
    for (int j = 0; j < g.grid.nj(); ++j)
      for (int i = 0; i + 1 < g.grid.ni(); ++i) cv::line(image, p(i, j), p(i + 1, j), colour[k + 1], 1, cv::LINE_AA);
    for (int i = 0; i < g.grid.ni(); ++i)
      for (int j = 0; j + 1 < g.grid.nj(); ++j) cv::line(image, p(i, j), p(i, j + 1), colour[k + 1], 1, cv::LINE_AA);
  }
  cv::putText(image, c.name + "  " + std::to_string(c.grid.ni) + " x " + std::to_string(c.grid.nj) + " per passage",
              {margin, margin + 10}, cv::FONT_HERSHEY_SIMPLEX, 0.7, {0, 0, 0}, 1, cv::LINE_AA);
  cv::imwrite(file.string(), image);
  std::printf("wrote %s\n", file.string().c_str());
}

void draw_rotor_cp(const std::filesystem::path& file) {
  const auto c = cascade::sstf_rotor_case();
  const ideal_gas gas{1.4};
  const auto g = grid::make_c_grid(c.section, c.grid);
  const auto inflow = to_conserved(inlet_state(c.inlet_mach, c.inlet_angle_deg * degree, gas), gas);
  cascade::passage_group<> group(cascade::make_passage_grid(g, c.grid.gap), 1,
                                                                    flux::euler<2>{gas}, inflow);
  group.initialize(inflow);
  const auto conv = group.converge(20000, 10.0);
  const auto& s = group.passage(0);
  const auto& l = group.layout();
  const double ct = std::cos(c.grid.stagger_deg * degree), st = std::sin(c.grid.stagger_deg * degree);
  const int width = 1000, height = 650, margin = 70;
  const double cp_lo = -0.2, cp_hi = 0.3;
  const frame f{0.0, 1.0, cp_lo, cp_hi, width, height, margin};
  cv::Mat image(height, width, CV_8UC3, cv::Scalar(255, 255, 255));
  // Axes, ticks, labels.
  cv::rectangle(image, f.at(0.0, cp_hi), f.at(1.0, cp_lo), {0, 0, 0}, 1);
  for (int k = 0; k <= 10; ++k) {
    const double x = 0.1 * k;
    cv::line(image, f.at(x, cp_lo), f.at(x, cp_lo) + cv::Point(0, 6), {0, 0, 0}, 1);
    if (k % 2 == 0)
      cv::putText(image, cv::format("%.1f", x), f.at(x, cp_lo) + cv::Point(-12, 24), cv::FONT_HERSHEY_SIMPLEX, 0.5, {0, 0, 0});
  }
  for (int k = 0; k <= 5; ++k) {
    const double y = cp_lo + 0.1 * k;
    cv::line(image, f.at(0.0, y), f.at(0.0, y) - cv::Point(6, 0), {0, 0, 0}, 1);
    cv::putText(image, cv::format("%.1f", y), f.at(0.0, y) + cv::Point(-50, 5), cv::FONT_HERSHEY_SIMPLEX, 0.5, {0, 0, 0});
  }
  cv::line(image, f.at(0.0, 0.0), f.at(1.0, 0.0), {180, 180, 180}, 1);
  cv::putText(image, "chordwise position s", {width / 2 - 90, height - 20}, cv::FONT_HERSHEY_SIMPLEX, 0.6, {0, 0, 0});
  cv::putText(image, "Cp", {15, margin - 12}, cv::FONT_HERSHEY_SIMPLEX, 0.6, {0, 0, 0});
  // Lower (pressure) and upper surfaces.
  const auto plot = [&](int first, int last, const cv::Scalar& colour) {
    for (int i = first; i < last; ++i) {
      const auto point = [&](int n) {
        const double x = s.grid().x()(n, 0), y = s.grid().y()(n, 0);
        return f.at(x * ct + y * st, 2.0 * (s.pressure(n, 0) - 1.0 / gas.gamma) / (c.inlet_mach * c.inlet_mach));
      };
      cv::line(image, point(i), point(i + 1), colour, 2, cv::LINE_AA);
    }
  };
  plot(l.trailing_edge_lower, l.leading_edge, {200, 60, 30});
  plot(l.leading_edge, l.trailing_edge_upper, {30, 30, 200});
  cv::putText(image, "lower surface", {width - 230, margin + 30}, cv::FONT_HERSHEY_SIMPLEX, 0.55, {200, 60, 30}, 1, cv::LINE_AA);
  cv::putText(image, "upper surface", {width - 230, margin + 55}, cv::FONT_HERSHEY_SIMPLEX, 0.55, {30, 30, 200}, 1, cv::LINE_AA);
  cv::putText(image, cv::format("%s, M1 = %.2f, alpha0 = %.0f deg, %d x %d, %.1f orders", "SSTF rotor (representative)",
                                c.inlet_mach, c.incidence_deg(), c.grid.ni, c.grid.nj, conv.orders_dropped()),
              {margin, 40}, cv::FONT_HERSHEY_SIMPLEX, 0.55, {0, 0, 0}, 1, cv::LINE_AA);
  cv::imwrite(file.string(), image);
  std::printf("wrote %s\n", file.string().c_str());
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: cascade_pictures OUTPUT_DIR\n");
    return 2;
  }
  try {
    const std::filesystem::path dir = argv[1];
    std::filesystem::create_directories(dir);
    draw_grid(cascade::flat_plate_case(), dir / "grid_flat_plate.png");
    draw_grid(cascade::sstf_rotor_case(), dir / "grid_sstf_rotor.png");
    draw_grid(cascade::sstf_stator_case(), dir / "grid_sstf_stator.png");
    draw_rotor_cp(dir / "cp_sstf_rotor.png");
  } catch (const std::exception& e) {
    std::fprintf(stderr, "cascade_pictures: %s\n", e.what());
    return 1;
  }
  return 0;
}
