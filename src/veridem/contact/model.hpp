// A model: one contact law plus a (possibly empty) list of body effects.
// It is what a scene's effect names select (contact/law_registry.hpp).
#pragma once

#include "veridem/contact/contact_law.hpp"

#include <string_view>
#include <tuple>
#include <vector>

namespace veridem {

template <class Law, class... BodyEffects> struct Model {
  using contact_law = Law;

  template <class T> struct Params {
    typename Law::template Params<T> contact;
    std::tuple<typename BodyEffects::template Params<T>...> body;
  };

  // The scene names of its effects: the contact law's, then the body effects'.
  static std::vector<std::string_view> effect_names() {
    std::vector<std::string_view> names(Law::effect_names.begin(), Law::effect_names.end());
    (names.push_back(BodyEffects::name), ...);
    return names;
  }

  // Sum of the body forces on one particle, in list order; with no body
  // effect this is an empty function the compiler removes.
  template <class T> static void add_body_forces(Vec3<T>& force, const Vec3<T>& velocity, const Params<T>& p) {
    std::apply([&](const auto&... body_params) { ((force += BodyEffects::body_force(velocity, body_params)), ...); },
               p.body);
  }
};

}  // namespace veridem
