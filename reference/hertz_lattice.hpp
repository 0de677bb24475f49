// Exact elastic constants of a pre-compressed FCC lattice of equal spheres
// with a general central contact law (SI units; conventions of
// lattice_elastic_constants.hpp), used for the Hertzian spring.
//
// For central pair forces the affine (Born) constants of one sphere's half
// shell are sums over bonds of k_n |l|^2 n n n n and f |l| (n n and n n n n)
// terms (affine_stiffness.hpp), linear in the bond's stiffness k_n = df/d delta
// and its force f.  The FCC forms of lattice_elastic_constants.hpp, written
// with f = k x r (x = delta0 / r, r = 2R - delta0), are therefore the general
// ones with k -> k_n and k x -> f / r:
//   p0 = 2 sqrt2 f / r^2
//   K  = (2 sqrt2 / (3 r)) (k_n + 2 f / r)
//   G  = C11 - C12 = (k_n - 7 f / r) / (sqrt2 r)
// and A1 = A2 = 0 (cubic symmetry); an FCC lattice relaxes nothing (every
// sphere is a centre of inversion).  For the Hertzian spring of two spheres of
// radius R: R* = R/2, f = (4/3) E* sqrt(R*) delta0^(3/2), k_n = 2 E* sqrt(R* delta0).
#pragma once

#include <boost/math/constants/constants.hpp>

#include <cmath>

namespace veridem::reference {

template <class T> struct FccModuli {
  T pressure, B, G;  // [Pa]; A1 = A2 = 0
};

template <class T> FccModuli<T> fcc_moduli_of_bond(const T& radius, const T& overlap, const T& force, const T& stiffness) {
  const T root2 = boost::math::constants::root_two<T>();
  const T r = 2 * radius - overlap;
  return {2 * root2 * force / (r * r), 2 * root2 * (stiffness + 2 * force / r) / (3 * r),
          (stiffness - 7 * force / r) / (root2 * r)};
}

template <class T> FccModuli<T> hertz_fcc_moduli(const T& radius, const T& overlap, const T& effective_modulus) {
  using std::sqrt;
  const T reduced_radius = radius / 2;
  const T force = 4 * effective_modulus * sqrt(reduced_radius) * overlap * sqrt(overlap) / 3;
  const T stiffness = 2 * effective_modulus * sqrt(reduced_radius * overlap);
  return fcc_moduli_of_bond(radius, overlap, force, stiffness);
}

}  // namespace veridem::reference
