#include "veridem/app/collide.hpp"

namespace veridem {

CollideResult collide(const CollideInput& input) {
  return with_precision(input.precision, [&]<class T>() { return collide_in<T>(input); });
}

}  // namespace veridem
