// A scene's stages, run in its model and precision from its starting point:
// the records `veridem run` writes (run_scene_impl.hpp) and the golden
// generator's scene runs (golden/prepared_state.cpp) share this.
#pragma once

#include "veridem/protocol/checkpoint.hpp"
#include "veridem/protocol/stages.hpp"
#include "veridem/protocol/starting_point.hpp"
#include "veridem/scene/model_params.hpp"
#include "veridem/scene/probe_settings.hpp"

#include <chrono>
#include <optional>
#include <vector>

namespace veridem {

template <class T> struct StagedRun {
  std::vector<StageRecord<T>> records;
  T dt, k_star;
};

// Checkpoints (protocol/checkpoint.hpp): none when `file` is empty.
struct Checkpointing {
  std::string file;
  double every_seconds = 0;  // wall time between checkpoints
  bool resume = false;       // continue from `file`
};

// The stages from the scene's starting point, or from the checkpoint.
template <class M, class T>
StagedRun<T> run_stages(const Scene& scene, Progress& progress, const Checkpointing& checkpoints = {}) {
  const auto params = model_params<M, T>(scene);
  // Motion holds velocity Verlet's state; the event scheme's contact set is not in it.
  const bool checkpointable = scene.scheme == Scheme::velocity_verlet;
  if (checkpoints.resume && !checkpointable)
    throw std::runtime_error(scene.path + ": checkpoints and --resume are for the velocity_verlet scheme only");
  std::optional<RunCheckpoint<T>> resumed;
  if (checkpoints.resume) resumed = read_checkpoint<T>(checkpoints.file, scene);
  std::optional<Start<T>> start;
  if (!resumed) start = starting_point<M, T>(scene, params);
  Simulation<M, T> sim = resumed ? Simulation<M, T>(std::move(resumed->motion), params, resumed->dt)
                                 : Simulation<M, T>(std::move(start->system), params, start->dt, scene.scheme);
  sim.sort_spatially_every(scene.sort_every);
  const ProbeSettings<T> probes = probe_settings<T>(scene);
  StagedRun<T> out{{}, resumed ? resumed->dt : start->dt, resumed ? resumed->k_star : start->k_star};
  std::size_t i = 0;
  if (resumed) {
    out.records = std::move(resumed->done);
    i = resumed->stage;
  }
  using Clock = std::chrono::steady_clock;
  const auto interval = std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(checkpoints.every_seconds));
  Clock::time_point due = Clock::now() + interval;
  typename StageRunner<T>::AfterStepHook save;
  if (checkpointable && !checkpoints.file.empty() && checkpoints.every_seconds > 0)
    save = [&](const StageRecord<T>& current, std::size_t step, std::size_t planned) {
      if (Clock::now() < due) return;
      write_checkpoint(checkpoints.file, scene, out.records, i, current, step, planned, sim.motion(), out.dt, out.k_star);
      due = Clock::now() + interval;
    };
  StageRunner<T> runner(sim, scene.output.sample_every, probes, progress, save);
  for (; i < scene.stages.size(); ++i) {
    try {
      if (resumed && i == resumed->stage) out.records.push_back(runner.resume(scene.stages[i], std::move(resumed->current)));
      else out.records.push_back(runner.run(scene.stages[i], i + 1));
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
template <class T>
StagedRun<T> run_scene_stages(const Scene& scene, Progress& progress, const Checkpointing& checkpoints = {}) {
  return with_model(scene.model_index, [&]<class M>() { return run_stages<M, T>(scene, progress, checkpoints); });
}

// Compiled once per precision, in app/run_<precision>.cpp (docs/building.md).
#define VERIDEM_RUN_STAGES(how, T) \
  how template StagedRun<T> run_scene_stages<T>(const Scene&, Progress&, const Checkpointing&);
VERIDEM_FOR_EACH_PRECISION(VERIDEM_RUN_STAGES, extern)

}  // namespace veridem
