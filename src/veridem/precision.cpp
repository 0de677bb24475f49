#include "veridem/precision.hpp"

#include <sstream>

namespace veridem {
namespace {
template <class T> std::string stream_decimal(const T& x) {
  std::ostringstream out;
  out.precision(max_digits10<T>());
  out << std::scientific << x;
  return out.str();
}
}  // namespace

std::string to_decimal(float x) { return stream_decimal(x); }
std::string to_decimal(double x) { return stream_decimal(x); }
std::string to_decimal(long double x) { return stream_decimal(x); }
std::string to_decimal(const float128& x) { return x.str(max_digits10<float128>(), std::ios_base::scientific); }
std::string to_decimal(const bin50& x) { return x.str(max_digits10<bin50>(), std::ios_base::scientific); }

VERIDEM_FOR_EACH_PRECISION(VERIDEM_FROM_DECIMAL, )
}  // namespace veridem
