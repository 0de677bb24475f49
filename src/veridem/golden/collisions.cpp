// Golden family "collisions": head-on collisions of two free spheres over
// radius pairs x damping x contact end x time step (linear spring), and
// undamped Hertzian collisions over radius pairs x time step.
//
// Per case the expected values are
//   e, t_c, max_overlap   the exact two-body solution (reference/two_body_collision.hpp,
//                         50 digits) of exactly the stored inputs, with the a-priori
//                         first-order bound at this dt as tolerance (docs/verification.md,
//                         "Contacts, collisions, time step"): any consistent scheme passes;
//   position, velocity    veridem's velocity-Verlet trajectory in double at every step,
//                         with a round-off tolerance: a code with the same scheme matches it.
// Before writing, the generator checks that veridem's own trajectory meets
// the dt bound, so a bound that did not hold would stop the generator.
// The Hertzian cases (hertz_spring) have the same quantities, with the
// closed form of reference/hertz_collision.hpp as oracle (make_hertz_case).
// The cases for event-accurate schemes are in event_collisions.cpp.
#include "reference/hertz_collision.hpp"
#include "reference/two_body_collision.hpp"
#include "veridem/contact/model_parameters.hpp"
#include "veridem/contact/pair_timescales.hpp"
#include "veridem/golden/collision_specs.hpp"
#include "veridem/golden/families.hpp"
#include "veridem/golden/scene_text.hpp"
#include "veridem/golden/widen.hpp"
#include "veridem/integrate/velocity_verlet.hpp"
#include "veridem/protocol/compiled_models.hpp"

#include <cmath>
#include <stdexcept>

