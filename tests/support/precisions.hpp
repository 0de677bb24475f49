// The five precisions, for typed tests, and tolerances derived from them.
#pragma once

#include "veridem/precision.hpp"

#include <gtest/gtest.h>

namespace veridem::testing {

using AllPrecisions = ::testing::Types<float, double, long double, float128, bin50>;

// gtest prints typed-test names with these.
struct PrecisionName {
  template <class T> static std::string GetName(int) { return std::string(precision_name<T>()); }
};

}  // namespace veridem::testing
