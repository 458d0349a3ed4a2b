// libFuzzer target: the coordinate-file reader (grid/section_file.hpp). Any input must either
// give a section or an invalid_input naming the file and line; every other exception, a crash
// or a sanitizer report is a bug (each one found becomes a file in tests/fuzz/regressions).
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <sstream>
#include <string>
#include <string_view>

#include <tdflutter/grid/section_file.hpp>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  try {
    const auto points = tdflutter::grid::detail::read_section_points("fuzz.dat", in);
    const auto c = tdflutter::grid::section_from_points("fuzz.dat", points);
    if (c.points.size() < 10) std::abort();  // a section that was accepted has its contour
  } catch (const tdflutter::invalid_input& e) {
    if (std::string_view(e.what()).rfind("fuzz.dat:", 0) != 0) std::abort();  // must name file:line
  }
  return 0;
}
