// The part of the library in double that does not depend on the contact law
// (app/model_free_instances.hpp).
#include "veridem/app/model_free_instances.hpp"

namespace veridem {
VERIDEM_MODEL_FREE_IN(double)
}  // namespace veridem
