#pragma once
/// \file time_series.hpp  A ParaView data collection (.pvd) listing files per time step and part,
///                        so a series of .vts files opens as one animated data set.

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "tdflutter/core/config.hpp"
#include "tdflutter/core/error.hpp"
#include "tdflutter/io/atomic_file.hpp"

namespace tdflutter::io {

struct series_entry {
  double time = 0.0;
  int part = 0;               ///< e.g. the passage
  std::filesystem::path file;  ///< relative to the .pvd's folder
};

TDFLUTTER_INLINE void write_pvd(const std::filesystem::path& path, const std::vector<series_entry>& entries)
#if TDFLUTTER_DEFINITIONS
{
  atomic_ofstream out(path);
  out.precision(12);
  out << "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n<Collection>\n";
  for (const auto& e : entries)
    out << "  <DataSet timestep=\"" << e.time << "\" group=\"\" part=\"" << e.part << "\" file=\"" << e.file.generic_string()
        << "\"/>\n";
  out << "</Collection>\n</VTKFile>\n";
  out.commit();
}
#else
;
#endif

}  // namespace tdflutter::io
