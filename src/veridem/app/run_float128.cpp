// The library in float128 (app/library_instances.hpp).  One translation unit per
// precision keeps compile time and memory per unit small (docs/building.md).
#include "veridem/app/library_instances.hpp"

namespace veridem {
VERIDEM_LIBRARY_IN(float128)
}  // namespace veridem
