#pragma once
/// \file grid_files.hpp  Grids (and nodal fields) as files ParaView and Tecplot open: VTK XML
///                       structured grids (.vts) and 2-D Plot3D (ASCII, whole format).

#include <Eigen/Core>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "tdflutter/core/config.hpp"
#include "tdflutter/core/error.hpp"
#include "tdflutter/io/atomic_file.hpp"
#include "tdflutter/grid/curvilinear_grid.hpp"

namespace tdflutter::io {

/// A named scalar per node, f(i, j).
struct nodal_field {
  std::string name;
  std::function<double(int, int)> value;
};



/// Writes a VTK XML StructuredGrid (ASCII) with z = 0 and the given point fields.
TDFLUTTER_INLINE void write_vts(const std::filesystem::path& path, const grid::curvilinear_grid& g,
                                const std::vector<nodal_field>& fields = {})
#if TDFLUTTER_DEFINITIONS
{
  atomic_ofstream out(path);
  out.precision(17);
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
  out.commit();
}
#else
;
#endif

/// A structured grid and its named point fields, as read back from a .vts.
struct vts_data {
  Eigen::ArrayXXd x, y;
  std::vector<std::pair<std::string, Eigen::ArrayXXd>> fields;
  [[nodiscard]] const Eigen::ArrayXXd* field(const std::string& name) const {
    for (const auto& f : fields)
      if (f.first == name) return &f.second;
    return nullptr;
  }
};

/// Reads a VTK XML StructuredGrid in the ASCII form write_vts produces (one piece, z ignored).
[[nodiscard]] TDFLUTTER_INLINE vts_data read_vts(const std::filesystem::path& path)
#if TDFLUTTER_DEFINITIONS
{
  std::ifstream in(path);
  if (!in) throw invalid_input("cannot open '" + path.string() + "'");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto fail = [&](const std::string& why) { return invalid_input(path.string() + ": " + why); };
  const auto extent = text.find("WholeExtent=\"");
  if (extent == std::string::npos) throw fail("no WholeExtent (not a StructuredGrid .vts?)");
  int i0 = 0, i1 = 0, j0 = 0, j1 = 0;
  if (std::sscanf(text.c_str() + extent + 13, "%d %d %d %d", &i0, &i1, &j0, &j1) != 4 || i1 < i0 || j1 < j0)
    throw fail("unreadable WholeExtent");
  const int ni = i1 - i0 + 1, nj = j1 - j0 + 1;
  vts_data d;
  std::size_t at = 0;
  while ((at = text.find("<DataArray", at)) != std::string::npos) {
    const auto close = text.find('>', at);
    if (close == std::string::npos) throw fail("unterminated DataArray");
    const std::string tag = text.substr(at, close - at);
    const auto name_at = tag.find("Name=\"");
    const bool points = name_at == std::string::npos;
    const int components = points ? 3 : 1;
    std::istringstream values(text.substr(close + 1, text.find("</DataArray>", close) - close - 1));
    Eigen::ArrayXXd a(ni, nj), b(ni, nj);
    for (int j = 0; j < nj; ++j)
      for (int i = 0; i < ni; ++i) {
        double v[3] = {0, 0, 0};
        for (int c = 0; c < components; ++c)
          if (!(values >> v[c])) throw fail("too few values in a DataArray");
        a(i, j) = v[0];
        b(i, j) = v[1];
      }
    if (points) {
      d.x = std::move(a);
      d.y = std::move(b);
    } else {
      const auto end = tag.find('"', name_at + 6);
      d.fields.emplace_back(tag.substr(name_at + 6, end - name_at - 6), std::move(a));
    }
    at = close;
  }
  if (d.x.size() == 0) throw fail("no Points");
  return d;
}
#else
;
#endif

/// Writes a 2-D, single-block, whole-format ASCII Plot3D grid: ni nj, then all x, then all y,
/// i fastest (Fortran order).
TDFLUTTER_INLINE void write_plot3d(const std::filesystem::path& path, const grid::curvilinear_grid& g)
#if TDFLUTTER_DEFINITIONS
{
  atomic_ofstream out(path);
  out.precision(17);
  out << g.ni() << ' ' << g.nj() << '\n';
  for (const auto* a : {&g.x(), &g.y()})
    for (int j = 0; j < g.nj(); ++j)
      for (int i = 0; i < g.ni(); ++i) out << (*a)(i, j) << '\n';
  out.commit();
}
#else
;
#endif

/// Reads what write_plot3d wrote (for round-trip tests and for user-supplied grids).
[[nodiscard]] TDFLUTTER_INLINE grid::curvilinear_grid read_plot3d(const std::filesystem::path& path)
#if TDFLUTTER_DEFINITIONS
{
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
#else
;
#endif

}  // namespace tdflutter::io
