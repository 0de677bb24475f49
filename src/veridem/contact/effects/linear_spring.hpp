// THE PROTOTYPE EFFECT -- copy this file to add a contact effect
// (docs/adding_an_effect.md; the declarations are explained in
// contact/effect.hpp).
//
// Linear elastic normal spring (docs/model.md, "Contacts"):
//     f_n = k delta                                   [N]
// k: stiffness [kg/s^2 = N/m], delta: overlap [m] (pair_geometry.hpp).
// f_n > 0 is repulsive.  Potential energy (1/2) k delta^2 [J].
// Stiffness df_n/d delta = k; the paper's stress unit k* = k / (2 <r>).
#pragma once

#include "veridem/contact/effect.hpp"
#include "veridem/contact/pair_geometry.hpp"

#include <optional>

namespace veridem {

struct LinearSpring {
  static constexpr std::string_view name = "linear_spring";
  static constexpr EffectRole role = EffectRole::spring;
  static constexpr std::array<ParameterSpec, 1> parameters{{{"k", "kg/s^2", "spring stiffness", Bound::positive}}};
  static constexpr bool reads_overlap_rate = false;
  static constexpr bool reads_reduced_radius = false;

  template <class T> struct Params {
    T k;
  };

  template <class T> static T normal_force(const PairGeometry<T>& g, const Params<T>& p) { return p.k * g.overlap; }

  template <class T> static T potential_energy(const PairGeometry<T>& g, const Params<T>& p) {
    return p.k * g.overlap * g.overlap / 2;
  }

  template <class T> static T stiffness(const PairGeometry<T>&, const Params<T>& p) { return p.k; }
  template <class T> static std::optional<T> constant_stiffness(const Params<T>& p) { return p.k; }
  template <class T> static T stress_unit(const Params<T>& p, const T& mean_radius) { return p.k / (2 * mean_radius); }
  static constexpr const char* stress_unit_formula = "k/(2<r>)";  // as `veridem run` prints it
};

}  // namespace veridem
