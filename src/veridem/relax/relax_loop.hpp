// The one relaxation loop: the probes' relaxation (relax_to_equilibrium.hpp)
// and the relax stage (protocol/stages.hpp) both step through it, so both
// test their criterion at the same points:
//   before the first step, every `check_every` steps, and after the last
//   (step `max_steps`); the loop ends at the first check that `settled()`.
// `after_step(n)` runs after step n (sampling, progress).  A check costs
// about one force evaluation; check_every sets how much of the time goes
// into checking, and it must not depend on output settings.
#pragma once

#include <cstddef>
#include <stdexcept>

namespace veridem {

struct RelaxLoopEnd {
  bool settled = false;  // the last check held
  std::size_t steps = 0;
};

// `taken` > 0 continues a loop that was interrupted (protocol/checkpoint.hpp)
// after step `taken` and its after_step: the checks fall on the same steps.
template <class Step, class Settled, class AfterStep>
RelaxLoopEnd relax_loop(std::size_t max_steps, std::size_t check_every, Step&& step, Settled&& settled,
                        AfterStep&& after_step, std::size_t taken = 0) {
  if (check_every == 0) throw std::invalid_argument("relax_loop: check_every must be at least 1");
  auto check_due = [&](std::size_t n) { return n == 0 || n % check_every == 0 || n == max_steps; };
  if (check_due(taken) && settled()) return {true, taken};
  for (std::size_t n = taken + 1; n <= max_steps; ++n) {
    step();
    after_step(n);
    if (check_due(n) && settled()) return {true, n};
  }
  return {false, max_steps};
}

}  // namespace veridem
