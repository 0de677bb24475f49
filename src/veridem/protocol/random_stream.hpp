// The run's only source of randomness: a seeded 64-bit Mersenne twister
// (its output sequence is fixed by the C++ standard) turned into uniform
// numbers by bit manipulation, not by std::uniform_real_distribution (whose
// algorithm the standard leaves to the library).  Each draw is a multiple of
// 2^-53 in [0, 1): exact in every precision from double up, so all
// precisions start from the same initial state.
#pragma once

#include <cstdint>
#include <random>

namespace veridem {

class RandomStream {
 public:
  explicit RandomStream(std::uint64_t seed) : engine_(seed) {}
  double uniform() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }

 private:
  std::mt19937_64 engine_;
};

}  // namespace veridem
