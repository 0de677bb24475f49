// The part of the library in bin50 that depends on the contact law
// (app/library_instances.hpp).  One translation unit per precision and part
// keeps compile time and memory per unit small (docs/building.md).
#include "veridem/app/library_instances.hpp"

namespace veridem {
VERIDEM_LIBRARY_IN(bin50)
}  // namespace veridem
