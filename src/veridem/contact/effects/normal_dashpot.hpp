// Linear normal dashpot (viscous damping of the normal relative velocity):
//     f_n = gamma d(delta)/dt                         [N]
// gamma: damping coefficient [kg/s], not mass-scaled (paper: gamma = 1 kg/s).
// Positive while the spheres approach, so it resists both approach and
// separation.  Power dissipated: gamma (d delta/dt)^2 >= 0.
#pragma once

#include "veridem/contact/effect.hpp"
#include "veridem/contact/pair_geometry.hpp"

namespace veridem {

struct NormalDashpot {
  static constexpr std::string_view name = "normal_dashpot";
  static constexpr EffectRole role = EffectRole::damper;
  static constexpr std::array<ParameterSpec, 1> parameters{
      {{"gamma", "kg/s", "damping coefficient of the normal relative velocity", Bound::non_negative}}};
  static constexpr bool reads_overlap_rate = true;
  static constexpr bool reads_reduced_radius = false;

  template <class T> struct Params {
    T gamma;
  };

  template <class T> static T normal_force(const PairGeometry<T>& g, const Params<T>& p) {
    return p.gamma * g.overlap_rate;
  }

  template <class T> static T damping_coefficient(const Params<T>& p) { return p.gamma; }
};

}  // namespace veridem
