// The head-on collision of protocol/collision.hpp measured with the event
// scheme (Scheme::rk4_events): the contact start and end are the events the
// scheme located (integrate/event_rk4.hpp), so t_start, t_c and
// e = -u(t_end) / u(t_start) carry the scheme's fourth order, not the second
// order of a linear interpolation between steps.  The quantities no event
// marks, the maximum overlap (delta' = 0) and, after a force end, the
// separation (delta = 0), are found on the cubic Hermite interpolant of delta
// between the two samples around them (delta and delta' at both: fourth
// order as well).
#pragma once

#include "veridem/protocol/collision_setup.hpp"

#include <algorithm>
#include <stdexcept>
#include <type_traits>

namespace veridem {

template <class Model, class T>
CollisionMeasurement<T> measure_collision_by_events(const CollisionSetup<T>& c,
                                                    const typename Model::template Params<T>& params, const T& bound) {
  using Law = typename Model::contact_law;
  constexpr bool ends_at_zero_force = std::is_same_v<typename Law::end_rule, EndAtZeroForce>;
  Simulation<Model, T> sim(collision_system(c), params, c.dt, Scheme::rk4_events);
  struct Sample {
    T time, overlap, rate;
  };
  auto sample = [&]() {
    const System<T>& s = sim.system();
    const Vec3<T> l = minimum_image(s.particles.position[0], s.particles.position[1], s.box.edges());
    return Sample{s.time, c.r1 + c.r2 - l.x(), s.particles.velocity[0].x() - s.particles.velocity[1].x()};
  };
  auto overlap_between = [](const Sample& a, const Sample& b) {
    const T h = b.time - a.time;
    return HermiteSegment<T, T>{a.overlap, b.overlap, h * a.rate, h * b.rate};
  };
  const std::size_t max_steps = step_budget(c, bound);
  CollisionMeasurement<T> m{};
  Sample previous = sample();
  bool touching = false;
  T u_start = 0;
  for (std::size_t step = 1; step <= max_steps; ++step) {
    sim.step();
    const Sample now = sample();
    if (touching && m.steps == 0) {
      m.max_overlap = std::max(m.max_overlap, now.overlap);
      if (previous.rate > 0 && !(now.rate > 0)) {  // the maximum is inside this step
        const auto delta = overlap_between(previous, now);
        const T theta = narrow(T(0), T(1), [&](const T& t) { return !(delta.slope(t) > 0); });
        m.max_overlap = std::max(m.max_overlap, delta.at(theta));
      }
    }
    for (const ContactEvent<T>& event : sim.events()) {
      if (!touching && event.begins) {
        touching = true;
        m.t_start = event.time;
        u_start = event.overlap_rate;
      } else if (touching && !event.begins && m.steps == 0) {
        m.t_c = event.time - m.t_start;
        m.e = -event.overlap_rate / u_start;
        m.steps = step;
        if (!ends_at_zero_force) {
          m.e_separation = m.e;
          return m;
        }
        previous = {event.time, event.overlap, event.overlap_rate};  // free flight from here
      }
    }
    if (m.steps != 0 && !(now.overlap > 0)) {  // separated after a force end
      const auto delta = overlap_between(previous, now);
      const T theta = narrow(T(0), T(1), [&](const T& t) { return !(delta.at(t) > 0); });
      m.e_separation = -delta.slope(theta) / (now.time - previous.time) / u_start;
      return m;
    }
    previous = now;
  }
  throw std::runtime_error(touching ? "collide: the contact did not end (over-damped with contact_end = overlap?)"
                                    : "collide: the spheres never touched");
}

}  // namespace veridem
