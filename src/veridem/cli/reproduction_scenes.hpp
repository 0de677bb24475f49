// The scenes of `veridem reproduce`, compiled in from scenes/reproduce/<scale>/
// (src/CMakeLists.txt embeds them; docs/reproduction.md describes them), so the
// command needs no files beside the executable to know what to run.
#pragma once

#include <string>
#include <vector>

namespace veridem::cli {

struct ReproductionScene {
  std::string scale;  // "reduced" or "full"
  std::string file;   // "prepare.toml", "shear-0.751.toml", ...
  std::string text;   // the scene, verbatim
};

// Every scene of every scale, each scale's files in name order.
const std::vector<ReproductionScene>& reproduction_scenes();

}  // namespace veridem::cli
