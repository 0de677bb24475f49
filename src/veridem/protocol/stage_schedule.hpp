// How many steps a stage integrates and at which box strain rate
// (docs/scenes.md, "Stages").  Written once, for StageRunner and for the
// exports to other codes (export/), which must reproduce veridem's step
// counts and rates exactly.
#pragma once

#include "veridem/linalg.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>

namespace veridem {

template <class T> struct StageSchedule {
  std::size_t steps;    // whole steps; a relax stage may end earlier
  Vec3<T> strain_rate;  // d eps_d / dt of the edges over the whole stage [1/s]
};

// The whole number of steps that covers `duration`.
template <class T> std::size_t steps_covering(const T& duration, const T& dt) {
  using std::ceil;
  return static_cast<std::size_t>(ceil(duration / dt));
}

// run, randomise, and the longest a relax stage may take.
template <class T> StageSchedule<T> fixed_box_schedule(const T& duration, const T& dt) {
  return {steps_covering(duration, dt), Vec3<T>::Zero()};
}

// Isotropic true strain per edge eps = ln(nu_now / nu_target) / 3, spread
// evenly over a whole number of steps so the target is hit exactly.
template <class T>
StageSchedule<T> compress_schedule(const T& volume_fraction_now, const T& target, const T& rate, const T& dt) {
  using std::abs;
  using std::log;
  const T strain = log(volume_fraction_now / target) / 3;
  const std::size_t steps = std::max<std::size_t>(1, steps_covering(abs(strain) / rate, dt));
  const T per_second = strain / (T(steps) * dt);
  return {steps, Vec3<T>(per_second, per_second, per_second)};
}

// Pure shear E_dot = rate (1, 0, -1) until eps_dev (eq. 1) has grown by
// `deviatoric`: it grows by sqrt(3)|rate| per second, so the x and z edges
// strain by -+deviatoric/sqrt(3) in total, spread evenly over whole steps.
template <class T> StageSchedule<T> shear_schedule(const T& rate, const T& deviatoric, const T& dt) {
  using std::abs;
  using std::sqrt;
  const T amplitude = deviatoric / sqrt(T(3));
  const std::size_t steps = std::max<std::size_t>(1, steps_covering(amplitude / abs(rate), dt));
  const T per_second = (rate > 0 ? amplitude : -amplitude) / (T(steps) * dt);
  return {steps, Vec3<T>(per_second, T(0), -per_second)};
}

}  // namespace veridem
