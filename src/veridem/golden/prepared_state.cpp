#include "veridem/golden/prepared_state.hpp"

#include "veridem/protocol/starting_point.hpp"
#include "veridem/scene/model_params.hpp"

namespace veridem::golden {

std::vector<StageRecord<double>> scene_records(const std::string& scene_text, const std::string& name) {
  const Scene scene = parse_scene(scene_text, name);
  return with_model(scene.model_index, [&]<class M>() {
    const auto params = model_params<M, double>(scene);
    Start<double> start = starting_point<M, double>(scene, params);
    Simulation<M, double> sim(std::move(start.system), params, start.dt);
    Progress quiet(false);
    const ProbeSettings<double> probes{scene.probes.amplitude.as<double>(),
                                       {scene.probes.unbalanced_force.as<double>(), scene.probes.max_duration.as<double>(),
                                        relaxation_method(scene.probes.relaxation, name + ": [probes] relaxation")}};
    StageRunner<M, double> runner(sim, scene.output.sample_every, probes, quiet);
    std::vector<StageRecord<double>> records;
    for (std::size_t i = 0; i < scene.stages.size(); ++i) records.push_back(runner.run(scene.stages[i], i + 1));
    return records;
  });
}

System<double> prepared_state(const std::string& scene_text, const std::string& name) {
  System<double> s = scene_records(scene_text, name).back().final_state;
  s.box.reference_edges = s.box.edges();
  s.box.strain = Vec3<double>::Zero();
  s.time = 0;
  return s;
}

}  // namespace veridem::golden
