// A render module "from another build": the entry point the CLI looks for, with the stamp of a
// table version no build has (0) in front of the layout render::plugin starts with. The CLI must
// refuse it by its stamp before calling anything (tests/CMakeLists.txt,
// cli.steady.refuses_a_render_module_from_another_build). It includes nothing of tdflutter on
// purpose: an old module does not see today's headers either.
#include <cstddef>

namespace {
struct old_table {
  int version = 0;
  std::size_t sizes[6] = {1, 2, 3, 4, 5, 6};
  void* entries[4] = {};
};
const old_table table;
}  // namespace

extern "C" __attribute__((visibility("default"))) const void* tdflutter_render_plugin() { return &table; }
