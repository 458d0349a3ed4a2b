#pragma once
/// \file grid_files.hpp  Grids (and nodal fields) as files ParaView and Tecplot open: VTK XML
///                       structured grids (.vts) and 2-D Plot3D (ASCII, whole format).

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "tdflutter/core/error.hpp"
#include "tdflutter/grid/curvilinear_grid.hpp"

namespace tdflutter::io {

/// A named scalar per node, f(i, j).
struct nodal_field {
  std::string name;
  std::function<double(int, int)> value;
};

namespace detail {
inline std::ofstream open_for_writing(const std::filesystem::path& path) {
  std::ofstream out(path);
  if (!out) throw invalid_input("cannot open '" + path.string() + "' for writing");
  out.precision(17);
  return out;
}
}  // namespace detail

/// Writes a VTK XML StructuredGrid (ASCII) with z = 0 and the given point fields.
inline void write_vts(const std::filesystem::path& path, const grid::curvilinear_grid& g,
                      const std::vector<nodal_field>& fields = {}) {
  auto out = detail::open_for_writing(path);
  const int ni = g.ni(), nj = g.nj();
  out << "<?xml version=\"1.0\"?>\n<VTKFile type=\"StructuredGrid\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
      << "<StructuredGrid WholeExtent=\"0 " << ni - 1 << " 0 " << nj - 1 << " 0 0\">\n"
      << "<Piece Extent=\"0 " << ni - 1 << " 0 " << nj - 1 << " 0 0\">\n<PointData>\n";
  for (const auto& f : fields) {
    out << "<DataArray type=\"Float64\" Name=\"" << f.name << "\" format=\"ascii\">\n";
    for (int j = 0; j < nj; ++j)
      for (int i = 0; i < ni; ++i) out << f.value(i, j) << '\n';
    out << "</DataArray>\n";
  }
  out << "</PointData>\n<Points>\n<DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n";
  for (int j = 0; j < nj; ++j)
    for (int i = 0; i < ni; ++i) out << g.x()(i, j) << ' ' << g.y()(i, j) << " 0\n";
  out << "</DataArray>\n</Points>\n</Piece>\n</StructuredGrid>\n</VTKFile>\n";
  if (!out) throw invalid_input("writing '" + path.string() + "' failed");
}

/// Writes a 2-D, single-block, whole-format ASCII Plot3D grid: ni nj, then all x, then all y,
/// i fastest (Fortran order).
inline void write_plot3d(const std::filesystem::path& path, const grid::curvilinear_grid& g) {
  auto out = detail::open_for_writing(path);
  out << g.ni() << ' ' << g.nj() << '\n';
  for (const auto* a : {&g.x(), &g.y()})
    for (int j = 0; j < g.nj(); ++j)
      for (int i = 0; i < g.ni(); ++i) out << (*a)(i, j) << '\n';
  if (!out) throw invalid_input("writing '" + path.string() + "' failed");
}

/// Reads what write_plot3d wrote (for round-trip tests and for user-supplied grids).
[[nodiscard]] inline grid::curvilinear_grid read_plot3d(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw invalid_input("cannot open Plot3D file '" + path.string() + "'");
  int ni = 0, nj = 0;
  if (!(in >> ni >> nj) || ni < 3 || nj < 3)
    throw invalid_input("Plot3D file '" + path.string() + "': expected a 2-D header 'ni nj' with ni, nj >= 3");
  Eigen::ArrayXXd x(ni, nj), y(ni, nj);
  for (auto* a : {&x, &y})
    for (int j = 0; j < nj; ++j)
      for (int i = 0; i < ni; ++i)
        if (!(in >> (*a)(i, j)))
          throw invalid_input("Plot3D file '" + path.string() + "': ran out of coordinates at node (" +
                              std::to_string(i) + ", " + std::to_string(j) + ")");
  return {std::move(x), std::move(y)};
}

}  // namespace tdflutter::io
