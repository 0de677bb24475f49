// Scene effect parameters -> a model's typed parameters, read from the exact
// decimal text in the precision of the run.
#pragma once

#include "veridem/contact/model_parameters.hpp"
#include "veridem/scene/scene.hpp"

namespace veridem {

template <class M, class T> typename M::template Params<T> model_params(const Scene& scene) {
  return model_parameters<M, T>([&](std::string_view effect, std::string_view parameter) {
    return scene.effect(std::string(effect))->parameters.at(std::string(parameter)).template as<T>();
  });
}

}  // namespace veridem
