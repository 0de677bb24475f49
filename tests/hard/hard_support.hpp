// Shared pieces of the hard-case tests (docs/hard-cases.md): small systems
// built by hand, and a stage runner that stops at the first guard fault.
#pragma once

#include "veridem/protocol/compiled_models.hpp"
#include "veridem/contact/model_parameters.hpp"
#include "veridem/contact/time_step.hpp"
#include "veridem/protocol/initial_state.hpp"
#include "support/hand_built.hpp"

#include <string>
#include <vector>

namespace veridem::hard {

using Spring = SpringModel;
using Paper = PaperModel;

template <class T> T stiffness() { return T(100000000); }  // the paper's k [kg/s^2]
template <class T> T density() { return T(2000); }         // [kg/m^3]

// Spheres of the given radii, centres and velocities in a cubic box of edge L.
template <class T>
System<T> spheres(const T& L, const std::vector<T>& radii, const std::vector<Vec3<T>>& x, const std::vector<Vec3<T>>& v) {
  System<T> s = testing::spheres_in_cube<T>(L, radii, x, v, {});
  set_masses(s.particles, density<T>());
  return s;
}

// Two spheres of radius r approaching along x at relative speed 2 u, their
// centres 2 r + gap apart, in a box of edge 10 r (so the pair never meets an
// image of itself).
template <class T> System<T> approaching_pair(const T& r, const T& gap, const T& u) {
  const T L = 10 * r, x0 = L / 4;
  return spheres<T>(L, {r, r}, {Vec3<T>(x0, L / 2, L / 2), Vec3<T>(x0 + 2 * r + gap, L / 2, L / 2)},
                    {Vec3<T>(u, 0, 0), Vec3<T>(-u, 0, 0)});
}

// omega0 = sqrt(k / m_red) of two spheres of mass m.
template <class T> T pair_omega0(const T& mass) {
  using std::sqrt;
  return sqrt(stiffness<T>() / reduced_mass(mass, mass));
}

inline Number number(const std::string& text) { return {text, std::stod(text), {}}; }

// A fixed-box stage of `duration` seconds.
inline Stage run_stage(const std::string& duration) { return {RunStage{number(duration)}, "run", {}}; }

// Runs one stage of sim through the stage runner (the guarded loop of
// `veridem run`); returns the guard's message, or "" if the stage finished.
template <class M, class T> std::string guarded_run(Simulation<M, T>& sim, const Stage& stage) {
  Progress quiet(false);
  const ProbeSettings<T> unused{T(0), {T(0), T(0)}};
  StageRunner<T> runner(sim, 1000, unused, quiet);
  try {
    runner.run(stage, 1);
  } catch (const RunFault<T>& fault) {
    return fault.what();
  }
  return "";
}

}  // namespace veridem::hard
