// Scenes run in double with the simulator's own protocol (docs/scenes.md):
// how the golden families make packings (random gas, compressed, maybe
// relaxed) and the protocol family's samples.
#pragma once

#include "veridem/protocol/stages.hpp"

#include <string>
#include <vector>

namespace veridem::golden {

// Every stage record of a scene, as `veridem run` would make them.
std::vector<StageRecord<double>> scene_records(const std::string& scene_text, const std::string& name);

// The final state of a scene, its box taken as the reference (zero strain)
// and its clock at zero.
System<double> prepared_state(const std::string& scene_text, const std::string& name);

}  // namespace veridem::golden