namespace veridem::golden {
namespace {

using namespace collision;

// position and velocity at every step, veridem's double run, with the
// round-off tolerance measured against the same scheme in float128.
void add_trajectory(Case& c, const Trajectory<double>& path, const Trajectory<float128>& wide) {
  for (const auto& [name, first, units] : {std::tuple{"position", 0, "m"}, std::tuple{"velocity", 2, "m/s"}}) {
    Expected q;
    q.name = name, q.shape = {path.size(), 2, 3}, q.value = flatten_rows(path, first), q.units = units;
    q.convention = std::string("row k is the state after k steps (row 0: the input); particle 0, 1; x, y, z") +
                   (first == 0 ? ", positions inside [0, L)" : "");
    q.oracle = "veridem, velocity Verlet (kick-drift-kick), forces from the half-step velocity, in double";
    q.scheme = "velocity-verlet-halfstep";
    const double roundoff = largest_difference(q.value, flatten_rows(wide, first));
    double scale = 0;
    for (const bin50& v : q.value) scale = std::max(scale, std::abs(double(v)));
    q.tolerance_abs = std::max(10 * roundoff, 4 * eps<double>() * scale);
    q.tolerance_reason = "10 x the round-off of this double trajectory (its largest deviation from the same scheme in float128 from the same inputs), at least 4 ulp of the largest value";
    c.expected.push_back(q);
  }
}

template <class M> Case make_case(const Spec& spec) {
  const LinearCase l = linear_case(spec);
  const bool force_end = l.force_end;
  const double k = l.k, gamma = l.gamma, gamma_b = l.gamma_b, m_red = l.m_red, m_light = l.m_light, dt = l.dt;
  const System<double>& start = l.start;

  const auto params = make_params<M>(k, gamma, gamma_b);
  const Trajectory<double> path = simulate<M>(start, params, dt, 0);
  const Trajectory<float128> wide = simulate<M>(widen<float128>(start), make_params<M>(float128(k), float128(gamma), float128(gamma_b)),
                                                float128(dt), path.size() - 1);
  const reference::CollisionResult x = exact(start, k, gamma, gamma_b, force_end);
  const Measured own = measure(path, start, dt, k, gamma, force_end);

  Case c;
  c.id = id_of(spec);
  describe_linear_case(c, spec, l, path.size() - 1, "", "trajectory", {}, "");

  // The a-priori bound (docs/verification.md): dashpot jumps, background lag,
  // Verlet phase error, round-off floor.
  const double omega0_dt = std::sqrt(k / m_red) * dt;
  const double contact_steps = double(x.t_c) / dt;
  const double floor = round_off_floor(contact_steps, start.particles.radius[0] + start.particles.radius[1], double(x.max_overlap));
  const double first_order = gamma * dt / m_red * (1 + 1 / double(x.e)) + gamma_b * dt / m_light;
  auto exact_quantity = [&](const char* name, const bin50& value, double rel, const char* units, const std::string& reason) {
    Expected q;
    q.name = name, q.shape = {}, q.value = {value}, q.precision = "bin50", q.units = units;
    q.convention = "measured from the trajectory by the crossing rule of docs/golden-format.md";
    q.oracle = "exact two-body solution of the stored inputs, 50 digits (reference/two_body_collision.hpp)";
    q.tolerance_rel = rel, q.tolerance_reason = reason;
    return q;
  };
  const double e_tol = first_order + omega0_dt * omega0_dt + floor;
  // A trajectory error of relative size err in the overlap moves its zero by
  // err delta_max / u_end: slow where the pair leaves slowly (small e).
  const double sensitivity = double(x.max_overlap) / (double(x.e) * std::stod(v0_text) * double(x.t_c));
  const double t_c_tol = 2 * dt / double(x.t_c) + (first_order + omega0_dt * omega0_dt) * sensitivity + floor;
  const double peak_tol = first_order + omega0_dt * omega0_dt + floor;
  // Where the bound exceeds a half (strong damping at a coarse dt), these
  // would test nothing: only the trajectory is judged.
  const bool judged = std::max({e_tol, t_c_tol, peak_tol}) < 0.5;
  if (judged) {
  c.expected.push_back(exact_quantity("e", x.e, e_tol, "1",
                                      "first-order bound at this dt: gamma dt/m_red (1 + 1/e) + gamma_b dt/m_light + (omega0 dt)^2 + round-off floor"));
  c.expected.push_back(exact_quantity("t_c", x.t_c, t_c_tol, "s",
                                      "crossings interpolated across a kink (2 dt/t_c), plus the overlap error moving the end crossing by err delta_max/(e v0 t_c), + round-off floor"));
  c.expected.push_back(exact_quantity("max_overlap", x.max_overlap, peak_tol, "m",
                                      "sampled peak within (omega0 dt)^2/8 of the simulated one, which is within the phase and first-order damping errors"));
  }
  const Measured* m = &own;
  if (judged && (std::abs(m->e / double(x.e) - 1) > e_tol || std::abs(m->t_c / double(x.t_c) - 1) > t_c_tol ||
      std::abs(m->max_overlap / double(x.max_overlap) - 1) > peak_tol))
    throw std::logic_error("golden collisions: veridem's own trajectory of " + c.id + " misses its dt bound: e " +
                           std::to_string(m->e / double(x.e) - 1) + " (bound " + std::to_string(e_tol) + "), t_c " +
                           std::to_string(m->t_c / double(x.t_c) - 1) + " (" + std::to_string(t_c_tol) + "), max_overlap " +
                           std::to_string(m->max_overlap / double(x.max_overlap) - 1) + " (" + std::to_string(peak_tol) + ")");

  add_trajectory(c, path, wide);
  return c;
}

// ---------------------------------------------------------------- Hertzian spring

// E* = 7.5e8 Pa (a stiff polymer: E = 2 (1 - nu^2) E* = 1.4 GPa at nu = 0.3):
// overlaps of about 0.4 % of the diameter at 1 m/s, and LAMMPS's Hertz
// constant k_N = 4 E*/3 (docs/lammps.md) is exactly 1e9 Pa.
const std::string hertz_modulus_text = "7.5e8";

struct HertzSpec {
  std::string r1, r2;  // [m]
  int divisor;         // dt = t_c / divisor, t_c the Hertz contact time of the pair
};

std::string id_of(const HertzSpec& s) {
  return "collision-hertz-" + millimetres(s.r1) + "+" + millimetres(s.r2) + "mm-gamma0-gammab0-overlap-dt" +
         std::to_string(s.divisor);
}

std::vector<HertzSpec> hertz_specs() {
  std::vector<HertzSpec> all;
  for (int divisor : {50, 200})
    for (const auto& [r1, r2] : {std::pair{"0.5e-3", "0.5e-3"}, std::pair{"0.5e-3", "1.5e-3"}}) all.push_back({r1, r2, divisor});
  return all;
}

// The parameters of a Hertz model: its one parameter is E* (hertz_spring.hpp).
template <class M, class T> typename M::template Params<T> hertz_params(const T& effective_modulus) {
  return model_parameters<M, T>([&](std::string_view effect, std::string_view parameter) -> T {
    if (effect == HertzSpring::name && parameter == "effective_modulus") return effective_modulus;
    throw std::logic_error("golden collisions: a Hertz case sets no '" + std::string(effect) + "." + std::string(parameter) + "'");
  });
}

// An undamped head-on Hertzian collision.  Expected values: e = 1 exactly,
// t_c = 2.9432 delta_max/v0 and delta_max = (15 m_red v0^2/(16 E* sqrt(R*)))^(2/5),
// the closed forms of reference/hertz_collision.hpp for exactly the stored
// inputs; the trajectory as for the linear cases.
template <class M> Case make_hertz_case(const HertzSpec& spec) {
  const double E = std::stod(hertz_modulus_text), rho = std::stod(density_text), v0 = std::stod(v0_text);
  const double r1 = std::stod(spec.r1), r2 = std::stod(spec.r2);
  const double m1 = sphere_volume(r1) * rho, m2 = sphere_volume(r2) * rho;
  // dt from the contact time of the nominal pair (masses (4/3) pi r^3 rho,
  // approach speed v0), as a linear case's from its half period.
  const double nominal_t_c = reference::hertz_collision(E, r1, r2, m1, m2, v0).t_c;
  const double dt = nominal_t_c / spec.divisor;
  const System<double> start = initial_state({spec.r1, spec.r2, "0", "0", "overlap", spec.divisor, false}, nominal_t_c, dt);

  const Trajectory<double> path = simulate<M>(start, hertz_params<M>(E), dt, 0);
  const Trajectory<float128> wide = simulate<M>(widen<float128>(start), hertz_params<M>(float128(E)), float128(dt), path.size() - 1);
  // The oracle's inputs are the stored doubles: masses, radii, and the
  // approach speed along the line of centres.
  using R = reference::Real;
  const auto [distance, u1, u2] = line_of_centres(start);
  const auto& p = start.particles;
  const reference::HertzCollision<R> x =
      reference::hertz_collision(R(E), R(p.radius[0]), R(p.radius[1]), R(p.mass[0]), R(p.mass[1]), R(u1 - u2));
  const Measured own = measure(path, start, dt, 0, 0, false);

  Case c;
  c.id = id_of(spec);
  c.kind = "collision";
  c.comment = "head-on collision of spheres of radius " + millimetres(spec.r1) + " and " + millimetres(spec.r2) +
              " mm at 1 m/s with the Hertzian spring (hertz_spring, E* = " + hertz_modulus_text +
              " Pa), undamped, contact end overlap, dt = t_c/" + std::to_string(spec.divisor) +
              " (t_c the Hertz contact time 2.9432 delta_max/v0)";
  c.flags = {"collision", "hertz", spec.r1 == spec.r2 ? "equal-masses" : "unequal-masses", "overlap-end",
             spec.divisor == 50 ? "coarse-dt" : "fine-dt", "trajectory", "undamped"};
  c.state = start;
  c.parameters = {{"effective_modulus", E, hertz_modulus_text, "Pa"}, {"density", rho, density_text, "kg/m^3"},
                  {"approach_speed", v0, v0_text, "m/s"}, {"dt", dt, to_decimal(dt), "s"},
                  {"steps", double(path.size() - 1), std::to_string(path.size() - 1), "1"}};
  c.text_parameters = {{"contact_end", "overlap"}};
  c.scene = "# golden case " + c.id + ": " + c.comment + "\nprecision = \"double\"\n\n" + toml_particles(start, density_text) + "\n" +
            toml_hertz_model(hertz_modulus_text, "overlap", dt) + "\n[[stages]]\ntype = \"run\"\nduration = " +
            to_decimal((double(path.size() - 1) - 0.5) * dt) + "\n\n[output]\nsample_every = 1\n";

  // The a-priori bounds at this dt (docs/verification.md, "Contacts,
  // collisions, time step"; tests/physics/test_hertz.cpp).  With s = v0 dt/delta_max
  // and K/m_red = (5/4) v0^2/delta_max^(5/2) (the definition of delta_max):
  // - Verlet's phase error at the stiffest point.  omega^2 = (df/d delta)/m_red
  //   grows from 0 at contact to omega_max^2 = 2 E* sqrt(R* delta_max)/m_red at
  //   delta_max; an oscillator of angular frequency omega runs at
  //   (2/dt) asin(omega dt/2) under velocity Verlet, relative error
  //   (omega dt)^2/24 + O((omega dt)^4), the largest at omega_max.  It bounds
  //   t_c, and e as in test_hertz.cpp (Verlet's shadow energy equals the true
  //   one out of contact, so e's is in fact far smaller);
  // - the crossings.  Within the step that brackets a crossing the overlap is
  //   below v0 dt, so the force below K (v0 dt)^(3/2): a full-step velocity
  //   changes across that step by at most half a kick, (5/8) s^(5/2) v0, which
  //   bounds the interpolated u of each crossing (e: twice that), and the
  //   overlap's curvature moves the linearly interpolated crossing time by at
  //   most |delta''| dt^2/(8 v0) = (5/32) s^(5/2) dt (t_c: twice that);
  // - the sampled peak: delta'' = -(2/3) omega_max^2 delta_max at the peak, so the
  //   nearest sample (within dt/2) lies at most (omega_max dt)^2/12 below the
  //   simulated peak, which Verlet's shadow energy H + dt^2 (p^2 V''/(12 m^2) -
  //   V'^2/(24 m)) (= H at contact, V' = f, p = 0 at the peak) puts
  //   (omega_max dt)^2/36 above delta_max;
  // - the round-off floor of the linear cases.
  const double r_star = reduced_radius(p.radius[0], p.radius[1]);
  const double m_red = reduced_mass(double(p.mass[0]), double(p.mass[1]));
  const double delta_max = double(x.max_overlap), t_c = double(x.t_c);
  const double omega_dt = std::sqrt(2 * E * std::sqrt(r_star * delta_max) / m_red) * dt;
  const double phase = 2 / omega_dt * std::asin(omega_dt / 2) - 1;
  const double s = double(u1 - u2) * dt / delta_max, s52 = std::pow(s, 2.5);
  const double floor = round_off_floor(t_c / dt, p.radius[0] + p.radius[1], delta_max);
  const double e_tol = phase + 5 * s52 / 4 + floor;
  const double t_c_tol = phase + 5 * s52 / 16 * dt / t_c + floor;
  const double peak_tol = omega_dt * omega_dt / 12 + omega_dt * omega_dt / 36 + floor;
  auto closed_form = [&](const char* name, const bin50& value, double rel, const char* units, const std::string& reason) {
    Expected q;
    q.name = name, q.shape = {}, q.value = {value}, q.precision = "bin50", q.units = units;
    q.convention = "measured from the trajectory by the crossing rule of docs/golden-format.md";
    q.oracle = "closed form of the undamped Hertzian collision of the stored inputs, 50 digits (reference/hertz_collision.hpp)";
    q.tolerance_rel = rel, q.tolerance_reason = reason;
    return q;
  };
  c.expected.push_back(closed_form("e", bin50(1), e_tol, "1",
                                   "Verlet phase error at the largest stiffness (2/(w dt)) asin(w dt/2) - 1, w = omega_max, + the "
                                   "velocity change across each crossing's step, 2 x (5/8) (v0 dt/delta_max)^(5/2), + round-off floor"));
  c.expected.push_back(closed_form("t_c", x.t_c, t_c_tol, "s",
                                   "Verlet phase error at the largest stiffness (2/(w dt)) asin(w dt/2) - 1, w = omega_max, + the "
                                   "crossing interpolation 2 x (5/32) (v0 dt/delta_max)^(5/2) dt/t_c, + round-off floor"));
  c.expected.push_back(closed_form("max_overlap", x.max_overlap, peak_tol, "m",
                                   "sampled peak within (omega_max dt)^2/12 below the simulated one, which Verlet's shadow energy puts "
                                   "(omega_max dt)^2/36 above delta_max, + round-off floor"));
  const double e_err = std::abs(own.e - 1), t_c_err = std::abs(own.t_c / t_c - 1), peak_err = std::abs(own.max_overlap / delta_max - 1);
  // Measured (2026-12-16), the same for both pairs (the collision is
  // self-similar in v0 dt/delta_max): at dt = t_c/50 e 5.5e-7 (bound 1.3e-3),
  // t_c 1.99e-4 (2.76e-4), max_overlap 7.3e-5 (7.2e-4); at t_c/200 e 3.1e-8
  // (5.0e-5), t_c 1.26e-5 (1.70e-5), max_overlap 4.3e-6 (4.5e-5).
  if (e_err > e_tol || t_c_err > t_c_tol || peak_err > peak_tol)
    throw std::logic_error("golden collisions: veridem's own trajectory of " + c.id + " misses its dt bound: e " +
                           std::to_string(e_err) + " (bound " + std::to_string(e_tol) + "), t_c " + std::to_string(t_c_err) +
                           " (" + std::to_string(t_c_tol) + "), max_overlap " + std::to_string(peak_err) + " (" +
                           std::to_string(peak_tol) + ")");
  add_trajectory(c, path, wide);
  return c;
}

}  // namespace

std::vector<std::string> collision_ids() {
  std::vector<std::string> ids;
  for (const Spec& s : specs()) ids.push_back(id_of(s));
  for (const HertzSpec& s : hertz_specs()) ids.push_back(id_of(s));
  for (const std::string& id : event_collision_ids()) ids.push_back(id);
  return ids;
}

std::vector<Case> collision_cases(const Selection& selection) {
  std::vector<Case> cases;
  for (const Spec& s : specs())
    if (selection.wants(id_of(s))) cases.push_back(with_linear_model(s, [&]<class M>() { return make_case<M>(s); }));
  for (const HertzSpec& s : hertz_specs())
    if (selection.wants(id_of(s))) cases.push_back(make_hertz_case<HertzModel>(s));
  for (Case& c : event_collision_cases(selection)) cases.push_back(std::move(c));
  return cases;
}

}  // namespace veridem::golden
