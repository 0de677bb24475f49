// Linear normal dashpot (viscous damping of the normal relative velocity):
//     f_n = gamma d(delta)/dt                         [N]
// gamma: damping coefficient [kg/s], not mass-scaled (paper: gamma = 1 kg/s).
// Positive while the spheres approach, so it resists both approach and
// separation.  Power dissipated: gamma (d delta/dt)^2 >= 0.
#pragma once

#include "veridem/contact/pair_geometry.hpp"

#include <array>
#include <string_view>

namespace veridem {

struct NormalDashpot {
  static constexpr std::string_view name = "normal_dashpot";
  static constexpr std::array<std::string_view, 1> parameter_names{"gamma"};
  static constexpr bool reads_overlap_rate = true;

  template <class T> struct Params {
    T gamma;
  };

  template <class T> static T normal_force(const PairGeometry<T>& g, const Params<T>& p) {
    return p.gamma * g.overlap_rate;
  }
};

}  // namespace veridem
