// The body of run_scene_in<T>; included only by the per-precision
// instantiation files, so each precision compiles in its own unit.
#pragma once

#include "veridem/contact/pair_timescales.hpp"
#include "veridem/io/run_writer.hpp"
#include "veridem/io/state_reader.hpp"
#include "veridem/protocol/initial_state.hpp"
#include "veridem/protocol/run_scene.hpp"
#include "veridem/protocol/stages.hpp"
#include "veridem/scene/model_params.hpp"

#include <algorithm>
#include <stdexcept>

namespace veridem {

template <class T> Snapshot<double> to_double(const Snapshot<T>& s) {
  auto d = [](const auto& x) { return static_cast<double>(x); };
  return {d(s.time), s.strain.template cast<double>(), s.edges.template cast<double>(), d(s.volume_fraction),
          s.stress.template cast<double>(), s.fabric.template cast<double>(), d(s.pressure), d(s.stress_dev),
          d(s.stress_dev_signed), d(s.fabric_v), d(s.fabric_dev), d(s.fabric_dev_signed), d(s.strain_v),
          d(s.strain_dev), d(s.coordination), d(s.coordination_nonrattler), d(s.rattler_fraction),
          d(s.kinetic_energy), d(s.elastic_energy), d(s.dissipation_rate), d(s.inertial_number), s.contacts};
}

// dt from the scene: seconds, or t_c of two of the smallest spheres / divisor
// (the distribution's r_min, as the paper's group does; for an explicit list
// the lightest sphere).
template <class T> T time_step(const Scene& scene, const Particles<T>& p) {
  if (scene.time_step.seconds) return scene.time_step.seconds->as<T>();
  T m_min = *std::min_element(p.mass.begin(), p.mass.end());
  if (scene.particles.radius) {
    const T r_min = 2 * scene.particles.radius->mean.as<T>() / (1 + scene.particles.radius->width_ratio.as<T>());
    m_min = sphere_volume(r_min) * scene.particles.density.as<T>();
  }
  const T k = scene.effect("linear_spring")->parameters.at("k").as<T>();
  const EffectSpec* dashpot = scene.effect("normal_dashpot");
  const T gamma = dashpot ? dashpot->parameters.at("gamma").as<T>() : T(0);
  return contact_duration(reduced_mass(m_min, m_min), k, gamma) / scene.time_step.tc_divisor->as<T>();
}

template <class T> T nominal_mean_radius(const Scene& scene, const Particles<T>& p) {
  if (scene.particles.radius) return scene.particles.radius->mean.as<T>();
  T sum = 0;
  for (const T& r : p.radius) sum += r;
  return sum / T(p.size());
}

// The initial system, dt and k* of a run: from the scene, or from the state
// it starts from (then dt and k* are the file's unless [time_step] is given).
template <class T> struct Start {
  System<T> system;
  T dt, k_star;
};

template <class T> Start<T> starting_point(const Scene& scene) {
  const T k = scene.effect("linear_spring")->parameters.at("k").as<T>();
  if (scene.start) {
    const std::string& file = scene.start->file;  // relative to the working directory, as [output] file
    const h5::InputFile run = open_run_file(file);
    Start<T> s{read_state<T>(run, scene.start->stage), T(0), T(0)};  // the box at rest
    s.dt = scene.time_step.seconds || scene.time_step.tc_divisor ? time_step(scene, s.system.particles)
                                                                  : from_decimal<T>(run.read_string_attribute("/", "dt"));
    s.k_star = T(run.read_float64_attribute("/", "k_star"));
    const T m_min = *std::min_element(s.system.particles.mass.begin(), s.system.particles.mass.end());
    if (!(s.dt < verlet_stability_limit(m_min / 2, k)))
      throw std::invalid_argument(scene.path + ": the time step " + to_decimal(s.dt) +
                                  " s exceeds the stability limit 2/omega0 of the lightest pair in " + file);
    return s;
  }
  RandomStream random(scene.seed);
  Start<T> s{initial_system<T>(scene, random), T(0), T(0)};
  const Stage& first = scene.stages.front();
  if (first.kind == StageKind::randomise) {
    randomise_positions(s.system, random);
    randomise_velocities(s.system, random, first.at("speed").as<T>());
  }
  s.dt = time_step(scene, s.system.particles);
  s.k_star = k / (2 * nominal_mean_radius(scene, s.system.particles));
  return s;
}

template <class M, class T> RunSummary run_model(const Scene& scene, const RunOptions& options) {
  Start<T> start = starting_point<T>(scene);
  const T dt = start.dt, k_star = start.k_star;
  Simulation<M, T> sim(std::move(start.system), model_params<M, T>(scene), dt);
  Progress progress(options.progress);
  const ProbeSettings<T> probes{scene.probes.amplitude.as<T>(),
                                {scene.probes.unbalanced_force.as<T>(), scene.probes.max_duration.as<T>()}};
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
