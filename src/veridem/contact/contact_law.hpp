// A contact law: a compile-time list of effects, summed in a fixed order
// (left to right, so the result is deterministic), then the contact-end rule.
// Only the listed effects are compiled into the force loop; an effect that a
// scene does not name costs nothing (bench/bench_effects.cpp shows it).
#pragma once

#include "veridem/contact/contact_end.hpp"
#include "veridem/contact/pair_geometry.hpp"

#include <tuple>

namespace veridem {

template <class Effect, class T>
concept Conservative = requires(const PairGeometry<T>& g, const typename Effect::template Params<T>& p) {
  Effect::potential_energy(g, p);
};

template <class End, class... Effects> struct ContactLaw {
  using end_rule = End;
  static constexpr bool reads_overlap_rate = (Effects::reads_overlap_rate || ...);

  template <class T> struct Params {
    std::tuple<typename Effects::template Params<T>...> of_effect;
  };

  // The contact's normal force, repulsive positive [N].
  template <class T> static T normal_force(const PairGeometry<T>& g, const Params<T>& p) {
    return std::apply([&](const auto&... effect) { return End::apply((... + Effects::normal_force(g, effect))); },
                      p.of_effect);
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
