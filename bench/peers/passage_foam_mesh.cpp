// bench/peers/passage_foam_mesh.cpp — a case's passage C-grid as an OpenFOAM polyMesh, for the
// peer run on the real problem (bench/peers/openfoam_passage.sh): the same nodes as tdflutter's
// grid, one layer of hexahedra (OpenFOAM's 2D), the wake cut closed into interior faces, the two
// periodic lines a cyclic pair translated by the gap (node i of the lower line is node ni−1−i of
// the upper, so face k of one patch is face k of the other).
//
//   passage_foam_mesh CASE.toml OUT_DIR [--set table.key=value …]
//
// Writes OUT_DIR/constant/polyMesh/{points,faces,owner,neighbour,boundary}; patches: blade
// (wall), inlet, outlet, periodic_lower and periodic_upper (cyclic), frontAndBack (empty).
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <tuple>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>  // cross
#include <tdflutter/case_file/case_file.hpp>
#include <tdflutter/grid/c_grid.hpp>

namespace {

using namespace tdflutter;
namespace fs = std::filesystem;

struct foam_face {
  std::array<int, 4> points;
  int owner = -1, neighbour = -1;
};

void header(std::ofstream& f, const char* cls, const char* object, const std::string& note = {}) {
  f << "FoamFile\n{\n    version 2.0;\n    format ascii;\n    class " << cls << ";\n";
  if (!note.empty()) f << "    note \"" << note << "\";\n";
  f << "    location \"constant/polyMesh\";\n    object " << object << ";\n}\n\n";
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: passage_foam_mesh CASE.toml OUT_DIR [--set table.key=value ...]\n");
    return 2;
  }
  std::vector<std::string> overrides;
  for (int k = 3; k + 1 < argc; k += 2)
    if (std::string(argv[k]) == "--set") overrides.emplace_back(argv[k + 1]);
  const auto cf = case_file::read(argv[1], overrides);
  const auto& c = cf.analysis.cascade;
  const auto g = grid::make_c_grid(c.section, c.grid);
  const auto& L = g.layout;
  const int ni = L.ni, nj = L.nj;
  const auto& X = g.grid.x();
  const auto& Y = g.grid.y();
  if (L.inlet_last != L.mirror(L.inlet_first)) {
    std::fprintf(stderr, "passage_foam_mesh: the inlet segment is not symmetric in i (%d, %d)\n", L.inlet_first, L.inlet_last);
    return 1;
  }
  // 2D nodes: the wake cut's nodes (j = 0, i ≤ trailing edge lower) are their mirrors' nodes.
  std::vector<int> node(static_cast<std::size_t>(ni) * nj, -1);
  std::vector<Eigen::Vector2d> xy;
  const auto at = [&](int i, int j) -> int& { return node[static_cast<std::size_t>(i) + static_cast<std::size_t>(ni) * j]; };
  for (int j = 0; j < nj; ++j)
    for (int i = 0; i < ni; ++i) {
      if (j == 0 && i >= L.mirror(L.trailing_edge_lower)) {
        const int m = L.mirror(i);
        if (std::hypot(X(i, 0) - X(m, 0), Y(i, 0) - Y(m, 0)) > 1e-12) {
          std::fprintf(stderr, "passage_foam_mesh: wake node %d is not node %d\n", i, m);
          return 1;
        }
        at(i, j) = at(m, 0);
        continue;
      }
      at(i, j) = static_cast<int>(xy.size());
      xy.emplace_back(X(i, j), Y(i, j));
    }
  const int n2 = static_cast<int>(xy.size());
  const double dz = 0.01;
  const auto p3 = [&](int n, int layer) { return n + layer * n2; };
  const auto cell = [&](int i, int j) { return i + (ni - 1) * j; };
  const auto point = [&](int p) {
    const int n = p % n2;
    return Eigen::Vector3d(xy[static_cast<std::size_t>(n)].x(), xy[static_cast<std::size_t>(n)].y(), p < n2 ? 0.0 : dz);
  };
  const auto centre = [&](int i, int j) -> Eigen::Vector3d {  // a value, not an expression of a temporary
    return 0.25 * (Eigen::Vector3d(X(i, j) + X(i + 1, j) + X(i, j + 1) + X(i + 1, j + 1),
                                   Y(i, j) + Y(i + 1, j) + Y(i, j + 1) + Y(i + 1, j + 1), 2.0 * dz));
  };
  // A face of the two nodes a, b (2D) extruded, its points ordered so that its normal points
  // from the owner cell's centre outwards (OpenFOAM: owner → neighbour, out of the domain).
  const auto side_face = [&](int a, int b, const Eigen::Vector3d& owner_centre, int owner, int neighbour) {
    foam_face f{{p3(a, 0), p3(b, 0), p3(b, 1), p3(a, 1)}, owner, neighbour};
    const Eigen::Vector3d mid = 0.25 * (point(f.points[0]) + point(f.points[1]) + point(f.points[2]) + point(f.points[3]));
    const Eigen::Vector3d n = (point(f.points[2]) - point(f.points[0])).cross(point(f.points[3]) - point(f.points[1]));
    if (n.dot(mid - owner_centre) < 0.0) std::reverse(f.points.begin(), f.points.end());
    return f;
  };
  std::vector<foam_face> internal, blade, inlet, outlet, lower, upper, sides;
  // ξ-faces (i constant): between cells (i−1, j) and (i, j); i = 0 and ni−1 are the exit.
  for (int j = 0; j + 1 < nj; ++j)
    for (int i = 0; i < ni; ++i) {
      const int a = at(i, j), b = at(i, j + 1);
      if (i == 0) outlet.push_back(side_face(a, b, centre(0, j), cell(0, j), -1));
      else if (i == ni - 1) outlet.push_back(side_face(a, b, centre(ni - 2, j), cell(ni - 2, j), -1));
      else internal.push_back(side_face(a, b, centre(i - 1, j), cell(i - 1, j), cell(i, j)));
    }
  // η-faces (j constant): between cells (i, j−1) and (i, j).
  for (int j = 0; j < nj; ++j)
    for (int i = 0; i + 1 < ni; ++i) {
      const int a = at(i, j), b = at(i + 1, j);
      if (j == 0) {
        const bool wake = i < L.trailing_edge_lower || i >= L.trailing_edge_upper;
        if (!wake) {
          blade.push_back(side_face(a, b, centre(i, 0), cell(i, 0), -1));
        } else if (i < L.trailing_edge_lower) {  // the lower wake's face is the upper wake's: one interior face
          const int other = L.mirror(i + 1);      // the cell across the cut
          const int lo = std::min(cell(i, 0), cell(other, 0)), hi = std::max(cell(i, 0), cell(other, 0));
          internal.push_back(side_face(a, b, lo == cell(i, 0) ? centre(i, 0) : centre(other, 0), lo, hi));
        }
      } else if (j == nj - 1) {
        const auto f = side_face(a, b, centre(i, nj - 2), cell(i, nj - 2), -1);
        // The periodic lines end one node before the inlet plane: the corner faces (from the
        // lines' last nodes to the inlet plane's first) are inflow, like the plane itself.
        if (i < L.inlet_first - 1) lower.push_back(f);
        else if (i > L.inlet_last) upper.push_back(f);
        else inlet.push_back(f);
      } else {
        internal.push_back(side_face(a, b, centre(i, j - 1), cell(i, j - 1), cell(i, j)));
      }
    }
  // Upper periodic faces in the order of their lower partners: lower face k (nodes k, k+1) is
  // the upper face of nodes ni−2−k, ni−1−k, i.e. the upper list reversed; and OpenFOAM's
  // cyclics want point 0 of a face opposite point 0 of its partner, the others in reverse order.
  std::reverse(upper.begin(), upper.end());
  std::vector<int> partner(2 * static_cast<std::size_t>(n2), -1);
  for (int i = 0; i < ni; ++i)
    for (int layer = 0; layer < 2; ++layer) partner[static_cast<std::size_t>(p3(at(i, nj - 1), layer))] = p3(at(L.mirror(i), nj - 1), layer);
  for (std::size_t k = 0; k < lower.size(); ++k) {
    const auto& q = lower[k].points;
    const auto to = [&](int p) { return partner[static_cast<std::size_t>(p)]; };
    upper[k].points = {to(q[0]), to(q[3]), to(q[2]), to(q[1])};
  }
  // Front (z = 0, normal −z) and back (z = dz, +z) of every cell.
  for (int j = 0; j + 1 < nj; ++j)
    for (int i = 0; i + 1 < ni; ++i) {
      const std::array<int, 4> q{at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1)};
      for (int layer = 0; layer < 2; ++layer) {
        foam_face f{{p3(q[0], layer), p3(q[1], layer), p3(q[2], layer), p3(q[3], layer)}, cell(i, j), -1};
        const Eigen::Vector3d n = (point(f.points[2]) - point(f.points[0])).cross(point(f.points[3]) - point(f.points[1]));
        if ((layer == 0) == (n.z() > 0.0)) std::reverse(f.points.begin(), f.points.end());
        sides.push_back(f);
      }
    }
  // Checks of what OpenFOAM will assume: every hexahedron has 6 faces, and each upper periodic
  // face is its lower partner moved by the gap, point for point in the reversed order.
  std::vector<int> faces_of(static_cast<std::size_t>((ni - 1) * (nj - 1)), 0);
  for (const auto* v : {&internal, &blade, &inlet, &outlet, &lower, &upper, &sides})
    for (const auto& q : *v) {
      ++faces_of[static_cast<std::size_t>(q.owner)];
      if (q.neighbour >= 0) ++faces_of[static_cast<std::size_t>(q.neighbour)];
    }
  for (std::size_t k = 0; k < faces_of.size(); ++k)
    if (faces_of[k] != 6) {
      std::fprintf(stderr, "passage_foam_mesh: cell %zu has %d faces\n", k, faces_of[k]);
      return 1;
    }
  if (lower.size() != upper.size()) {
    std::fprintf(stderr, "passage_foam_mesh: %zu lower and %zu upper periodic faces\n", lower.size(), upper.size());
    return 1;
  }
  for (std::size_t k = 0; k < lower.size(); ++k)
    for (int m = 0; m < 4; ++m) {
      const Eigen::Vector3d moved = point(lower[k].points[static_cast<std::size_t>(m)]) + Eigen::Vector3d(0.0, c.grid.gap, 0.0);
      if ((moved - point(upper[k].points[static_cast<std::size_t>((4 - m) % 4)])).norm() > 1e-12) {
        std::fprintf(stderr, "passage_foam_mesh: periodic face %zu, point %d is not its partner moved by the gap\n", k, m);
        return 1;
      }
    }
  std::sort(internal.begin(), internal.end(),
            [](const foam_face& a, const foam_face& b) { return std::tie(a.owner, a.neighbour) < std::tie(b.owner, b.neighbour); });

  const fs::path mesh = fs::path(argv[2]) / "constant" / "polyMesh";
  fs::create_directories(mesh);
  {
    std::ofstream f(mesh / "points");
    header(f, "vectorField", "points");
    f << 2 * n2 << "\n(\n";
    f.precision(17);
    for (int p = 0; p < 2 * n2; ++p) f << "(" << point(p).x() << " " << point(p).y() << " " << point(p).z() << ")\n";
    f << ")\n";
  }
  std::vector<const std::vector<foam_face>*> order{&internal, &blade, &inlet, &outlet, &lower, &upper, &sides};
  std::size_t total = 0;
  for (const auto* v : order) total += v->size();
  const int cells = (ni - 1) * (nj - 1);
  const std::string note = "nPoints: " + std::to_string(2 * n2) + " nCells: " + std::to_string(cells) +
                           " nFaces: " + std::to_string(total) + " nInternalFaces: " + std::to_string(internal.size());
  {
    std::ofstream f(mesh / "faces");
    header(f, "faceList", "faces");
    f << total << "\n(\n";
    for (const auto* v : order)
      for (const auto& q : *v) f << "4(" << q.points[0] << " " << q.points[1] << " " << q.points[2] << " " << q.points[3] << ")\n";
    f << ")\n";
  }
  {
    std::ofstream f(mesh / "owner");
    header(f, "labelList", "owner", note);
    f << total << "\n(\n";
    for (const auto* v : order)
      for (const auto& q : *v) f << q.owner << "\n";
    f << ")\n";
  }
  {
    std::ofstream f(mesh / "neighbour");
    header(f, "labelList", "neighbour", note);
    f << internal.size() << "\n(\n";
    for (const auto& q : internal) f << q.neighbour << "\n";
    f << ")\n";
  }
  {
    std::ofstream f(mesh / "boundary");
    header(f, "polyBoundaryMesh", "boundary");
    std::size_t start = internal.size();
    const auto patch = [&](const char* name, const std::vector<foam_face>& v, const std::string& extra) {
      f << "    " << name << "\n    {\n" << extra << "        nFaces " << v.size() << ";\n        startFace " << start << ";\n    }\n";
      start += v.size();
    };
    f << "6\n(\n";
    patch("blade", blade, "        type wall;\n");
    patch("inlet", inlet, "        type patch;\n");
    patch("outlet", outlet, "        type patch;\n");
    char sep[160];
    std::snprintf(sep, sizeof sep, "        type cyclic;\n        neighbourPatch %%s;\n        transform translational;\n"
                                   "        separationVector (0 %.17g 0);\n", c.grid.gap);
    char lo_extra[256], hi_extra[256];
    std::snprintf(lo_extra, sizeof lo_extra, sep, "periodic_upper");
    std::snprintf(hi_extra, sizeof hi_extra, sep, "periodic_lower");
    // OpenFOAM's separation vector points from this patch to its neighbour: lower → upper is +g.
    std::string hi(hi_extra);
    hi.replace(hi.find("(0 "), 3, "(0 -");
    patch("periodic_lower", lower, lo_extra);
    patch("periodic_upper", upper, hi);
    patch("frontAndBack", sides, "        type empty;\n");
    f << ")\n";
  }
  std::printf("%s: %d x %d nodes -> %d points, %d cells, %zu faces (%zu interior; blade %zu, inlet %zu, outlet %zu, "
              "periodic %zu + %zu) in %s\n",
              c.name.c_str(), ni, nj, 2 * n2, cells, total, internal.size(), blade.size(), inlet.size(), outlet.size(),
              lower.size(), upper.size(), mesh.string().c_str());
}
