// veridem::reference::Real — the working scalar of the reference module.
//
// 50 significant decimal digits (binary significand of 168 bits, machine
// epsilon ~ 1e-50), expression templates off so that `auto` and generic code
// behave like built-in floating point. All reference predictions that are
// not templated on a scalar type are computed in this type.
//
// Generic-code rules used throughout reference/:
//   * call elementary functions unqualified after `using std::sqrt;` etc., so
//     that argument-dependent lookup finds the Boost.Multiprecision overloads;
//   * never write double literals such as 0.5 in Real arithmetic: write
//     Real(1) / 2, which is exact.
#pragma once

#include <boost/multiprecision/cpp_bin_float.hpp>

namespace veridem::reference {

using Real = boost::multiprecision::cpp_bin_float_50;

}  // namespace veridem::reference
