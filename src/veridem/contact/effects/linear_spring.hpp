// THE PROTOTYPE EFFECT -- copy this file to add a contact effect
// (docs/adding_an_effect.md).
//
// Linear elastic normal spring (paper, "linear visco-elastic contact model"):
//     f_n = k delta                                   [N]
// k: stiffness [kg/s^2 = N/m], delta: overlap [m] (pair_geometry.hpp).
// f_n > 0 is repulsive.  Potential energy (1/2) k delta^2 [J].
//
// An effect is a type with: a scene name, the names of its parameters (in
// the order of the Params fields), a capability flag telling the force loop
// which geometry it reads, and pure functions (geometry, params) -> normal
// force (and, for a conservative effect, -> potential energy).
#pragma once

#include "veridem/contact/pair_geometry.hpp"

#include <array>
#include <string_view>

namespace veridem {

struct LinearSpring {
  static constexpr std::string_view name = "linear_spring";
  static constexpr std::array<std::string_view, 1> parameter_names{"k"};
  static constexpr bool reads_overlap_rate = false;

  template <class T> struct Params {
    T k;
  };

  template <class T> static T normal_force(const PairGeometry<T>& g, const Params<T>& p) { return p.k * g.overlap; }

  template <class T> static T potential_energy(const PairGeometry<T>& g, const Params<T>& p) {
    return p.k * g.overlap * g.overlap / 2;
  }
};

}  // namespace veridem
