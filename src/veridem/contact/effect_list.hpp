// THE LIST OF EFFECTS.  Every effect a scene may name is here, once; the
// scene schema and its checks (scene/load_scene.cpp), the models of the
// registry (law_registry.hpp) and the parameter setting (model_params.hpp)
// are generated from it.  To add an effect: write its file under effects/
// and add it to this list (docs/adding_an_effect.md).
#pragma once

#include "veridem/contact/effects/background_dissipation.hpp"
#include "veridem/contact/effects/hertz_spring.hpp"
#include "veridem/contact/effects/linear_spring.hpp"
#include "veridem/contact/effects/normal_dashpot.hpp"

namespace veridem {

using Effects = TypeList<LinearSpring, HertzSpring, NormalDashpot, BackgroundDissipation>;

}  // namespace veridem
