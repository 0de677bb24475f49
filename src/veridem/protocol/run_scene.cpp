#include "veridem/protocol/run_scene.hpp"

namespace veridem {

RunSummary run_scene(const Scene& scene, const RunOptions& options) {
  return with_precision(scene.precision, [&]<class T>() { return run_scene_in<T>(scene, options); });
}

}  // namespace veridem
