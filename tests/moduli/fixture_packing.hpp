// The relaxed random packing the moduli tests share: 128 spheres at volume
// fraction 0.75 (tests/moduli/packing-128.toml), relaxed to r_F <= 1e-11,
// written once per test run by the ctest fixture moduli_packing to
// VERIDEM_PACKING_FILE (tests/moduli/CMakeLists.txt).
#pragma once

#include "veridem/io/state_reader.hpp"

namespace veridem::testing {

inline const System<double>& fixture_packing() {
  static const System<double> s = read_state<double>(VERIDEM_PACKING_FILE);
  return s;
}

}  // namespace veridem::testing
