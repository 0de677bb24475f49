// Background dissipation, a body effect acting on every particle:
//     F_i = -gamma_b v_i                              [N]
// gamma_b [kg/s] (paper: 0.1 kg/s); v_i is the peculiar velocity, so the
// affine flow of the box is not damped.  Power dissipated: gamma_b |v_i|^2.
#pragma once

#include "veridem/contact/effect.hpp"
#include "veridem/linalg.hpp"

namespace veridem {

struct BackgroundDissipation {
  static constexpr std::string_view name = "background_dissipation";
  static constexpr EffectRole role = EffectRole::body;
  static constexpr std::array<ParameterSpec, 1> parameters{
      {{"gamma_b", "kg/s", "drag on each particle's peculiar velocity", Bound::non_negative}}};

  template <class T> struct Params {
    T gamma_b;
  };

  template <class T> static Vec3<T> body_force(const Vec3<T>& velocity, const Params<T>& p) {
    return -p.gamma_b * velocity;
  }
};

}  // namespace veridem
