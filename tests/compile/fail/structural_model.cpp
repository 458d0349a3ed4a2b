// expect: Structure must model tdflutter::structural_model
// A structure needs M, C, K, the generalized forces of the section loads and its pose.
#include <tdflutter/cascade/aeroelastic_cascade.hpp>

struct no_structure {
  static constexpr int dofs = 1;
};
static_assert(sizeof(tdflutter::cascade::aeroelastic_cascade<no_structure>) > 0);
