// The final state of a scene's stages, run in double: how the golden
// families make packings (random gas, compressed, maybe relaxed) with the
// simulator's own protocol (docs/scenes.md).
#pragma once

#include "veridem/space/particles.hpp"

#include <string>

namespace veridem::golden {

System<double> prepared_state(const std::string& scene_text, const std::string& name);

}  // namespace veridem::golden
