// The body of run_scene_in<T>; included only by the per-precision
// instantiation files, so each precision compiles in its own unit.
#pragma once

#include "veridem/io/run_writer.hpp"
#include "veridem/observables/snapshot_fields.hpp"
#include "veridem/protocol/run_scene.hpp"
#include "veridem/protocol/run_stages.hpp"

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

// A run its guard stopped: the dump (when the run writes a file) and the
// message the user sees (docs/hard-cases.md).  The output file is not written.
template <class T> std::runtime_error stopped_run(const Scene& scene, const RunOptions& options, const RunFault<T>& fault) {
  if (options.output_file.empty()) return std::runtime_error(fault.what());
  const std::string dump = fault_dump_path(options.output_file), not_written = options.output_file + " was not written";
  try {
    write_run(dump, scene, fault.records, fault.dt, fault.k_star, fault.what());
  } catch (const std::exception& e) {
    return std::runtime_error(std::string(fault.what()) + "\nthe dump " + dump + " could not be written (" + e.what() +
                              "); " + not_written);
  }
  return std::runtime_error(std::string(fault.what()) + "\nthe stages so far and the state at that step are in " + dump +
                            " (docs/hard-cases.md); " + not_written);
}

template <class T> StagedRun<T> guarded_stages(const Scene& scene, const RunOptions& options, Progress& progress) {
  const Checkpointing checkpoints{options.output_file.empty() ? "" : checkpoint_path(options.output_file),
                                  options.checkpoint_every, options.resume};
  try {
    return run_scene_stages<T>(scene, progress, checkpoints);
  } catch (const RunFault<T>& fault) {
    throw stopped_run(scene, options, fault);
  }
}

template <class T> RunSummary run_scene_in(const Scene& scene, const RunOptions& options) {
  Progress progress(options.progress);
  const StagedRun<T> run = guarded_stages<T>(scene, options, progress);
  const std::vector<StageRecord<T>>& records = run.records;
  const T dt = run.dt, k_star = run.k_star;
  if (!options.output_file.empty()) {
    write_run(options.output_file, scene, records, dt, k_star);
    std::filesystem::remove(checkpoint_path(options.output_file));  // the output holds all of it now
  }
  const char* formula = with_model(scene.model_index, []<class M>() { return M::contact_law::spring::stress_unit_formula; });
  RunSummary summary{double(dt), double(k_star), formula, {}};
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

}  // namespace veridem
