#include "veridem/app/measure.hpp"

#include "veridem/io/state_reader.hpp"

namespace veridem {

ModuliReport measure_moduli(const ModuliRequest& request) {
  const Precision p = request.lattice.empty() ? read_precision(request.state_file) : request.precision;
  return with_precision(p, [&]<class T>() { return measure_moduli_in<T>(request); });
}

}  // namespace veridem
