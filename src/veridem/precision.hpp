// The scalar types veridem runs in, and precision-generic helpers.
//
// Every physics routine is a template on the scalar T; this file is the one
// place that lists the types.  Rules for generic code (see docs/model.md):
//   * write `using std::sqrt; sqrt(x)`, never `std::sqrt(x)` (no Boost overload);
//   * never multiply by a double literal (`0.5 * x` silently rounds a quad
//     computation through double): write `x / 2` or `T(1) / 2`;
//   * constants come from boost::math::constants.
#pragma once

#include <boost/math/constants/constants.hpp>
#include <boost/multiprecision/cpp_bin_float.hpp>
#include <boost/multiprecision/float128.hpp>

#include <limits>
#include <string>
#include <string_view>

namespace veridem {

using float128 = boost::multiprecision::float128;
// cpp_bin_float_50 rather than cpp_dec_float_50: binary (no hidden guard
// digits) and without expression templates in Boost 1.74.
using bin50 = boost::multiprecision::cpp_bin_float_50;

enum class Precision { single, double_, long_double, quad, bin50 };

// Scene and command-line names of the precisions, in increasing accuracy.
inline constexpr std::string_view precision_names[] = {"float", "double", "long_double", "float128",
                                                       "bin50"};

template <class T> struct PrecisionOf;
template <> struct PrecisionOf<float> { static constexpr Precision value = Precision::single; };
template <> struct PrecisionOf<double> { static constexpr Precision value = Precision::double_; };
template <> struct PrecisionOf<long double> { static constexpr Precision value = Precision::long_double; };
template <> struct PrecisionOf<float128> { static constexpr Precision value = Precision::quad; };
template <> struct PrecisionOf<bin50> { static constexpr Precision value = Precision::bin50; };

template <class T> constexpr std::string_view precision_name() {
  return precision_names[static_cast<int>(PrecisionOf<T>::value)];
}

template <class T> T eps() { return std::numeric_limits<T>::epsilon(); }
template <class T> constexpr int max_digits10() { return std::numeric_limits<T>::max_digits10; }

template <class T> T pi() { return boost::math::constants::pi<T>(); }

// Exact conversion of a decimal string (never through double).
template <class T> T from_decimal(const std::string& text) {
  if constexpr (std::is_floating_point_v<T>) {
    if constexpr (std::is_same_v<T, float>) return std::stof(text);
    else if constexpr (std::is_same_v<T, double>) return std::stod(text);
    else return std::stold(text);
  } else {
    return T(text);
  }
}

// Decimal text that reads back to the same value: scientific notation with
// max_digits10 digits after the point (one more than needed, not the shortest).
std::string to_decimal(float x);
std::string to_decimal(double x);
std::string to_decimal(long double x);
std::string to_decimal(const float128& x);
std::string to_decimal(const bin50& x);

// Runs f.template operator()<T>() with T the scalar named by p.  The only
// place a run chooses its precision: once, outside every loop.
template <class F> decltype(auto) with_precision(Precision p, F&& f) {
  switch (p) {
    case Precision::single: return f.template operator()<float>();
    case Precision::double_: return f.template operator()<double>();
    case Precision::long_double: return f.template operator()<long double>();
    case Precision::quad: return f.template operator()<float128>();
    case Precision::bin50: return f.template operator()<bin50>();
  }
  __builtin_unreachable();
}

// MACRO(how, T) for each of the five precisions: the explicit instantiations
// of what the library compiles once per precision (docs/building.md), with
// `how` = extern for the declarations that keep other files from compiling
// their own copies.
#define VERIDEM_FOR_EACH_PRECISION(MACRO, how) \
  MACRO(how, float) MACRO(how, double) MACRO(how, long double) MACRO(how, float128) MACRO(how, bin50)

// from_decimal, compiled once per precision in precision.cpp.  (Boost's own
// decimal reading and writing for bin50 is still compiled in nearly every
// file: its inline code is used through bin50's constructors, str() and
// numeric_limits, which no declaration here can keep out; docs/building.md.)
#define VERIDEM_FROM_DECIMAL(how, T) how template T from_decimal<T>(const std::string&);
VERIDEM_FOR_EACH_PRECISION(VERIDEM_FROM_DECIMAL, extern)

}  // namespace veridem
