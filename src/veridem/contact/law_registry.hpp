// The closed set of models a scene can select, generated from the list of
// effects (contact/effect_list.hpp): every combination of one spring, any
// subset of the dampers, a contact end (the force end only with a damper,
// since a spring alone is never tensile) and any subset of the body effects.
//
// A scene names effects; select_model() finds the one model with exactly
// those effects and that end (or explains why there is none), once, when the
// scene loads.  with_model() then calls the run with the model as a type, so
// the choice is never made again inside a loop, and an effect a scene does
// not name is not compiled into its force loop.
#pragma once

#include "veridem/contact/effect_list.hpp"
#include "veridem/contact/model.hpp"
#include "veridem/contact/registry_combinations.hpp"

#include <array>
#include <cstddef>
#include <stdexcept>
#include <string>
#include <string_view>
#include <tuple>
#include <type_traits>
#include <utility>
#include <vector>

namespace veridem {

using Registry = typename detail::OverSprings<WithRole<EffectRole::spring, Effects>,
                                              PowerSet<WithRole<EffectRole::damper, Effects>>,
                                              PowerSet<WithRole<EffectRole::body, Effects>>>::type;

// Every effect name a scene may use, in list order.
inline constexpr auto effect_names = []<class... E>(TypeList<E...>) {
  return std::array<std::string_view, sizeof...(E)>{E::name...};
}(Effects{});

struct ModelChoice {
  std::size_t index = 0;     // into Registry
  std::string error;         // non-empty: the set of effects is not valid, and why
};

// contact_end is "overlap" or "force" (already checked by the scene parser).
ModelChoice select_model(const std::vector<std::string>& effects, std::string_view contact_end);

namespace detail {
template <class F, class... Models, std::size_t... I>
decltype(auto) call_model(std::size_t index, F&& f, TypeList<Models...>, std::index_sequence<I...>) {
  using Result = decltype(f.template operator()<std::tuple_element_t<0, std::tuple<Models...>>>());
  if constexpr (std::is_void_v<Result>) {
    (void)((index == I ? (f.template operator()<Models>(), true) : false) || ...);
  } else {
    Result result{};
    (void)((index == I ? (result = f.template operator()<Models>(), true) : false) || ...);
    return result;
  }
}
}  // namespace detail

// Calls f.template operator()<Model>() for Registry entry `index`.
template <class F> decltype(auto) with_model(std::size_t index, F&& f) {
  return detail::call_model(index, std::forward<F>(f), Registry{}, std::make_index_sequence<Registry::size>{});
}

namespace detail {
template <class M, class... Models> constexpr std::size_t index_in(TypeList<Models...>) {
  std::size_t i = 0;
  ((std::is_same_v<M, Models> ? false : (++i, true)) && ...);
  return i;
}
}  // namespace detail

// The entry of Registry that is model M.
template <class M> inline constexpr std::size_t registry_index = detail::index_in<M>(Registry{});

// with_model() for code that supports only the listed models, so that only
// those are compiled: throws std::logic_error if entry `index` is another.
template <class... Models, class F> decltype(auto) with_model_among(std::size_t index, F&& f) {
  static_assert(((registry_index<Models> < Registry::size) && ...), "with_model_among: a model that is not in the Registry");
  if (!((index == registry_index<Models>) || ...))
    throw std::logic_error("with_model_among: model " + std::to_string(index) + " is not among those this code supports");
  return detail::call_model(index, std::forward<F>(f), TypeList<Models...>{}, std::index_sequence<registry_index<Models>...>{});
}

}  // namespace veridem
