// Hertzian elastic normal spring (two elastic spheres; Johnson, "Contact
// Mechanics", 1985, sec. 4.2; docs/model.md, "Hertzian spring"):
//     f_n = (4/3) E* sqrt(R*) delta^(3/2)            [N]
// E*: effective modulus [Pa] (E / (2 (1 - nu^2)) for two spheres of one
// material), R* = r_i r_j / (r_i + r_j) the reduced radius [m], delta the
// overlap [m].  Potential energy (8/15) E* sqrt(R*) delta^(5/2) = (2/5) f_n delta.
// Stiffness df_n/d delta = 2 E* sqrt(R* delta): it grows with the overlap, so
// the law has no constant stiffness (a scene gives [time_step] seconds) and
// its stress unit is E* itself.  Zero force without overlap (the square root
// of a negative overlap is never taken).
#pragma once

#include "veridem/contact/effect.hpp"
#include "veridem/contact/pair_geometry.hpp"

#include <cmath>
#include <optional>

namespace veridem {

struct HertzSpring {
  static constexpr std::string_view name = "hertz_spring";
  static constexpr EffectRole role = EffectRole::spring;
  static constexpr std::array<ParameterSpec, 1> parameters{
      {{"effective_modulus", "Pa", "E* = E / (2 (1 - nu^2)) of the two spheres", Bound::positive}}};
  static constexpr bool reads_overlap_rate = false;
  static constexpr bool reads_reduced_radius = true;

  template <class T> struct Params {
    T effective_modulus;
  };

  template <class T> static T normal_force(const PairGeometry<T>& g, const Params<T>& p) {
    using std::sqrt;
    if (!(g.overlap > 0)) return T(0);
    return 4 * p.effective_modulus * g.overlap * sqrt(g.reduced_radius * g.overlap) / 3;
  }

  template <class T> static T potential_energy(const PairGeometry<T>& g, const Params<T>& p) {
    return 2 * normal_force(g, p) * g.overlap / 5;
  }

  template <class T> static T stiffness(const PairGeometry<T>& g, const Params<T>& p) {
    using std::sqrt;
    if (!(g.overlap > 0)) return T(0);
    return 2 * p.effective_modulus * sqrt(g.reduced_radius * g.overlap);
  }
  template <class T> static std::optional<T> constant_stiffness(const Params<T>&) { return std::nullopt; }
  template <class T> static T stress_unit(const Params<T>& p, const T&) { return p.effective_modulus; }
  static constexpr const char* stress_unit_formula = "E*";  // as `veridem run` prints it
};

}  // namespace veridem
