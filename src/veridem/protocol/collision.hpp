// One head-on collision of two free spheres, measured the way the
// reference (reference/two_body_collision.hpp) defines it.
//
// Sphere 1 (radius r1) and sphere 2 (r2) start on the x axis of a periodic
// cube of edge 4 (r1 + r2), a surface gap `gap` apart, approaching with
// relative speed v0 and zero total momentum.  Measured from the trajectory:
//   t_start  when the overlap delta first turns positive,
//   t_end    when delta returns to 0 (contact_end = overlap) or the law's
//            force before its end rule (k delta + gamma d delta/dt for the
//            paper's law) reaches 0 (contact_end = force),
//   t_c = t_end - t_start,  e = -u(t_end) / u(t_start),  u = d delta/dt,
//   e_separation = -u / u(t_start) when delta returns to 0: for the force end
//            after the spheres flew apart freely (no force between t_end and
//            separation), so it equals e up to background decay.
// Crossing times and u are interpolated linearly between the two steps that
// bracket the crossing (second-order accurate for smooth crossings), so the
// measurement converges with dt rather than being quantised to whole steps.
// With Scheme::rk4_events the scheme's own event times are used instead
// (protocol/collision_by_events.hpp), so the measurement keeps its order.
#pragma once

#include "veridem/protocol/collision_by_events.hpp"
#include "veridem/protocol/collision_setup.hpp"

#include <stdexcept>
#include <type_traits>

namespace veridem {

// `bound` is the longest the contact may take [s] after the spheres meet.
template <class Model, class T>
CollisionMeasurement<T> measure_collision(const CollisionSetup<T>& c, const typename Model::template Params<T>& params,
                                          const T& bound) {
  using Law = typename Model::contact_law;
  constexpr bool ends_at_zero_force = std::is_same_v<typename Law::end_rule, EndAtZeroForce>;
  if (c.scheme == Scheme::rk4_events) return measure_collision_by_events<Model>(c, params, bound);
  Simulation<Model, T> sim(collision_system(c), params, c.dt);
  struct Sample {
    T time, overlap, rate, force;
  };
  auto sample = [&]() {
    const System<T>& s = sim.system();
    const Vec3<T> l = minimum_image(s.particles.position[0], s.particles.position[1], s.box.edges());
    // head-on along x: n = (1, 0, 0), |l| = l_x
    PairGeometry<T> g{Vec3<T>(1, 0, 0), l.x(), c.r1 + c.r2 - l.x(),
                      s.particles.velocity[0].x() - s.particles.velocity[1].x(), reduced_radius(c.r1, c.r2)};
    return Sample{s.time, g.overlap, g.overlap_rate, Law::force_before_end(g, params.contact)};
  };
  auto crossing = [](const Sample& a, const Sample& b, T Sample::*of) {
    const T w = (a.*of) / ((a.*of) - (b.*of));  // fraction of the step at which `of` crosses 0
    return Sample{a.time + w * (b.time - a.time), 0, a.rate + w * (b.rate - a.rate), 0};
  };
  const std::size_t max_steps = step_budget(c, bound);
  CollisionMeasurement<T> m{};
  Sample previous = sample();
  bool touching = false;
  Sample start{};
  for (std::size_t step = 1; step <= max_steps; ++step) {
    sim.step();
    const Sample now = sample();
    if (!touching && previous.overlap <= 0 && now.overlap > 0) {
      touching = true;
      start = crossing(previous, now, &Sample::overlap);
    } else if (touching) {
      if (now.overlap > m.max_overlap) m.max_overlap = now.overlap;
      const bool ended = ends_at_zero_force ? now.force <= 0 : now.overlap <= 0;
      if (ended && m.steps == 0) {
        const Sample end = crossing(previous, now, ends_at_zero_force ? &Sample::force : &Sample::overlap);
        m.t_start = start.time;
        m.t_c = end.time - start.time;
        m.e = -end.rate / start.rate;
        m.steps = step;
      }
      if (m.steps != 0 && now.overlap <= 0) {
        m.e_separation = -crossing(previous, now, &Sample::overlap).rate / start.rate;
        return m;
      }
    }
    previous = now;
  }
  throw std::runtime_error(touching ? "collide: the contact did not end (over-damped with contact_end = overlap?)"
                                    : "collide: the spheres never touched");
}

}  // namespace veridem
