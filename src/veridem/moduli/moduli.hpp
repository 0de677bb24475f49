// The four effective moduli of eq. (2)-(3) and the signed deviatoric
// increments that make them well defined in every state (docs/model.md,
// "Moduli").
//
// Strain increments here are COMPRESSION POSITIVE (as the stress is): a probe
// of amplitude e changes the box's true strain by -e * direction, so e > 0
// compresses.  The two probe directions are
//   volumetric  delta eps = e (1, 1, 1):   3 delta eps_v = 3 e
//   deviatoric  delta eps = e (1, 0, -1):  delta eps_dev = sqrt3 e   (eq. 1, signed)
// Eq. (1) is a magnitude, so it has no derivative at an isotropic state.  We
// use its signed projection on the pure-shear direction of the paper's path,
//   Q_dev^s = (sqrt3 / 2) (Q_xx - Q_zz)   (observables/tensor_invariants.hpp),
// which equals eq. (1) whenever the deviator of Q is e (1, 0, -1) with e > 0
// (the paper's strain path and, by symmetry, its stress response), and is
// linear in Q.  Then eq. (3):
//   B  = dP / (3 d eps_v)           A1 = dP / d eps_dev^s
//   A2 = d sigma_dev^s / (3 d eps_v)  G = d sigma_dev^s / d eps_dev^s
// For an isotropic elastic medium (bulk K, shear mu): B = K, G = 2 mu,
// A1 = A2 = 0; for a cubic lattice along its axes G = C11 - C12.
#pragma once

#include "veridem/linalg.hpp"
#include "veridem/observables/tensor_invariants.hpp"

#include <array>
#include <string_view>

namespace veridem {

enum class ProbeMode { volumetric, deviatoric };
inline constexpr std::array<ProbeMode, 2> probe_modes{ProbeMode::volumetric, ProbeMode::deviatoric};
inline constexpr std::string_view probe_mode_name(ProbeMode m) {
  return m == ProbeMode::volumetric ? "volumetric" : "deviatoric";
}

// The compression-positive strain direction of a probe (diagonal).
template <class T> Vec3<T> probe_direction(ProbeMode mode) {
  return mode == ProbeMode::volumetric ? Vec3<T>(1, 1, 1) : Vec3<T>(1, 0, -1);
}

template <class T> struct Moduli {
  T B, A1, A2, G;  // [Pa]; divide by k* for the paper's normalised values
};

// Eq. (3) from the stress increments of the two probes, each divided by its
// amplitude e (so d_stress_* is d sigma / d e).
template <class T> Moduli<T> moduli_from_responses(const Mat3<T>& d_stress_volumetric, const Mat3<T>& d_stress_deviatoric) {
  using std::sqrt;
  const T root3 = sqrt(T(3));
  const T dP_vol = d_stress_volumetric.trace() / 3, dP_dev = d_stress_deviatoric.trace() / 3;
  return {dP_vol / 3, dP_dev / root3, signed_deviatoric(d_stress_volumetric) / 3,
          signed_deviatoric(d_stress_deviatoric) / root3};
}

}  // namespace veridem
