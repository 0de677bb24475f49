// The body of run_scene_in<T>; included only by the per-precision
// instantiation files, so each precision compiles in its own unit.
#pragma once

#include "veridem/io/run_writer.hpp"
#include "veridem/observables/snapshot_fields.hpp"
#include "veridem/protocol/run_scene.hpp"
#include "veridem/protocol/stages.hpp"
#include "veridem/protocol/starting_point.hpp"
#include "veridem/scene/model_params.hpp"

namespace veridem {

template <class T> Snapshot<double> to_double(const Snapshot<T>& s) {
  Snapshot<double> d;
  auto assign = [](auto& to, const auto& from) {
    if constexpr (requires { from.template cast<double>(); }) to = from.template cast<double>();
    else to = static_cast<std::remove_reference_t<decltype(to)>>(from);
  };
  for_each_snapshot_field([&](const SnapshotField&, auto get) { assign(get(d), get(s)); });
  return d;
}

template <class M, class T> RunSummary run_model(const Scene& scene, const RunOptions& options) {
  const auto params = model_params<M, T>(scene);
  Start<T> start = starting_point<M, T>(scene, params);
  const T dt = start.dt, k_star = start.k_star;
  Simulation<M, T> sim(std::move(start.system), params, dt);
  Progress progress(options.progress);
  const ProbeSettings<T> probes{scene.probes.amplitude.as<T>(),
                                {scene.probes.unbalanced_force.as<T>(), scene.probes.max_duration.as<T>(),
                                 relaxation_method(scene.probes.relaxation, scene.path + ": [probes] relaxation")}};
  StageRunner<M, T> runner(sim, scene.output.sample_every, probes, progress);
  std::vector<StageRecord<T>> records;
  for (std::size_t i = 0; i < scene.stages.size(); ++i) records.push_back(runner.run(scene.stages[i], i + 1));
  if (!options.output_file.empty()) write_run(options.output_file, scene, records, dt, k_star);
  RunSummary summary{double(dt), double(k_star), {}};
  auto doubles = [](const Moduli<T>& m) { return std::array<double, 4>{double(m.B), double(m.A1), double(m.A2), double(m.G)}; };
  for (const auto& r : records) {
    summary.stages.push_back({r.name, r.outcome, r.steps, to_double(r.series.back()), {}});
    for (const auto& p : r.probes) {
      const auto& m = p.result.modes;
      summary.stages.back().probes.push_back({double(p.strain_dev), doubles(p.result.moduli), doubles(p.hessian),
                                              m[0].opened + m[0].closed + m[1].opened + m[1].closed, p.result.relaxed()});
    }
  }
  return summary;
}

template <class T> RunSummary run_scene_in(const Scene& scene, const RunOptions& options) {
  return with_model(scene.model_index, [&]<class M>() { return run_model<M, T>(scene, options); });
}

}  // namespace veridem
