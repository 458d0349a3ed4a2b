// libFuzzer target: the case-file reader and validator. Any input must either give a case or
// a case_file_error with a message; every other exception, a crash or a sanitizer report is a
// bug (each one found becomes a file in tests/fuzz/regressions, replayed by ctest).
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string_view>

#include <tdflutter/case_file/case_file.hpp>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    const auto c = tdflutter::case_file::read_text(text, "fuzz.toml");
    (void)c;
  } catch (const tdflutter::case_file::case_file_error& e) {
    if (std::string_view(e.what()).empty()) std::abort();  // an error must say something
  }
  return 0;
}
