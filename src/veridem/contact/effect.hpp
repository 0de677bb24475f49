// What every effect declares about itself (docs/adding_an_effect.md).  The
// scene schema, its validation, the model registry and the parameter setting
// are all generated from these declarations.  Outside the simulator, code
// that writes another program's input or a scene's text names effects and
// parameters by these names: the LAMMPS export (export/lammps_deck.cpp, one
// LAMMPS command per effect) and the golden generator's scenes (golden/).
//
// Roles:
//   spring  the repulsive elastic law of a contact; a model has exactly one.
//           It also reports the contact's stiffness (for the Hessian route),
//           its constant stiffness if it has one (for the time step and the
//           stability limit) and the stress unit k* of the law.
//   damper  a velocity-dependent contact force added to the spring; a model
//           has any subset of them.  It reports its damping coefficient
//           (for the contact time).
//   body    a force on each particle (not a contact); any subset.
#pragma once

#include <array>
#include <cstddef>
#include <string_view>
#include <type_traits>

namespace veridem {

enum class EffectRole { spring, damper, body };

// The range a parameter must lie in; checked when a scene loads.
enum class Bound { positive, non_negative };

struct ParameterSpec {
  std::string_view name;     // the scene key, e.g. "k"
  std::string_view unit;     // SI, e.g. "kg/s^2"
  std::string_view meaning;  // one line, for messages and docs
  Bound bound;
};

// A compile-time list of types.
template <class... Ts> struct TypeList {
  static constexpr std::size_t size = sizeof...(Ts);
};

// The effects of `List` whose role is `R`, in list order.
template <EffectRole R, class List> struct WithRoleImpl;
template <EffectRole R> struct WithRoleImpl<R, TypeList<>> {
  using type = TypeList<>;
};
template <EffectRole R, class First, class... Rest> struct WithRoleImpl<R, TypeList<First, Rest...>> {
  template <class... Kept> static TypeList<First, Kept...> keep(TypeList<Kept...>);
  template <class... Kept> static TypeList<Kept...> drop(TypeList<Kept...>);
  using tail = typename WithRoleImpl<R, TypeList<Rest...>>::type;
  using type = std::conditional_t<First::role == R, decltype(keep(tail{})), decltype(drop(tail{}))>;
};
template <EffectRole R, class List> using WithRole = typename WithRoleImpl<R, List>::type;

// The one type of a one-type list (a list of another length does not compile).
template <class List> struct OnlyOne;
template <class S> struct OnlyOne<TypeList<S>> {
  using type = S;
};

}  // namespace veridem
