// A 3x3 linear system y' = A y and its scalar outputs g = c . y as closed-form
// modal responses (modal_response.hpp).
//
// The characteristic polynomial det(l I - A) = l^3 + a2 l^2 + a1 l + a0 has
//   a2 = -tr A,  a1 = sum of the principal 2x2 minors,  a0 = -det A.
// An output g = c . y has g(0) = c . y0, g'(0) = c . A y0, g''(0) = c . A^2 y0,
// which fix its modal coefficients (M2).
#pragma once

#include "reference/detail/characteristic_cubic.hpp"
#include "reference/detail/modal_response.hpp"
#include "reference/real.hpp"

#include <array>

namespace veridem::reference::detail {

using Vec3 = std::array<Real, 3>;
using Mat3 = std::array<Vec3, 3>;  // row-major: A[row][column]

inline Vec3 multiply(const Mat3& A, const Vec3& y) {
  Vec3 r{};
  for (int i = 0; i < 3; ++i) r[i] = A[i][0] * y[0] + A[i][1] * y[1] + A[i][2] * y[2];
  return r;
}

inline Real dot(const Vec3& c, const Vec3& y) { return c[0] * y[0] + c[1] * y[1] + c[2] * y[2]; }

struct CharacteristicCoefficients {
  Real a2, a1, a0;
};

inline CharacteristicCoefficients characteristic_coefficients(const Mat3& A) {
  const auto minor = [&A](int i, int j) { return A[i][i] * A[j][j] - A[i][j] * A[j][i]; };
  const Real det = A[0][0] * minor(1, 2) - A[0][1] * (A[1][0] * A[2][2] - A[1][2] * A[2][0]) +
                   A[0][2] * (A[1][0] * A[2][1] - A[1][1] * A[2][0]);
  return {-(A[0][0] + A[1][1] + A[2][2]), minor(0, 1) + minor(0, 2) + minor(1, 2), -det};
}

// The output c . y(t) of y' = A y, y(0) = y0, whose characteristic roots are `roots`.
inline ScalarResponse output_response(const FactoredCubic& roots, const Mat3& A, const Vec3& y0, const Vec3& c) {
  const Vec3 y1 = multiply(A, y0);
  const Vec3 y2 = multiply(A, y1);
  return ScalarResponse(roots, dot(c, y0), dot(c, y1), dot(c, y2));
}

}  // namespace veridem::reference::detail
