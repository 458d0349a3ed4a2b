#pragma once
// samples/tdflutter/render_command.hpp — `tdflutter render`: a saved run's ParaView series
// (vtk/flow.pvd) rendered again, as frames and a video of any of its fields.

#include <cmath>
#include <cstdio>
#include <fstream>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include <tdflutter/io/grid_files.hpp>

namespace cli {

#ifdef TDFLUTTER_HAS_RENDER
/// The frames of a saved series: its times are the frames, its parts the passages; each
/// passage's α from its chord (leading edge → trailing edge) against the mean grid's (nose-up
/// turns the chord clockwise).
inline std::vector<render::cascade_frame> read_series(const fs::path& vtk, const grid::cascade_c_grid& mean,
                                                      const std::string& field_name) {
  const auto& layout = mean.layout;
  const auto chord_angle = [&](const Eigen::ArrayXXd& x, const Eigen::ArrayXXd& y) {
    return std::atan2(y(layout.trailing_edge_lower, 0) - y(layout.leading_edge, 0),
                      x(layout.trailing_edge_lower, 0) - x(layout.leading_edge, 0));
  };
  const double mean_angle = chord_angle(mean.grid.x(), mean.grid.y());
  std::ifstream pvd(vtk / "flow.pvd");
  if (!pvd) throw invalid_input("no ParaView series " + (vtk / "flow.pvd").string() + " (run `tdflutter flutter` or `respond` first)");
  std::vector<render::cascade_frame> frames;
  for (std::string line; std::getline(pvd, line);) {
    const auto t = line.find("timestep=\""), f = line.find("file=\"");
    if (t == std::string::npos || f == std::string::npos) continue;
    const double tau = std::stod(line.substr(t + 10));
    const std::string file = line.substr(f + 6, line.find('"', f + 6) - f - 6);
    if (frames.empty() || frames.back().tau != tau) frames.push_back({tau, -1, {}});  // the cycle is not saved
    const auto d = io::read_vts(vtk / file);
    const auto* values = d.field(field_name);
    if (values == nullptr) throw invalid_input(file + " has no field '" + field_name + "'");
    render::passage_snapshot s{d.x, d.y, *values, layout.trailing_edge_lower, layout.trailing_edge_upper, 0.0};
    s.alpha_deg = (mean_angle - chord_angle(s.x, s.y)) * 180.0 / std::numbers::pi;
    frames.back().passages.push_back(std::move(s));
  }
  if (frames.empty()) throw invalid_input((vtk / "flow.pvd").string() + " lists no data sets");
  return frames;
}

inline int render_command(const options& o) {
  const auto cf = case_file::read(o.case_path, o.overrides);
  const auto& c = cf.analysis.cascade;
  const fs::path run_dir = o.run_dir;
  const std::string field_name = o.field == "cp" ? "Cp" : o.field == "mach" ? "Mach" : o.field;
  const auto frames = read_series(run_dir / "vtk", grid::make_c_grid(c.section, c.grid), field_name);
  const auto& pictures = render::load_plugin(TDFLUTTER_RENDER_PLUGIN_RELATIVE_DIR);
  if (pictures.table == nullptr) throw std::runtime_error("render: " + pictures.error);
  const fs::path out = o.output.empty() ? run_dir / ("render_" + o.field) : fs::path(o.output);
  const auto report = pictures.table->frames(out, "flutter_" + o.field, frames, cf.render, c.grid.gap, o.field,
                                             c.name + " (re-rendered from " + run_dir.filename().string() + ")");
  std::printf("%s: %s\n", field_name.c_str(), report.c_str());
  return 0;
}
#else
inline int render_command(const options&) {
  std::fprintf(stderr, "tdflutter render: built without the render target (libopencv-dev, libosmesa6-dev)\n");
  return 2;
}
#endif

}  // namespace cli
