// A model's typed parameters, filled from any source of values by effect and
// parameter name: get(effect_name, parameter_name) -> T.  The names come from
// each effect's declaration (contact/effect.hpp), in the order of its Params
// fields; the scene (scene/model_params.hpp) and make_params below are the
// two sources.
#pragma once

#include "veridem/contact/law_registry.hpp"

#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>

namespace veridem {

namespace detail {
template <class Effect, class T, class Get, std::size_t... I>
typename Effect::template Params<T> effect_parameters(Get& get, std::index_sequence<I...>) {
  return {get(Effect::name, Effect::parameters[I].name)...};
}
template <class Effect, class T, class Get> typename Effect::template Params<T> effect_parameters(Get& get) {
  return effect_parameters<Effect, T>(get, std::make_index_sequence<Effect::parameters.size()>{});
}
template <class T, class Get, class End, class... Effects>
typename ContactLaw<End, Effects...>::template Params<T> law_parameters(Get& get, ContactLaw<End, Effects...>*) {
  return {{effect_parameters<Effects, T>(get)...}};
}
template <class T, class Get, class Law, class... Body>
typename Model<Law, Body...>::template Params<T> model_parameters(Get& get, Model<Law, Body...>*) {
  return {law_parameters<T>(get, static_cast<Law*>(nullptr)), {effect_parameters<Body, T>(get)...}};
}
}  // namespace detail

template <class M, class T, class Get> typename M::template Params<T> model_parameters(Get&& get) {
  return detail::model_parameters<T>(get, static_cast<M*>(nullptr));
}

// The parameters of a model of the paper's physics from its three numbers
// (linear_spring k, normal_dashpot gamma, background_dissipation gamma_b), for
// code that builds a model without a scene (collide, probes of a lattice,
// tests, benchmarks); a model the three numbers do not describe is refused.
template <class M, class T> typename M::template Params<T> make_params(const T& k, const T& gamma, const T& gamma_b) {
  return model_parameters<M, T>([&](std::string_view effect, std::string_view parameter) -> T {
    if (effect == LinearSpring::name && parameter == "k") return k;
    if (effect == NormalDashpot::name && parameter == "gamma") return gamma;
    if (effect == BackgroundDissipation::name && parameter == "gamma_b") return gamma_b;
    throw std::invalid_argument("make_params: the paper's k, gamma, gamma_b do not set '" + std::string(effect) + "." +
                                std::string(parameter) + "'");
  });
}

}  // namespace veridem
