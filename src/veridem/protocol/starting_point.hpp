// Where a run starts (docs/scenes.md): the initial system, dt and k* of a
// scene, from its particles and box, from a saved run state, or from a
// golden case's initial state.
#pragma once

#include "veridem/contact/pair_timescales.hpp"
#include "veridem/io/golden_state_reader.hpp"
#include "veridem/io/state_reader.hpp"
#include "veridem/protocol/initial_state.hpp"

#include <algorithm>
#include <stdexcept>

namespace veridem {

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

// The initial system, dt and k* of a run: from the scene, or from the state
// it starts from (a run file's dt and k* unless [time_step] is given; a
// golden case needs [time_step] and k* = k/(2<r>), <r> the state's mean radius).
template <class T> struct Start {
  System<T> system;
  T dt, k_star;
};

template <class T> T mean_radius(const Particles<T>& p) {
  T sum = 0;
  for (const T& r : p.radius) sum += r;
  return sum / T(p.size());
}

template <class T> T nominal_mean_radius(const Scene& scene, const Particles<T>& p) {
  if (scene.particles.radius) return scene.particles.radius->mean.as<T>();
  return mean_radius(p);
}

// A scene's own dt must be stable for the lightest pair of a state read from `file`.
template <class T> void check_stable(const Scene& scene, const Start<T>& s, const T& k, const std::string& file) {
  const T m_min = *std::min_element(s.system.particles.mass.begin(), s.system.particles.mass.end());
  if (!(s.dt < verlet_stability_limit(m_min / 2, k)))
    throw std::invalid_argument(scene.path + ": the time step " + to_decimal(s.dt) +
                                " s exceeds the stability limit 2/omega0 of the lightest pair in " + file);
}

template <class T> Start<T> starting_point(const Scene& scene) {
  const T k = scene.effect("linear_spring")->parameters.at("k").as<T>();
  if (scene.start && !scene.start->golden.empty()) {  // [time_step] is required (scene/load_scene.cpp)
    const std::string& file = scene.start->golden;
    Start<T> s{read_golden_state<T>(file, scene.start->case_id), T(0), T(0)};
    s.dt = time_step(scene, s.system.particles);
    s.k_star = k / (2 * mean_radius(s.system.particles));
    check_stable(scene, s, k, file + " case " + scene.start->case_id);
    return s;
  }
  if (scene.start) {
    const std::string& file = scene.start->file;  // relative to the working directory, as [output] file
    const h5::InputFile run = open_run_file(file);
    Start<T> s{read_state<T>(run, scene.start->stage), T(0), T(0)};  // the box at rest
    s.dt = scene.time_step.seconds || scene.time_step.tc_divisor ? time_step(scene, s.system.particles)
                                                                  : from_decimal<T>(run.read_string_attribute("/", "dt"));
    s.k_star = T(run.read_float64_attribute("/", "k_star"));
    check_stable(scene, s, k, file);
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

}  // namespace veridem
