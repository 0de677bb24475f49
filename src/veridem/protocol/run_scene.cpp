#include "veridem/protocol/run_scene.hpp"

#include "veridem/protocol/memory_estimate.hpp"

namespace veridem {

RunSummary run_scene(const Scene& scene, const RunOptions& options) {
  // (a scene starting from a file, 0 here, holds as many particles as a run once did: not estimated)
  const std::size_t particles = scene.particles.count + scene.particles.list.size();
  refuse_if_out_of_memory(scene.path, particles, scene.precision, scene.sort_every > 0);
  return with_precision(scene.precision, [&]<class T>() { return run_scene_in<T>(scene, options); });
}

}  // namespace veridem
