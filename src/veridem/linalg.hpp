// Small fixed-size vectors and tensors (Eigen), for every scalar type.
#pragma once

#include "veridem/precision.hpp"

#include <Eigen/Core>
#include <boost/multiprecision/eigen.hpp>

namespace veridem {
template <class T> using Vec3 = Eigen::Matrix<T, 3, 1>;
template <class T> using Mat3 = Eigen::Matrix<T, 3, 3>;

// Element-wise conversion between precisions: widening is exact, narrowing
// rounds once, to nearest.
template <class To, class From> Vec3<To> convert(const Vec3<From>& v) {
  return Vec3<To>(To(v.x()), To(v.y()), To(v.z()));
}
}  // namespace veridem
