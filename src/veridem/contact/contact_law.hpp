// A contact law: a compile-time list of effects (one spring, any dampers;
// contact/effect.hpp), summed in a fixed order (left to right, so the result
// is deterministic), then the contact-end rule.  It also answers, from its
// effects' declarations, what the rest of the code asks of a law: the stiffness
// of a contact (Hessian route), the constant stiffness and damping of a pair
// (time step, stability limit) and the stress unit k*.
// Only the listed effects are compiled into the force loop; an effect that a
// scene does not name costs nothing (bench/bench_effects.cpp shows it).
#pragma once

#include "veridem/contact/contact_end.hpp"
#include "veridem/contact/effect.hpp"
#include "veridem/contact/pair_geometry.hpp"

#include <optional>
#include <tuple>

namespace veridem {

template <class Effect, class T>
concept Conservative = requires(const PairGeometry<T>& g, const typename Effect::template Params<T>& p) {
  Effect::potential_energy(g, p);
};

template <class End, class... Effects> struct ContactLaw {
  using end_rule = End;
  using spring = typename OnlyOne<WithRole<EffectRole::spring, TypeList<Effects...>>>::type;
  static constexpr std::array<std::string_view, sizeof...(Effects)> effect_names{Effects::name...};
  static constexpr bool reads_overlap_rate = (Effects::reads_overlap_rate || ...);
  static constexpr bool reads_reduced_radius = (Effects::reads_reduced_radius || ...);

  template <class T> struct Params {
    std::tuple<typename Effects::template Params<T>...> of_effect;
  };

  // The contact's normal force, repulsive positive [N].
  template <class T> static T normal_force(const PairGeometry<T>& g, const Params<T>& p) {
    return End::apply(force_before_end(g, p));
  }
  // The sum of the effects before the contact-end rule (it crosses zero where
  // a force-ended contact ends; protocol/collision.hpp).
  template <class T> static T force_before_end(const PairGeometry<T>& g, const Params<T>& p) {
    return std::apply([&](const auto&... effect) { return (... + Effects::normal_force(g, effect)); }, p.of_effect);
  }

  // d f_el / d delta of the spring at this contact [N/m] (Hessian route).
  template <class T> static T stiffness(const PairGeometry<T>& g, const Params<T>& p) {
    return spring::stiffness(g, spring_params(p));
  }
  // k of a spring whose stiffness does not depend on the overlap, else none.
  template <class T> static std::optional<T> constant_stiffness(const Params<T>& p) {
    return spring::constant_stiffness(spring_params(p));
  }
  // The sum of the dampers' coefficients gamma [kg/s] (0 without a damper).
  template <class T> static T damping(const Params<T>& p) {
    T gamma = 0;
    auto add = [&]<class E>(Tag<E>, const auto& params) {
      if constexpr (E::role == EffectRole::damper) gamma += E::damping_coefficient(params);
    };
    std::apply([&](const auto&... effect) { (add(Tag<Effects>{}, effect), ...); }, p.of_effect);
    return gamma;
  }
  // The stress unit k* [Pa] of the spring for spheres of mean radius <r>.
  template <class T> static T stress_unit(const Params<T>& p, const T& mean_radius) {
    return spring::stress_unit(spring_params(p), mean_radius);
  }

  // The conservative effects only: their force and stored energy.  The
  // difference normal_force - elastic_force is what dissipates.
  template <class T> static T elastic_force(const PairGeometry<T>& g, const Params<T>& p) {
    return sum_conservative<T>([&]<class E>(Tag<E>, const auto& params) { return E::normal_force(g, params); }, p);
  }
  template <class T> static T potential_energy(const PairGeometry<T>& g, const Params<T>& p) {
    return sum_conservative<T>([&]<class E>(Tag<E>, const auto& params) { return E::potential_energy(g, params); }, p);
  }

 private:
  template <class E> struct Tag { using type = E; };

  template <class T> static const typename spring::template Params<T>& spring_params(const Params<T>& p) {
    return std::get<typename spring::template Params<T>>(p.of_effect);
  }

  template <class T, class Term> static T sum_conservative(Term&& term, const Params<T>& p) {
    T total = 0;
    auto add = [&]<class E>(Tag<E> tag, const auto& params) {
      if constexpr (Conservative<E, T>) total += term(tag, params);
    };
    std::apply([&](const auto&... effect) { (add(Tag<Effects>{}, effect), ...); }, p.of_effect);
    return total;
  }
};

}  // namespace veridem
