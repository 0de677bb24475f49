// Relaxation to static equilibrium at fixed box, by the scene's own damped
// dynamics (the static state does not depend on the damping, only the time
// to reach it does).
//
// Criterion (docs/model.md, "Relaxation"): r_F <= tau and r_K <= tau^2
// (observables/force_balance.hpp).  Both are needed: late in a relaxation
// the slowest mode dominates and oscillates, so the net forces pass through
// zero while the particles still move (and E_kin passes through zero at the
// turning points).  For a residual displacement u of that mode, r_F ~ u/delta
// and r_K ~ (u/delta)^2 (delta a typical overlap), hence tau and tau^2.
#pragma once

#include "veridem/observables/force_balance.hpp"

#include <cmath>
#include <cstddef>

namespace veridem {

template <class T> struct EquilibriumCriterion {
  T unbalanced_force;  // tau
  T max_duration;      // [s] of simulated time before giving up
};

template <class T> bool in_equilibrium(const ForceBalance<T>& b, const T& tau) {
  return b.unbalanced_force <= tau && b.kinetic_ratio <= tau * tau;
}

struct RelaxationOutcome {
  bool relaxed = false;
  std::size_t steps = 0;
  double unbalanced_force = 0, kinetic_ratio = 0;  // at the end
};

template <class Model, class T>
RelaxationOutcome relax_to_equilibrium(Simulation<Model, T>& sim, const EquilibriumCriterion<T>& criterion) {
  using std::ceil;
  constexpr std::size_t check_every = 20;  // a check costs about one force evaluation
  const std::size_t max_steps = static_cast<std::size_t>(ceil(criterion.max_duration / sim.dt()));
  RelaxationOutcome out;
  for (;;) {
    const ForceBalance<T> b = force_balance(sim);
    out.unbalanced_force = static_cast<double>(b.unbalanced_force);
    out.kinetic_ratio = static_cast<double>(b.kinetic_ratio);
    out.relaxed = in_equilibrium(b, criterion.unbalanced_force);
    // no contact left: a gas, with no static state to wait for
    if (out.relaxed || out.steps >= max_steps || b.contacts == 0) return out;
    for (std::size_t k = 0; k < check_every; ++k) sim.step();
    out.steps += check_every;
  }
}

}  // namespace veridem
