// Relaxation to static equilibrium at fixed box, by one of two methods
// (docs/model.md, "Relaxation"):
//   damped  the scene's own damped dynamics (the static state does not
//           depend on the damping, only the time to reach it does);
//   fire    FIRE, a static solver (relax/fire.hpp): the same forces,
//           steered downhill with an adaptive step.
// Both stop at the same criterion, so they reach the same static state to
// within it.  max_duration counts steps of the scene's dt in both (a FIRE
// step costs one force evaluation, like a damped one).
//
// Criterion: r_F <= tau and r_K <= tau^2 (observables/force_balance.hpp).
// Both are needed: late in a relaxation the slowest mode dominates and
// oscillates, so the net forces pass through zero while the particles still
// move (and E_kin passes through zero at the turning points).  For a
// residual displacement u of that mode, r_F ~ u/delta and r_K ~ (u/delta)^2
// (delta a typical overlap), hence tau and tau^2.
#pragma once

#include "veridem/observables/force_balance.hpp"
#include "veridem/relax/fire.hpp"
#include "veridem/relax/relax_loop.hpp"

#include <cmath>
#include <cstddef>
#include <stdexcept>
#include <string>

namespace veridem {

enum class RelaxationMethod { damped, fire };

// "damped" or "fire"; `where` names the option for the error message.
inline RelaxationMethod relaxation_method(const std::string& name, const std::string& where) {
  if (name == "damped") return RelaxationMethod::damped;
  if (name == "fire") return RelaxationMethod::fire;
  throw std::invalid_argument(where + ": relaxation must be \"damped\" or \"fire\", not \"" + name + "\"");
}

template <class T> struct EquilibriumCriterion {
  T unbalanced_force;  // tau
  T max_duration;      // [s] of simulated time (steps of the scene's dt) before giving up
  RelaxationMethod method = RelaxationMethod::damped;
};

template <class T> bool in_equilibrium(const ForceBalance<T>& b, const T& tau) {
  return b.unbalanced_force <= tau && b.kinetic_ratio <= tau * tau;
}

struct RelaxationOutcome {
  bool relaxed = false;
  std::size_t steps = 0;
  double unbalanced_force = 0, kinetic_ratio = 0;  // at the end
};

namespace detail {
// Steps `dynamics` (a Simulation or a Fire) through relax_loop until the
// criterion holds, or no contact is left (a gas, with no static state to
// wait for).
template <class Model, class T, class Dynamics>
RelaxationOutcome relax(Dynamics& dynamics, const EquilibriumCriterion<T>& criterion, std::size_t max_steps) {
  constexpr std::size_t check_every = 20;  // a check costs about one force evaluation
  RelaxationOutcome out;
  const RelaxLoopEnd end = relax_loop(
      max_steps, check_every, [&] { dynamics.step(); },
      [&] {
        const ForceBalance<T> b = force_balance<Model>(dynamics);
        out.unbalanced_force = static_cast<double>(b.unbalanced_force);
        out.kinetic_ratio = static_cast<double>(b.kinetic_ratio);
        out.relaxed = in_equilibrium(b, criterion.unbalanced_force);
        return out.relaxed || b.contacts == 0;
      },
      [](std::size_t) {});
  out.steps = end.steps;
  return out;
}
}  // namespace detail

template <class Model, class T>
RelaxationOutcome relax_to_equilibrium(Simulation<Model, T>& sim, const EquilibriumCriterion<T>& criterion) {
  using std::ceil;
  const std::size_t max_steps = static_cast<std::size_t>(ceil(criterion.max_duration / sim.dt()));
  if (criterion.method == RelaxationMethod::damped) return detail::relax<Model>(sim, criterion, max_steps);
  Fire<Model, T> fire(sim.system(), sim.params(), sim.dt());
  fire.sort_spatially_every(sim.sort_every());
  const RelaxationOutcome out = detail::relax<Model>(fire, criterion, max_steps);
  sim.restart_from(fire.system());
  return out;
}

}  // namespace veridem
