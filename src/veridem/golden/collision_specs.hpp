// The linear collision cases' inputs and the helpers both collision
// generators share (golden/collisions.cpp: velocity Verlet and Hertz;
// golden/event_collisions.cpp: event-accurate schemes).
#pragma once

#include "reference/two_body_collision.hpp"
#include "veridem/contact/law_registry.hpp"
#include "veridem/golden/golden_case.hpp"
#include "veridem/integrate/velocity_verlet.hpp"
#include "veridem/protocol/compiled_models.hpp"

#include <array>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace veridem::golden::collision {

struct Spec {
  std::string r1, r2;       // [m]
  std::string gamma, gamma_b;  // [kg/s]
  std::string end;          // "overlap" or "force"
  int divisor;              // dt = t_c / divisor
  bool oblique;             // line of centres along (1, 2, 2)/3 instead of x
};

inline const std::string k_text = "1e8", density_text = "2000", v0_text = "1";

std::string millimetres(const std::string& r);
std::string id_of(const Spec& s);
std::vector<Spec> specs();

// The round-off floor of a collision's relative quantities (e, t_c,
// max_overlap), F = sqrt(N) eps x / delta_max (docs/verification.md, the
// restitution row): N force evaluations through the contact each round the
// overlap, computed from positions of size x = 2 (r1 + r2) (the middle of the
// box, collision_specs.cpp), as a random walk, relative to the peak overlap.
inline double round_off_floor(double force_evaluations, double radius_sum, double max_overlap) {
  return std::sqrt(force_evaluations) * eps<double>() * 2 * radius_sum / max_overlap;
}

// The starting state (collision_specs.cpp says where the spheres start).
System<double> initial_state(const Spec& s, double undamped_t_c, double dt);

// The numbers of a linear case, from its spec: the parameters as read, the
// masses, dt = t_c/divisor (the undamped half period for an overdamped pair)
// and the starting state.
struct LinearCase {
  bool force_end;
  double k, gamma, gamma_b, rho, m1, m2, m_red, m_light, half_period, dt;
  System<double> start;
};
LinearCase linear_case(const Spec& spec);

// The model a linear spec selects (the spring, and the dashpot and
// background it names), for with_model.
ModelChoice linear_model(const Spec& spec);

// Calls f.template operator()<M>() with the model of a linear spec.  specs()
// name five of the registry's models (the spring alone, or with the dashpot
// at either contact end, with or without the background), so only those are
// compiled here (docs/building.md); another throws std::logic_error.
template <class F> decltype(auto) with_linear_model(const Spec& spec, F&& f) {
  return with_model_among<SpringModel, SpringDashpotModel, SpringDashpotForceEndModel, PaperModel, PaperForceEndModel>(
      linear_model(spec).index, std::forward<F>(f));
}

// What every linear case states about itself: comment (+ comment_suffix),
// flags (trajectory_flag after the dt's; extra_flags last), state,
// parameters, contact end, and the scene that reproduces it (scene_extra
// before its stage).
void describe_linear_case(Case& c, const Spec& spec, const LinearCase& l, std::size_t steps, const std::string& comment_suffix,
                          const std::string& trajectory_flag, const std::vector<std::string>& extra_flags,
                          const std::string& scene_extra);

struct Measured {
  double e, t_c, max_overlap;
};

// e, t_c and max_overlap from a trajectory, by the rule of
// docs/golden-format.md (crossings interpolated linearly).
Measured measure(const std::vector<std::array<Vec3<double>, 4>>& t, const System<double>& s, double dt, double k, double gamma,
                 bool force_end);

// The centres' distance and the velocities along the line of centres of the
// stored double inputs, in 50 digits.
struct LineOfCentres {
  reference::Real distance, u1, u2;
};
LineOfCentres line_of_centres(const System<double>& s);

// The exact two-body problem of exactly the stored double inputs (masses,
// rates, positions as the candidate reads them), and its solution.
reference::CollisionSetup exact_setup(const System<double>& s, double k, double gamma, double gamma_b, bool force_end);
reference::CollisionResult exact(const System<double>& s, double k, double gamma, double gamma_b, bool force_end);

// The state after every step: x1, x2, v1, v2 (3 components each).
template <class T> using Trajectory = std::vector<std::array<Vec3<T>, 4>>;

template <class T> std::array<Vec3<T>, 4> row(const System<T>& s) {
  return {s.particles.position[0], s.particles.position[1], s.particles.velocity[0], s.particles.velocity[1]};
}

// Runs `steps` steps, or (steps = 0) until the spheres have separated after
// their contact, plus two steps.
template <class M, class T>
Trajectory<T> simulate(const System<T>& start, const typename M::template Params<T>& params, const T& dt, std::size_t steps,
                       Scheme scheme = Scheme::velocity_verlet) {
  Simulation<M, T> sim(start, params, dt, scheme);
  Trajectory<T> t{row(sim.system())};
  auto overlap = [&]() {
    const auto& p = sim.system().particles;
    return p.radius[0] + p.radius[1] - minimum_image(p.position[0], p.position[1], sim.system().box.edges()).norm();
  };
  bool touched = false;
  std::size_t extra = 0;
  for (std::size_t step = 1; steps ? step <= steps : extra < 2; ++step) {
    if (step > 1000000) throw std::runtime_error("golden collisions: the spheres did not separate");
    sim.step();
    t.push_back(row(sim.system()));
    if (overlap() > 0) touched = true;
    else if (touched) ++extra;
  }
  return t;
}


// Rows of particles 0 and 1 from column group `first` (0 positions, 2 velocities), flattened.
template <class T> std::vector<bin50> flatten_rows(const Trajectory<T>& t, int first) {
  std::vector<bin50> v;
  for (const auto& r : t)
    for (int p = first; p < first + 2; ++p)
      for (int c = 0; c < 3; ++c) v.push_back(bin50(r[p][c]));
  return v;
}


}  // namespace veridem::golden::collision
