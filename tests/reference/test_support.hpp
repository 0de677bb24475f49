// Helpers shared by the reference self-tests.
#pragma once

#include "reference/collision_model.hpp"
#include "reference/real.hpp"

#include <gtest/gtest.h>

#include <limits>
#include <sstream>
#include <string>

namespace veridem::reference::testing {

inline const Real kEps = std::numeric_limits<Real>::epsilon();  // ~5.3e-51

inline std::string str(const Real& x) {
  std::ostringstream os;
  os.precision(12);
  os << x;
  return os.str();
}

// |a - b| <= tol, printing both at 50 digits on failure.
inline ::testing::AssertionResult near(const Real& a, const Real& b, const Real& tol) {
  using std::abs;
  if (abs(a - b) <= tol) return ::testing::AssertionSuccess();
  std::ostringstream os;
  os.precision(50);
  os << a << " vs " << b << ": |diff| = " << Real(abs(a - b)) << " > tol = " << tol;
  return ::testing::AssertionFailure() << os.str();
}

inline ::testing::AssertionResult near_rel(const Real& a, const Real& b, const Real& rel_tol) {
  using std::abs;
  return near(a, b, rel_tol * abs(b));
}

// A head-on pair of spheres of density rho.
inline CollisionSetup sphere_pair(const Real& r1, const Real& r2, const Real& rho, const Real& k, const Real& gamma,
                                  const Real& gamma_b, ContactEnd end, const Real& v1 = Real(1),
                                  const Real& v2 = Real(-1), const Real& gap = Real(0)) {
  return {r1, r2, mass_of_sphere(r1, rho), mass_of_sphere(r2, rho), k, gamma, gamma_b, gap, v1, v2, end};
}

inline Real reduced_mass(const CollisionSetup& s) { return s.m1 * s.m2 / (s.m1 + s.m2); }

}  // namespace veridem::reference::testing
