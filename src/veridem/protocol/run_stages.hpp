// A scene's stages, run in its model and precision from its starting point:
// the records `veridem run` writes (run_scene_impl.hpp) and the golden
// generator's scene runs (golden/prepared_state.cpp) share this.
#pragma once

#include "veridem/protocol/stages.hpp"
#include "veridem/protocol/starting_point.hpp"
#include "veridem/scene/model_params.hpp"

#include <vector>

namespace veridem {

template <class T> struct StagedRun {
  std::vector<StageRecord<T>> records;
  T dt, k_star;
};

template <class M, class T> StagedRun<T> run_stages(const Scene& scene, Progress& progress) {
  const auto params = model_params<M, T>(scene);
  Start<T> start = starting_point<M, T>(scene, params);
  Simulation<M, T> sim(std::move(start.system), params, start.dt, scene.scheme);
  const ProbeSettings<T> probes{scene.probes.amplitude.as<T>(),
                                {scene.probes.unbalanced_force.as<T>(), scene.probes.max_duration.as<T>(),
                                 relaxation_method(scene.probes.relaxation, scene.path + ": [probes] relaxation")}};
  StageRunner<M, T> runner(sim, scene.output.sample_every, probes, progress);
  StagedRun<T> out{{}, start.dt, start.k_star};
  for (std::size_t i = 0; i < scene.stages.size(); ++i) {
    try {
      out.records.push_back(runner.run(scene.stages[i], i + 1));
    } catch (RunFault<T>& fault) {  // the stages before the stopped one, for the dump
      fault.records.insert(fault.records.begin(), out.records.begin(), out.records.end());
      fault.dt = out.dt;
      fault.k_star = out.k_star;
      throw;
    }
  }
  return out;
}

// The same in the scene's own model (chosen when it loaded).
template <class T> StagedRun<T> run_scene_stages(const Scene& scene, Progress& progress) {
  return with_model(scene.model_index, [&]<class M>() { return run_stages<M, T>(scene, progress); });
}

// Compiled once per precision, in app/run_<precision>.cpp (docs/building.md).
#define VERIDEM_RUN_STAGES(how, T) how template StagedRun<T> run_scene_stages<T>(const Scene&, Progress&);
VERIDEM_FOR_EACH_PRECISION(VERIDEM_RUN_STAGES, extern)

}  // namespace veridem
