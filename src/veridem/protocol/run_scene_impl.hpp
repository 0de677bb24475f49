// The body of run_scene_in<T>; included only by the per-precision
// instantiation files, so each precision compiles in its own unit.
#pragma once

#include "veridem/io/run_writer.hpp"
#include "veridem/protocol/run_scene.hpp"
#include "veridem/protocol/stages.hpp"
#include "veridem/protocol/starting_point.hpp"
#include "veridem/scene/model_params.hpp"

namespace veridem {

template <class T> Snapshot<double> to_double(const Snapshot<T>& s) {
  auto d = [](const auto& x) { return static_cast<double>(x); };
  return {d(s.time), s.strain.template cast<double>(), s.edges.template cast<double>(), d(s.volume_fraction),
          s.stress.template cast<double>(), s.fabric.template cast<double>(), d(s.pressure), d(s.stress_dev),
          d(s.stress_dev_signed), d(s.fabric_v), d(s.fabric_dev), d(s.fabric_dev_signed), d(s.strain_v),
          d(s.strain_dev), d(s.coordination), d(s.coordination_nonrattler), d(s.rattler_fraction),
          d(s.kinetic_energy), d(s.elastic_energy), d(s.dissipation_rate), d(s.inertial_number), s.contacts};
}

template <class M, class T> RunSummary run_model(const Scene& scene, const RunOptions& options) {
  Start<T> start = starting_point<T>(scene);
  const T dt = start.dt, k_star = start.k_star;
  Simulation<M, T> sim(std::move(start.system), model_params<M, T>(scene), dt);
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
