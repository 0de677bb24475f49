// Golden cases for event-accurate schemes: the inputs of every linear
// collision case (golden/collisions.cpp), judged against the exact solution
// with a tolerance only a scheme that is accurate across contact start and
// end meets at that dt.  Id: the linear case's id + "-event-accurate";
// every quantity has scheme "event-accurate" (docs/golden-format.md): a
// scheme that locates each contact start and end inside its step and
// integrates the smooth pieces between them to fourth order or better, such
// as veridem's rk4_events or an exact piecewise solution.
//
// Expected values, all from reference/two_body_collision.hpp in 50 digits of
// exactly the stored inputs:
//   e, t_c, max_overlap   at the contact start and end as the scheme locates them;
//   position, velocity    the exact state at t = n dt, every step.
//
// Tolerances: an a-priori bound for classical RK4 split at located events
// (below), plus the round-off floor; before writing, the generator checks
// that veridem's own rk4_events run meets every one.  Velocity Verlet misses
// them by orders of magnitude at these dt (docs/accuracy-cost.md), so these
// cases tell an event-accurate code from a first-order one.
//
// The bound.  In energy coordinates z = (sqrt(k) delta, sqrt(m1) v1,
// sqrt(m2) v2), |z|^2/2 = kinetic + elastic energy, the contact phase is
// z' = A z with |A| <= L = omega0 + 2 eta + gamma_b/m_light (spring: skew,
// norm omega0; dashpot and background: negative semidefinite, norms gamma/m_red
// = 2 eta and gamma_b/m_light), and the flow does not expand |z|.
//   RK4 step: R(hA) - e^{hA} = -sum_{k>=5} (hA)^k/k!, norm <= (hL)^5 e^{hL}/120.
//   Global: y_n - e^{nhA} y_0 = sum_j e^{(n-1-j)hA} (R - e^{hA}) y_j (telescoping),
//     so |error| / |z0| <= K/(1-K), K = (hL)^4 (L t_c) e^{hL}/120 over the contact
//     (free flight likewise with L_free = gamma_b/m_light over the whole run).
//   Events are located on the cubic Hermite interpolant of the step, whose
//     position error is <= h^4 |x''''|/384 <= (hL)^4 u0/(384 omega0) in delta
//     (|z0| = sqrt(m_red) u0 at zero total momentum); the switching function
//     g (delta, or f/k = delta + (gamma/k) delta' for the force end) is then off
//     by (1 + 2 zeta at the force end) (eps + (hL)^4/384) u0/omega0, and the event
//     time by that over |g'| at the exact end.
//   Switching at a wrong time adds the jump of the pair force times the time
//     error: the dashpot's gamma u, 2 eta u per unit time in u, at an overlap
//     start or end; nothing at a force end (f = 0 there).
// Not the Hertzian cases: the Hertz force grows as delta^(3/2), not smooth at
// contact start, where RK4 loses its order.
#include "reference/two_body_collision.hpp"
#include "veridem/contact/model_parameters.hpp"
#include "veridem/contact/pair_timescales.hpp"
#include "veridem/golden/collision_specs.hpp"
#include "veridem/golden/families.hpp"
#include "veridem/golden/scene_text.hpp"
#include "veridem/golden/widen.hpp"
#include "veridem/protocol/compiled_models.hpp"

#include <cmath>
#include <stdexcept>

