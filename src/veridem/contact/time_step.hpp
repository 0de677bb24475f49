// The time step of a run and its stability check, from the contact law
// (docs/scenes.md, its [time_step] table; docs/model.md, "Time integration").  One rule for
// the scene checks, the run and `veridem collide`:
//   dt = seconds, or t_c / tc_divisor, with t_c the contact time
//   (contact/pair_timescales.hpp) of a pair of the lightest spheres
//   (m_red = m_min / 2) under the law's constant stiffness k and damping gamma;
//   velocity Verlet is stable while dt < 2 / omega0 = 2 sqrt(m_red / k).
// A law whose stiffness grows with the overlap (Hertz) has neither a fixed
// t_c nor a fixed limit: it needs `seconds`, and its stability is the
// scene's responsibility (docs/model.md).
#pragma once

#include "veridem/contact/pair_timescales.hpp"

#include <optional>

namespace veridem {

enum class TimeStepProblem {
  none,
  no_constant_stiffness,  // tc_divisor given, but the law's t_c depends on the overlap
  overdamped,             // tc_divisor given, but the lightest pair does not oscillate
  unstable,               // dt >= the stability limit
};

template <class T> struct TimeStep {
  T dt = 0;
  std::optional<T> stability_limit;  // 2 / omega0 of the lightest pair, if the law has one
  TimeStepProblem problem = TimeStepProblem::none;
};

template <class Law, class T>
TimeStep<T> resolve_time_step(const std::optional<T>& seconds, const std::optional<T>& tc_divisor, const T& m_lightest,
                              const typename Law::template Params<T>& p) {
  TimeStep<T> out;
  const T m_red = reduced_mass(m_lightest, m_lightest);
  const std::optional<T> k = Law::constant_stiffness(p);
  if (k) out.stability_limit = verlet_stability_limit(m_red, *k);
  if (seconds) {
    out.dt = *seconds;
  } else {
    if (!k) return out.problem = TimeStepProblem::no_constant_stiffness, out;
    const T t_c = contact_duration(m_red, *k, Law::damping(p));
    if (!(t_c > 0)) return out.problem = TimeStepProblem::overdamped, out;
    out.dt = t_c / *tc_divisor;
  }
  if (out.stability_limit && !(out.dt < *out.stability_limit)) out.problem = TimeStepProblem::unstable;
  return out;
}

}  // namespace veridem
