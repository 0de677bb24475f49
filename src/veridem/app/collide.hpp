// `veridem collide`: one head-on collision in a chosen precision and law.
// The inputs are decimal strings, read exactly in the run's precision; the
// result carries those inputs widened exactly to bin50, so the reference
// solution is evaluated for precisely the problem that was simulated.
#pragma once

#include "veridem/precision.hpp"

#include <cstddef>
#include <string>

namespace veridem {

struct CollideInput {
  std::string r1 = "0.5e-3", r2 = "0.5e-3";  // [m]
  std::string k = "1e8";                     // [kg/s^2]
  std::string gamma = "1";                   // [kg/s]
  std::string gamma_b = "0";                 // [kg/s]
  std::string rho = "2000";                  // [kg/m^3]
  std::string v0 = "1";                      // approach speed [m/s]
  std::string dt_divisor = "5000";           // dt = t_c / dt_divisor (e converges at first order: docs/verification.md)
  std::string end = "overlap";               // or "force"
  std::string scheme = "velocity_verlet";    // or "rk4_events" (integrate/scheme.hpp)
  Precision precision = Precision::double_;
};

struct CollideResult {
  // Measured, in the run's precision, rounded to double for reporting.
  double e, t_c, t_start, max_overlap, dt;
  double e_separation;  // -u / u(t_start) when the spheres separate (delta = 0); = e up to background decay
  std::size_t steps;
  // The simulated problem, exactly.
  bin50 r1, r2, m1, m2, k, gamma, gamma_b, gap, v1, v2, time_step;
};

// Throws std::invalid_argument naming the bad option.
CollideResult collide(const CollideInput& input);

template <class T> CollideResult collide_in(const CollideInput& input);

}  // namespace veridem