namespace veridem::golden {
namespace {

using namespace collision;
using R = reference::Real;

std::string event_id(const Spec& s) { return id_of(s) + "-event-accurate"; }

// What veridem's rk4_events run of a case gives: its trajectory and its own
// measurement (the located events, the peak on the step's Hermite interpolant).
struct EventRun {
  Trajectory<double> path;
  Measured measured{0, 0, 0};
};

template <class M> EventRun run_events(const System<double>& start, const typename M::template Params<double>& params, double dt) {
  Simulation<M, double> sim(start, params, dt, Scheme::rk4_events);
  EventRun run;
  run.path.push_back(row(sim.system()));
  struct Sample {
    double overlap, rate;
  };
  auto sample = [&]() {
    const auto& p = sim.system().particles;
    const Vec3<double> l = minimum_image(p.position[0], p.position[1], sim.system().box.edges());
    return Sample{p.radius[0] + p.radius[1] - l.norm(), (p.velocity[0] - p.velocity[1]).dot(l / l.norm())};
  };
  Sample previous = sample();
  double t_start = 0, u_start = 0;
  bool touching = false, ended = false;
  std::size_t after = 0;
  for (std::size_t step = 1; after < 2; ++step) {
    if (step > 1000000) throw std::runtime_error("golden collisions: the spheres did not separate");
    sim.step();
    run.path.push_back(row(sim.system()));
    const Sample now = sample();
    if (touching && !ended) {
      run.measured.max_overlap = std::max(run.measured.max_overlap, now.overlap);
      if (previous.rate > 0 && !(now.rate > 0)) {  // the peak is inside this step
        const HermiteSegment<double, double> delta{previous.overlap, now.overlap, dt * previous.rate, dt * now.rate};
        const double theta = narrow(0.0, 1.0, [&](double t) { return !(delta.slope(t) > 0); });
        run.measured.max_overlap = std::max(run.measured.max_overlap, delta.at(theta));
      }
    }
    for (const ContactEvent<double>& event : sim.events()) {
      if (!touching && event.begins) {
        touching = true;
        t_start = event.time, u_start = event.overlap_rate;
      } else if (touching && !ended && !event.begins) {
        ended = true;
        run.measured.t_c = event.time - t_start;
        run.measured.e = -event.overlap_rate / u_start;
      }
    }
    if (ended && !(now.overlap > 0)) ++after;
    previous = now;
  }
  return run;
}

// The exact state at t = n dt for every row of the trajectory: along the
// line of centres from the two-body solution, plus the (round-off sized)
// velocity components across it, which only the background damping slows.
Trajectory<bin50> exact_trajectory(const System<double>& start, const reference::CollisionSetup& setup,
                                   const reference::TwoBodyCollision& solution, double dt, std::size_t rows) {
  const auto& p = start.particles;
  std::array<R, 3> n{}, x0{}, v_across0[2];
  const R distance = line_of_centres(start).distance;
  for (int c = 0; c < 3; ++c) {
    n[c] = (R(p.position[1][c]) - R(p.position[0][c])) / distance;
    x0[c] = R(p.position[0][c]);
  }
  for (int i = 0; i < 2; ++i) {
    R along = 0;
    for (int c = 0; c < 3; ++c) along += R(p.velocity[i][c]) * n[c];
    for (int c = 0; c < 3; ++c) v_across0[i][c] = R(p.velocity[i][c]) - along * n[c];
  }
  Trajectory<bin50> path;
  for (std::size_t k = 0; k < rows; ++k) {
    const R t = R(k) * R(dt);
    const reference::TwoBodyState s = solution.state_at(t);
    std::array<Vec3<bin50>, 4> r;
    for (int i = 0; i < 2; ++i) {
      const R m = R(p.mass[i]);
      // across the line: v = v0 exp(-gamma_b t/m), x = x(0) + v0 (m/gamma_b)(1 - exp(-gamma_b t/m))
      const R decay = setup.gamma_b > 0 ? R(exp(-setup.gamma_b * t / m)) : R(1);
      const R travelled = setup.gamma_b > 0 ? R(m / setup.gamma_b * (1 - decay)) : t;
      const R along_x = i == 0 ? s.x1 : s.x2, along_v = i == 0 ? s.v1 : s.v2;
      for (int c = 0; c < 3; ++c) {
        r[i][c] = bin50(x0[c] + along_x * n[c] + v_across0[i][c] * travelled);
        r[2 + i][c] = bin50(along_v * n[c] + v_across0[i][c] * decay);
      }
    }
    path.push_back(r);
  }
  return path;
}

struct Bounds {
  double e, t_c, max_overlap, velocity, position;  // e, t_c, max_overlap relative; velocity [m/s], position [m]
};

// The a-priori bounds of the header for one case, from its inputs and the
// exact solution x.
Bounds event_bounds(const System<double>& start, const reference::CollisionSetup& setup, const reference::CollisionResult& x, double dt,
                    double run_time, bool force_end) {
  const auto& p = start.particles;
  const double m1 = p.mass[0], m2 = p.mass[1], m_red = reduced_mass(m1, m2), m_light = std::min(m1, m2);
  const double k = double(setup.k), gamma = double(setup.gamma), gamma_b = double(setup.gamma_b);
  const double omega0 = std::sqrt(k / m_red), eta = gamma / (2 * m_red), zeta = eta / omega0;
  const double u0 = double(setup.v1 - setup.v2), e = double(x.e), t_c = double(x.t_c);
  const double L = omega0 + 2 * eta + gamma_b / m_light, L_free = gamma_b / m_light;
  auto global = [&](double rate, double duration) {  // K/(1-K)
    const double K = std::pow(dt * rate, 4) * rate * duration * std::exp(dt * rate) / 120;
    if (!(K < 0.5)) throw std::logic_error("golden collisions: dt too coarse for the event bound");
    return K / (1 - K);
  };
  const double eps_contact = global(L, t_c), eps_free = global(L_free, run_time);
  const double hermite = std::pow(dt * L, 4) / 384;
  // |g'| at the exact end: u there, plus (gamma/k) u' for the force end, u' = -gamma_b (v1/m1 - v2/m2) (f = 0)
  const double u_end = double(x.at_end.v1 - x.at_end.v2);
  const double g_rate = force_end ? std::abs(u_end - gamma / k * gamma_b * double(x.at_end.v1 / R(m1) - x.at_end.v2 / R(m2)))
                                  : std::abs(u_end);
  const double dt_end = (force_end ? 1 + 2 * zeta : 1) * (eps_contact + eps_free + hermite) * u0 / omega0 / g_rate;
  // Free flight: the interpolant's error from delta'''' <= L_free^3 u0, and
  // the approach's own position error eps_free u0 t over at most the run time.
  const double dt_start = std::pow(dt, 4) * std::pow(L_free, 3) / 384 + eps_free * run_time;
  // Relative to u0: trajectory, the dashpot's jump at a wrong start (and end, overlap end only).
  const double eps_total = eps_contact + eps_free + 2 * eta * dt_start + (force_end ? 0 : 2 * eta * e * dt_end);
  // |u'| at the end: 2 eta e u0 (the dashpot at delta = 0) or ~0 at f = 0, plus the background's L_free u0.
  const double u_rate_end = (force_end ? 0 : 2 * eta * e) + L_free;
  // Round-off: the floor of the velocity-Verlet cases, for 4 force evaluations a step.
  const double floor = round_off_floor(4 * t_c / dt, p.radius[0] + p.radius[1], double(x.max_overlap));
  Bounds b;
  b.e = (eps_total + u_rate_end * dt_end) / e + L_free * dt_start + floor;
  b.t_c = (dt_start + dt_end) / t_c + floor;
  b.max_overlap = (eps_total + hermite) * u0 / omega0 / double(x.max_overlap) + floor;
  b.velocity = eps_total * std::sqrt(m_red / m_light) * u0;
  b.position = b.velocity * run_time;
  return b;
}

// position and velocity at every step: the exact state, with the bound plus
// the round-off of a double run (10 x veridem's rk4_events run's deviation from
// the same scheme in float128, at least 4 ulp of the largest value).
void add_exact_trajectory(Case& c, const Trajectory<bin50>& exact_path, const Trajectory<double>& path,
                          const Trajectory<float128>& wide, const Bounds& bounds) {
  for (const auto& [name, first, units] : {std::tuple{"position", 0, "m"}, std::tuple{"velocity", 2, "m/s"}}) {
    Expected q;
    q.name = name, q.shape = {exact_path.size(), 2, 3}, q.value = flatten_rows(exact_path, first), q.units = units;
    q.precision = "bin50";
    q.convention = std::string("row k is the state at t = k dt (row 0: the input); particle 0, 1; x, y, z") +
                   (first == 0 ? ", positions inside [0, L)" : "");
    q.oracle = "exact two-body solution of the stored inputs at t = k dt, 50 digits (reference/two_body_collision.hpp)";
    q.scheme = "event-accurate";
    const double roundoff = largest_difference(flatten_rows(path, first), flatten_rows(wide, first));
    double scale = 0;
    for (const bin50& v : q.value) scale = std::max(scale, std::abs(double(v)));
    q.tolerance_abs = (first == 0 ? bounds.position : bounds.velocity) + std::max(10 * roundoff, 4 * eps<double>() * scale);
    q.tolerance_reason = "the a-priori bound of RK4 split at located contact events (golden/event_collisions.cpp: |z error| <= "
                         "K/(1-K) |z0|, K = (hL)^4 L t_c e^{hL}/120, plus event timing; positions: times the run time), plus 10 x "
                         "the round-off of a double run of that scheme, at least 4 ulp of the largest value";
    const double miss = largest_difference(q.value, flatten_rows(path, first));
    if (!(miss <= q.tolerance_abs))
      throw std::logic_error("golden collisions: veridem's rk4_events " + std::string(name) + " of " + c.id + " misses its bound: " +
                             std::to_string(miss) + " > " + std::to_string(q.tolerance_abs));
    c.expected.push_back(q);
  }
}

template <class M> Case make_event_case(const Spec& spec) {
  // The inputs of the velocity-Verlet case of the same spec, bit for bit.
  const LinearCase l = linear_case(spec);
  const double k = l.k, gamma = l.gamma, gamma_b = l.gamma_b, dt = l.dt;
  const System<double>& start = l.start;

  const EventRun run = run_events<M>(start, make_params<M>(k, gamma, gamma_b), dt);
  const Trajectory<float128> wide = simulate<M>(widen<float128>(start), make_params<M>(float128(k), float128(gamma), float128(gamma_b)),
                                                float128(dt), run.path.size() - 1, Scheme::rk4_events);
  const reference::CollisionSetup setup = exact_setup(start, k, gamma, gamma_b, l.force_end);
  // Solved once, for the scalars and the trajectory (the dissipated works are not used).
  const reference::TwoBodyCollision solution(setup);
  const reference::CollisionResult x = solution.result(reference::TwoBodyCollision::Work::skip);
  const double run_time = double(run.path.size() - 1) * dt;
  const Bounds bounds = event_bounds(start, setup, x, dt, run_time, l.force_end);

  Case c;
  c.id = event_id(spec);
  describe_linear_case(c, spec, l, run.path.size() - 1, "; for event-accurate schemes: the exact solution with a fourth-order bound",
                       "exact-trajectory", {"event-accurate"}, "[integrator]\nscheme = \"rk4_events\"\n\n");

  auto exact_quantity = [&](const char* name, const bin50& value, double rel, const char* units, const char* convention) {
    Expected q;
    q.name = name, q.shape = {}, q.value = {value}, q.precision = "bin50", q.units = units;
    q.convention = convention;
    q.oracle = "exact two-body solution of the stored inputs, 50 digits (reference/two_body_collision.hpp)";
    q.scheme = "event-accurate";
    q.tolerance_rel = rel;
    q.tolerance_reason = "the a-priori bound of RK4 split at located contact events at this dt (golden/event_collisions.cpp), "
                         "plus the round-off floor";
    return q;
  };
  // A scalar whose bound exceeds a half (strong damping with an overlap end
  // at the coarse dt: e ~ 0.006, the bound divides by it) would test nothing
  // and is left out; the trajectory is judged all the same.
  const Measured& m = run.measured;
  const double e_err = std::abs(m.e / double(x.e) - 1), t_c_err = std::abs(m.t_c / double(x.t_c) - 1);
  const double peak_err = std::abs(m.max_overlap / double(x.max_overlap) - 1);
  const struct {
    const char* name;
    const bin50& value;
    double bound, error;
    const char *units, *convention;
  } scalars[] = {
      {"e", x.e, bounds.e, e_err, "1", "-u(t_end)/u(t_start), u = d delta/dt at the contact start and end the scheme locates"},
      {"t_c", x.t_c, bounds.t_c, t_c_err, "s", "t_end - t_start, the contact start and end the scheme locates"},
      {"max_overlap", x.max_overlap, bounds.max_overlap, peak_err, "m",
       "the largest overlap of the trajectory, between steps from the interpolant of the scheme's order"}};
  for (const auto& q : scalars) {
    if (!(q.bound < 0.5)) continue;
    if (!(q.error <= q.bound))  // also when the error is NaN
      throw std::logic_error("golden collisions: veridem's rk4_events run of " + c.id + " misses its bound: " + q.name + " " +
                             std::to_string(q.error) + " (bound " + std::to_string(q.bound) + ")");
    c.expected.push_back(exact_quantity(q.name, q.value, q.bound, q.units, q.convention));
  }
  add_exact_trajectory(c, exact_trajectory(start, setup, solution, dt, run.path.size()), run.path, wide, bounds);
  return c;
}

}  // namespace

std::vector<std::string> event_collision_ids() {
  std::vector<std::string> ids;
  for (const Spec& s : specs()) ids.push_back(event_id(s));
  return ids;
}

std::vector<Case> event_collision_cases(const Selection& selection) {
  std::vector<Case> cases;
  for (const Spec& s : specs())
    if (selection.wants(event_id(s)))
      cases.push_back(with_linear_model(s, [&]<class M>() { return make_event_case<M>(s); }));
  return cases;
}

}  // namespace veridem::golden
