// The closed set of models a scene can select.  To add an effect, add it
// here and in docs/adding_an_effect.md; nothing else chooses physics.
//
// A scene names effects; select_model() maps that set to one entry of
// Registry (or explains why the set is not valid), once, when the scene
// loads.  with_model() then calls the run with the model as a type, so the
// choice is never made again inside a loop.
#pragma once

#include "veridem/body/background_dissipation.hpp"
#include "veridem/contact/effects/linear_spring.hpp"
#include "veridem/contact/effects/normal_dashpot.hpp"
#include "veridem/contact/model.hpp"

#include <array>
#include <cstddef>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace veridem {

template <class... Models> struct ModelList {
  static constexpr std::size_t size = sizeof...(Models);
};

using Registry = ModelList<
    Model<ContactLaw<EndAtZeroOverlap, LinearSpring>>,
    Model<ContactLaw<EndAtZeroOverlap, LinearSpring, NormalDashpot>>,
    Model<ContactLaw<EndAtZeroForce, LinearSpring, NormalDashpot>>,
    Model<ContactLaw<EndAtZeroOverlap, LinearSpring>, BackgroundDissipation>,
    Model<ContactLaw<EndAtZeroOverlap, LinearSpring, NormalDashpot>, BackgroundDissipation>,
    Model<ContactLaw<EndAtZeroForce, LinearSpring, NormalDashpot>, BackgroundDissipation>>;

// Every effect name a scene may use.
inline constexpr std::array<std::string_view, 3> effect_names{LinearSpring::name, NormalDashpot::name,
                                                              BackgroundDissipation::name};

struct ModelChoice {
  std::size_t index = 0;     // into Registry
  std::string error;         // non-empty: the set of effects is not valid, and why
};

// contact_end is "overlap" or "force" (already checked by the scene parser).
ModelChoice select_model(const std::vector<std::string>& effects, std::string_view contact_end);

namespace detail {
template <class F, class... Models, std::size_t... I>
decltype(auto) call_model(std::size_t index, F&& f, ModelList<Models...>, std::index_sequence<I...>) {
  using Result = decltype(f.template operator()<std::tuple_element_t<0, std::tuple<Models...>>>());
  if constexpr (std::is_void_v<Result>) {
    ((index == I ? (f.template operator()<Models>(), true) : false) || ...);
  } else {
    Result result{};
    ((index == I ? (result = f.template operator()<Models>(), true) : false) || ...);
    return result;
  }
}
}  // namespace detail

// Calls f.template operator()<Model>() for Registry entry `index`.
template <class F> decltype(auto) with_model(std::size_t index, F&& f) {
  return detail::call_model(index, std::forward<F>(f), Registry{}, std::make_index_sequence<Registry::size>{});
}

}  // namespace veridem
