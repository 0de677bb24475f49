#include "veridem/golden/prepared_state.hpp"

#include "veridem/protocol/run_stages.hpp"

namespace veridem::golden {

std::vector<StageRecord<double>> scene_records(const std::string& scene_text, const std::string& name) {
  const Scene scene = parse_scene(scene_text, name);
  Progress quiet(false);
  return run_scene_stages<double>(scene, quiet).records;
}

System<double> prepared_state(const std::string& scene_text, const std::string& name) {
  System<double> s = scene_records(scene_text, name).back().final_state;
  s.box.reference_edges = s.box.edges();
  s.box.strain = Vec3<double>::Zero();
  s.time = 0;
  return s;
}

}  // namespace veridem::golden
