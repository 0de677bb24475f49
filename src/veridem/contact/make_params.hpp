// A model's typed parameters from the three numbers of the paper's physics
// (spring k, dashpot gamma, background gamma_b), for code that builds a model
// without a scene (collide, probes of a lattice, tests, benchmarks).  Effects
// the model does not contain ignore their number.
#pragma once

#include "veridem/contact/law_registry.hpp"

#include <tuple>

namespace veridem {

template <class M, class T> typename M::template Params<T> make_params(const T& k, const T& gamma, const T& gamma_b) {
  typename M::template Params<T> p{};
  auto set_contact = [&](auto& effect) {
    if constexpr (requires { effect.k; }) effect.k = k;
    if constexpr (requires { effect.gamma; }) effect.gamma = gamma;
  };
  std::apply([&](auto&... e) { (set_contact(e), ...); }, p.contact.of_effect);
  std::apply([&](auto&... b) { ((b.gamma_b = gamma_b), ...); }, p.body);
  return p;
}

}  // namespace veridem
