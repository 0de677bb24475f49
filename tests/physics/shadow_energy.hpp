// The modified ("shadow") energy of velocity Verlet for the linear spring,
// and the jumps it makes when a contact starts or ends inside a step: the
// error model that test_energy.cpp checks.  The model M is the spring alone
// or the spring with background dissipation (where test_energy.cpp explains
// what the drag adds).
#pragma once

#include "physics/physics_support.hpp"

#include <algorithm>
#include <utility>
#include <vector>

namespace veridem::physics {

// Walks two lists of (pair, state) entries sorted by pair, the contacts at
// one whole step and at the next, and calls ended(entry) for each pair in
// the first only and started(entry) for each pair in the second only, in
// the order of the pairs.
template <class Entry, class Ended, class Started>
void for_each_contact_change(const std::vector<Entry>& before, const std::vector<Entry>& after, Ended&& ended,
                             Started&& started) {
  auto a = before.begin(), b = after.begin();
  while (a != before.end() || b != after.end()) {
    if (b == after.end() || (a != before.end() && a->first < b->first)) {
      ended(*a++);
    } else if (a == before.end() || b->first < a->first) {
      started(*b++);
    } else {
      ++a, ++b;
    }
  }
}

// Velocity Verlet's modified energy (backward error analysis of the
// kick-drift-kick splitting):
//     H~ = H + h^2 H2 + O(h^4),  H2 = (1/12) v^T (d2U) v - (1/24) sum_p |F_p|^2 / m_p,
// so S_n = E_n + h^2 H2(x_n, v_n) is conserved to O(h^4) where the force is
// smooth.  (Check of the coefficients: for a harmonic oscillator the step
// map conserves E_mod = p^2/2m + (k x^2/2)(1 - omega^2 h^2/4) exactly, and
// H + h^2 H2 = E_mod + (omega^2 h^2 / 6) H, a function of invariants; the
// test measures order 4.00 on persistent networks.)  For the spring U_c =
// k (R - |l|)^2 / 2 the Hessian in l is k n n^T - (f/|l|)(I - n n^T), so
// v^T d2U v = sum_c Q_c, Q_c = k (n.w)^2 - (f/|l|)(|w|^2 - (n.w)^2), w = v_j - v_i.
// A contact that starts or ends inside a step (a kink of the force) makes S
// jump by an amount that depends on where in the step it happens.  For a 1D
// spring, from the step map and E_mod: with delta_n and delta_{n+1} the
// overlaps before and after the crossing (one of them <= 0),
//     start:  J = +(k/2) delta_n delta_{n+1} + (h^2/12) Q_c(n+1)
//     end:    J = -(k/2) delta_n delta_{n+1} - (h^2/12) Q_c(n)
// (e.g. the start: no force at x_n, so x_{n+1} = x_n + h v_n and E_mod
// changes by -(h/2) k x_{n+1} v_n + k x_{n+1}^2 / 2 = (k/2) x_n x_{n+1}); the
// Q_c term is the contact's part of H2, present on one side only.  Both are
// O(h^2): |delta_n|, |delta_{n+1}| <= h |delta'|, so the first term is at
// most k h^2 delta'^2 / 8.  In 3D the other forces acting during the
// crossing step add O(h^3).  With background dissipation F_p in H2 is the
// whole force, drag included: that changes H2 by a smooth O(gamma_b) part,
// which test_energy.cpp's test 5 counts with the drag's own O(h^2).
template <class M, class T> class ShadowEnergy {
 public:
  explicit ShadowEnergy(const Simulation<M, T>& sim) : sim_(sim), h2_(double(sim.dt()) * double(sim.dt())) {
    pairs_ = pair_states(sim.system());
    previous_ = sim.system();
    start_ = value(sim.system());
  }
  // Call after each step: h^2 (H2_n - H2_0) - sum of jumps so far [J], the
  // correction that turns E_n - E_0 into S_n - S_0 - sum of jumps.
  double correction_after_step() {
    const System<T>& s = sim_.system();
    auto now = pair_states(s);
    const double k = double(stiffness<T>());
    for_each_contact_change(
        pairs_, now,
        [&](const auto& ended) {
          jumps_ += -k / 2 * ended.second.overlap * overlap(s, ended.first) - h2_ / 12 * ended.second.hessian;
        },
        [&](const auto& started) {
          jumps_ += k / 2 * overlap(previous_, started.first) * started.second.overlap + h2_ / 12 * started.second.hessian;
        });
    pairs_ = std::move(now);
    previous_.particles.position = s.particles.position;  // radii never change
    previous_.box = s.box;
    return h2_ * (value(s) - start_) - jumps_;
  }

 private:
  using Pair = std::pair<std::size_t, std::size_t>;
  struct State {
    double overlap, hessian;
  };
  using PairList = std::vector<std::pair<Pair, State>>;
  PairList pair_states(const System<T>& s) {
    PairList out;
    hessian_ = 0;
    for_each_contact<M>(s, sim_.cells(), sim_.params(), [&](std::size_t i, std::size_t j, const Vec3<T>&,
                                                                const PairGeometry<T>& g, const T& f) {
      const Vec3<T> w = s.particles.velocity[j] - s.particles.velocity[i];
      const double nw = double(g.normal.dot(w));
      const double q = double(stiffness<T>()) * nw * nw - double(f / g.distance) * (double(w.squaredNorm()) - nw * nw);
      out.push_back({{i, j}, {double(g.overlap), q}});
      hessian_ += q;
    });
    std::sort(out.begin(), out.end(), [](const auto& x, const auto& y) { return x.first < y.first; });
    return out;
  }
  static double overlap(const System<T>& s, const Pair& p) {
    using std::sqrt;
    const Vec3<T> l = minimum_image(s.particles.position[p.first], s.particles.position[p.second], s.box.edges());
    return double(s.particles.radius[p.first] + s.particles.radius[p.second] - sqrt(l.squaredNorm()));
  }
  // H2 of the current state (pair_states must have run on it: hessian_).
  double value(const System<T>& s) const {
    double forces = 0;
    for (std::size_t i = 0; i < s.particles.size(); ++i)
      forces += double(sim_.forces()[i].squaredNorm() / s.particles.mass[i]);
    return hessian_ / 12 - forces / 24;
  }

  const Simulation<M, T>& sim_;
  double h2_, hessian_ = 0, start_ = 0, jumps_ = 0;
  PairList pairs_;
  System<T> previous_;
};

}  // namespace veridem::physics
