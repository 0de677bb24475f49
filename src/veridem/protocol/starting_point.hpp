// Where a run starts (docs/scenes.md): the initial system, dt and k* of a
// scene, from its particles and box, from a saved run state, or from a
// golden case's initial state.
#pragma once

#include "veridem/contact/time_step.hpp"
#include "veridem/io/golden_state_reader.hpp"
#include "veridem/io/state_reader.hpp"
#include "veridem/protocol/initial_state.hpp"
#include "veridem/scene/model_params.hpp"

#include <algorithm>
#include <optional>
#include <stdexcept>

namespace veridem {

// dt from the scene (contact/time_step.hpp): seconds, or t_c of two of the
// lightest spheres / divisor -- the distribution's r_min, as the paper's group
// does; for an explicit list or a saved state the lightest sphere.  A dt the
// law cannot derive, or one at or above the stability limit, is refused
// naming `source` (where the particles came from).
template <class M, class T>
T time_step(const Scene& scene, const Particles<T>& p, const typename M::template Params<T>& params,
            const std::string& source) {
  T m_min = *std::min_element(p.mass.begin(), p.mass.end());
  if (scene.particles.radius) m_min = sphere_volume(scene.particles.radius->r_min<T>()) * scene.particles.density.as<T>();
  std::optional<T> seconds, divisor;
  if (scene.time_step.seconds) seconds = scene.time_step.seconds->as<T>();
  else divisor = scene.time_step.tc_divisor->as<T>();
  const TimeStep<T> step = resolve_time_step<typename M::contact_law>(seconds, divisor, m_min, params.contact);
  switch (step.problem) {
    case TimeStepProblem::none: break;
    case TimeStepProblem::no_constant_stiffness:
      throw std::invalid_argument(scene.path + ": [time_step] tc_divisor: the contact law has no overlap-independent "
                                               "contact time; give seconds");
    case TimeStepProblem::overdamped:
      throw std::invalid_argument(scene.path + ": [time_step] tc_divisor: the lightest pair in " + source +
                                  " is over-damped, so it has no contact time; give seconds");
    case TimeStepProblem::unstable:
      throw std::invalid_argument(scene.path + ": the time step " + to_decimal(step.dt) +
                                  " s exceeds the stability limit 2/omega0 of the lightest pair in " + source);
  }
  return step.dt;
}

// The initial system, dt and k* of a run: from the scene, or from the state
// it starts from (a run file's dt and k* unless [time_step] is given; a
// golden case needs [time_step] and k* from the state's mean radius).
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

// The stress unit k* of the law for the mean radius (contact/contact_law.hpp).
template <class M, class T> T stress_unit(const typename M::template Params<T>& params, const T& mean) {
  return M::contact_law::stress_unit(params.contact, mean);
}

template <class M, class T> Start<T> starting_point(const Scene& scene, const typename M::template Params<T>& params) {
  if (scene.start && !scene.start->golden.empty()) {  // [time_step] is required (scene/load_scene.cpp)
    const std::string& file = scene.start->golden;
    Start<T> s{read_golden_state<T>(file, scene.start->case_id), T(0), T(0)};
    s.dt = time_step<M>(scene, s.system.particles, params, file + " case " + scene.start->case_id);
    s.k_star = stress_unit<M>(params, mean_radius(s.system.particles));
    return s;
  }
  if (scene.start) {
    const std::string& file = scene.start->file;  // relative to the working directory, as [output] file
    const h5::InputFile run = open_run_file(file);
    Start<T> s{read_state<T>(run, scene.start->stage), T(0), T(0)};  // the box at rest
    if (scene.time_step.seconds || scene.time_step.tc_divisor) {
      s.dt = time_step<M>(scene, s.system.particles, params, file);
    } else {
      s.dt = from_decimal<T>(run.read_string_attribute("/", "dt"));
      const std::optional<T> seconds = s.dt;
      const std::optional<T> no_divisor;  // named: GCC 12 falsely warns on an empty temporary (docs/building.md)
      const T m_min = *std::min_element(s.system.particles.mass.begin(), s.system.particles.mass.end());
      if (resolve_time_step<typename M::contact_law>(seconds, no_divisor, m_min, params.contact).problem !=
          TimeStepProblem::none)
        throw std::invalid_argument(scene.path + ": the time step " + to_decimal(s.dt) + " s of " + file +
                                    " exceeds the stability limit 2/omega0 of its lightest pair under this scene's law");
    }
    s.k_star = T(run.read_float64_attribute("/", "k_star"));
    return s;
  }
  RandomStream random(scene.seed);
  Start<T> s{initial_system<T>(scene, random), T(0), T(0)};
  if (const auto* first = scene.stages.front().as<RandomiseStage>()) {
    randomise_positions(s.system, random);
    randomise_velocities(s.system, random, first->speed.as<T>());
  }
  s.dt = time_step<M>(scene, s.system.particles, params, "the scene");
  s.k_star = stress_unit<M>(params, nominal_mean_radius(scene, s.system.particles));
  return s;
}

// The same for the scene's own model (chosen when it loaded).
template <class T> Start<T> starting_point(const Scene& scene) {
  return with_model(scene.model_index, [&]<class M>() { return starting_point<M, T>(scene, model_params<M, T>(scene)); });
}

// Compiled once per precision, in app/run_<precision>.cpp (docs/building.md).
#define VERIDEM_STARTING_POINT(how, T) how template Start<T> starting_point<T>(const Scene&);
VERIDEM_FOR_EACH_PRECISION(VERIDEM_STARTING_POINT, extern)

}  // namespace veridem
