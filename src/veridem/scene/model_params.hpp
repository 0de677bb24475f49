// Scene effect parameters -> a model's typed parameters, read from the exact
// decimal text in the precision of the run.
#pragma once

#include "veridem/contact/law_registry.hpp"
#include "veridem/scene/scene.hpp"

#include <utility>

namespace veridem {

namespace detail {
template <class Effect, class T, std::size_t... I>
typename Effect::template Params<T> effect_params(const EffectSpec& spec, std::index_sequence<I...>) {
  return {spec.parameters.at(std::string(Effect::parameter_names[I])).template as<T>()...};
}
template <class Effect, class T> typename Effect::template Params<T> effect_params(const Scene& scene) {
  return effect_params<Effect, T>(*scene.effect(std::string(Effect::name)),
                                  std::make_index_sequence<Effect::parameter_names.size()>{});
}
template <class T, class End, class... Effects>
typename ContactLaw<End, Effects...>::template Params<T> law_params(const Scene& scene, ContactLaw<End, Effects...>*) {
  return {{effect_params<Effects, T>(scene)...}};
}
template <class T, class Law, class... Body>
typename Model<Law, Body...>::template Params<T> model_params(const Scene& scene, Model<Law, Body...>*) {
  return {law_params<T>(scene, static_cast<Law*>(nullptr)), {effect_params<Body, T>(scene)...}};
}
}  // namespace detail

template <class M, class T> typename M::template Params<T> model_params(const Scene& scene) {
  return detail::model_params<T>(scene, static_cast<M*>(nullptr));
}

}  // namespace veridem
