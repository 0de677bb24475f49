// The run guard (docs/hard-cases.md, "Runtime guards"): what is wrong with a
// simulation's current state, in words naming the particles (by id), or nothing.
//
//   overlap   a pair beyond the overlap limit (contact/overlap_limit.hpp),
//             found by the force loop itself in every force evaluation;
//   values    a non-finite position, velocity or force.  Scanning them costs
//             a pass over the particles, so it runs every
//             `non_finite_check_every` steps (and at every sample and at the
//             end of each stage); a non-finite value cannot heal in between:
//             a NaN or Inf force makes the velocity, then the position
//             non-finite, and a position stays so (x + dt v, wrap).
// Neither check changes a value of the run.
#pragma once

#include "veridem/integrate/velocity_verlet.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

namespace veridem {

inline constexpr std::size_t non_finite_check_every = 100;

// Six significant digits: enough to read a message by.
inline std::string brief_number(double x) {
  char text[32];
  std::snprintf(text, sizeof text, "%.6g", x);
  return text;
}

namespace detail {
template <class T> bool finite(const Vec3<T>& v) {
  using std::isfinite;
  return isfinite(v[0]) && isfinite(v[1]) && isfinite(v[2]);
}

inline std::string id_list(const std::vector<std::size_t>& ids) {
  constexpr std::size_t shown = 10;
  std::string s;
  for (std::size_t k = 0; k < ids.size() && k < shown; ++k) s += (k ? ", " : "") + std::to_string(ids[k]);
  if (ids.size() > shown) s += ", ... (" + std::to_string(ids.size()) + " in all)";
  return s;
}
}  // namespace detail

template <class Model, class T> std::string overlap_problem(const Simulation<Model, T>& sim) {
  const OverlapAlarm& a = sim.overlap_alarm();
  if (!a.raised) return "";
  const auto& x = sim.system().particles;
  using std::sqrt;
  const T distance = sqrt(minimum_image(x.position[a.i], x.position[a.j], sim.system().box.edges()).squaredNorm());
  const T fraction = (x.radius[a.i] + x.radius[a.j] - distance) / std::min(x.radius[a.i], x.radius[a.j]);
  const std::string pair = "particles " + std::to_string(x.id_of(a.i)) + " and " + std::to_string(x.id_of(a.j));
  if (!(distance > 0))
    return pair + " have coincident centres (distance 0): the contact has no normal; two spheres never get there "
                  "unless the time step or the driving is far too large, or the input places them so";
  return pair + " overlap by " + brief_number(static_cast<double>(fraction)) +
         " times the smaller radius: the smaller centre is inside the larger sphere, beyond the model's limit "
         "(docs/hard-cases.md); the time step, the strain rate or the speeds are too large for the stiffness";
}

template <class Model, class T> std::string non_finite_problem(const Simulation<Model, T>& sim) {
  const auto& p = sim.system().particles;
  std::vector<std::size_t> bad;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (!detail::finite(p.position[i]) || !detail::finite(p.velocity[i]) || !detail::finite(sim.forces()[i]))
      bad.push_back(p.id_of(i));
  if (bad.empty()) return "";
  std::sort(bad.begin(), bad.end());
  return "non-finite (NaN or Inf) position, velocity or force of particle" + std::string(bad.size() > 1 ? "s " : " ") +
         detail::id_list(bad);
}

// The problems of sim's state, "; "-joined, or empty; scan_values: also scan
// for non-finite values.
template <class Model, class T> std::string run_problem(const Simulation<Model, T>& sim, bool scan_values) {
  std::string problem = overlap_problem(sim);
  if (scan_values) {
    const std::string values = non_finite_problem(sim);
    if (!values.empty()) problem += (problem.empty() ? "" : "; ") + values;
  }
  return problem;
}

}  // namespace veridem
