// The event scheme (Scheme::rk4_events): classical fourth-order Runge-Kutta
// on (x, v) with the step split wherever a pair's contact starts or ends, so
// that no step integrates across the jump of the dashpot force or the kink
// of the spring (docs/accuracy-cost.md).
//
// Within a substep the set of touching pairs is frozen (integrate/
// contact_set.hpp): their forces are the law's force before its end rule,
// smooth in (x, v), so RK4 keeps its order,
//   k1 = F(y0), k2 = F(y0 + h/2 k1), k3 = F(y0 + h/2 k2), k4 = F(y0 + h k3),
//   y1 = y0 + h/6 (k1 + 2 k2 + 2 k3 + k4),   y = (x, v), F = (v, f/m).
// After a trial substep to the end of the step, every pair whose switching
// function (integrate/contact_events.hpp) disagrees with its status at the
// end is located on the Hermite interpolant of the substep; the substep is
// redone to the earliest event, that pair's status switches there, and the
// step continues from it.  Cost: four force evaluations per step without an
// event (the last one is the next step's k1), eight more per event.
//
// A deforming box is not part of the Runge-Kutta state: after each substep
// the box strains and the positions scale affinely (as in velocity Verlet),
// a splitting that is first order in the strain rate times dt.
#pragma once

#include "veridem/contact/forces.hpp"
#include "veridem/integrate/contact_events.hpp"
#include "veridem/integrate/contact_set.hpp"

#include <stdexcept>
#include <string>
#include <vector>

namespace veridem {

template <class T> struct ContactEvent {
  T time;
  std::size_t i, j;
  bool begins;     // the contact starts (else it ends)
  T overlap;       // delta of the pair at the event [m] (0 up to the location error; > 0 where a force end ends)
  T overlap_rate;  // d delta / dt [m/s]
};

template <class Model, class T> class EventRk4 {
 public:
  using Law = typename Model::contact_law;
  using Params = typename Model::template Params<T>;

  // Takes the contacts of s by the law's rule and computes their forces;
  // returns the deepest overlap (for the overlap alarm).
  T start(const System<T>& s, const CellList<T>& cells, const Params& p, std::vector<Vec3<T>>& force) {
    set_.clear();
    for_each_contact<Model>(s, cells, p, [&](std::size_t i, std::size_t j, const Vec3<T>&, const PairGeometry<T>& g,
                                             const T&) {
      if (switching_value<Law>(g, p.contact) > 0) set_.toggle({i, j});
    });
    stage_ = s;
    return forces(s.particles.position, s.particles.velocity, s, p, force);
  }

  // One step of length dt from s, whose forces are `force` (by start() or
  // the previous step); advance_box(tau) strains the box by a substep of tau
  // and wraps the positions.  Returns the deepest overlap at the end.
  template <class AdvanceBox>
  T step(System<T>& s, CellList<T>& cells, const Params& p, std::vector<Vec3<T>>& force, const T& dt,
         AdvanceBox&& advance_box) {
    events_.clear();
    substeps_ = 0;
    T done = 0, deepest = 0;
    const std::size_t limit = 64 + 4 * (set_.size() + s.particles.size());
    while (done < dt) {
      if (++substeps_ > limit)
        throw std::runtime_error("rk4_events: more than " + std::to_string(limit) + " substeps in one step");
      const T h = dt - done;
      advance(s, p, force, h);
      deepest = forces(x1_, v1_, s, p, force1_);
      const T theta = earliest_event(s, cells, p, force, h);
      if (theta == 1) {  // no event: the trial substep stands
        accept(s, force, force1_);
        advance_box(h);
        break;
      }
      const T tau = theta * h;
      if (tau > 0) advance(s, p, force, tau);  // else the stale statuses switch where they are
      else x1_ = s.particles.position, v1_ = s.particles.velocity;
      for (const auto& pair : toggles_) {
        const auto [i, j] = pair;
        const PairGeometry<T> g = moving_pair_geometry<Law>(x1_[i], x1_[j], v1_[i], v1_[j], s.particles.radius[i],
                                                            s.particles.radius[j], s.box.edges(), s.box.strain_rate);
        // The event reports d delta/dt also for a law that does not read it (g's is 0 then).
        const T rate = overlap_rate(g, minimum_image(x1_[i], x1_[j], s.box.edges()), v1_[i], v1_[j], s.box.strain_rate);
        set_.toggle(pair);
        events_.push_back({T(s.time + done + tau), i, j, set_.contains(pair), g.overlap, rate});
      }
      deepest = forces(x1_, v1_, s, p, force1_);
      accept(s, force, force1_);
      if (tau > 0) advance_box(tau);
      done += tau;
    }
    return deepest;
  }

  // The contact events of the last step, in time order.
  const std::vector<ContactEvent<T>>& events() const { return events_; }
  // Substeps of the last step (1 without an event).
  std::size_t substeps() const { return substeps_; }

 private:
  // Forces on every particle in state (x, v) (geometry of s) with the frozen set.
  T forces(const std::vector<Vec3<T>>& x, const std::vector<Vec3<T>>& v, const System<T>& s, const Params& p,
           std::vector<Vec3<T>>& force) const {
    const auto& r = s.particles.radius;
    force.assign(x.size(), Vec3<T>::Zero());
    T deepest = 0;
    for (const auto& [i, j] : set_) {
      PairGeometry<T> g = moving_pair_geometry<Law>(x[i], x[j], v[i], v[j], r[i], r[j], s.box.edges(), s.box.strain_rate);
      if (g.overlap > deepest) deepest = g.overlap;
      const Vec3<T> f = smooth_force(g, p) * g.normal;
      force[i] -= f;
      force[j] += f;
    }
    for (std::size_t i = 0; i < x.size(); ++i) Model::add_body_forces(force[i], v[i], p);
    return deepest;
  }

  // The law's force before its end rule, continued to delta < 0 (where a
  // pair is just before its located start or just after its end, within
  // the location error) by the spring's tangent at delta = 0: k delta for
  // the linear spring, so its force stays smooth across the event; 0 for
  // Hertz, which has no value there (delta^(3/2)).
  static T smooth_force(PairGeometry<T> g, const Params& p) {
    if (!(g.overlap < 0)) return Law::force_before_end(g, p.contact);
    const T delta = g.overlap;
    g.overlap = 0;
    return Law::force_before_end(g, p.contact) + Law::stiffness(g, p.contact) * delta;
  }

  // One RK4 substep of length h from s (forces `force`) into x1_, v1_ (not wrapped).
  void advance(const System<T>& s, const Params& p, const std::vector<Vec3<T>>& force, const T& h) {
    const auto& x = s.particles.position;
    const auto& v = s.particles.velocity;
    const auto& m = s.particles.mass;
    const std::size_t n = x.size();
    auto stage = [&](const T& c, const std::vector<Vec3<T>>& dx, const std::vector<Vec3<T>>& f_prev,
                     std::vector<Vec3<T>>& v_out, std::vector<Vec3<T>>& f_out) {
      xs_.resize(n);
      v_out.resize(n);
      for (std::size_t i = 0; i < n; ++i) {
        xs_[i] = x[i] + (c * h) * dx[i];
        v_out[i] = v[i] + (c * h) * f_prev[i] / m[i];
      }
      forces(xs_, v_out, s, p, f_out);
    };
    stage(T(1) / 2, v, force, v2_, f2_);
    stage(T(1) / 2, v2_, f2_, v3_, f3_);
    stage(T(1), v3_, f3_, v4_, f4_);
    x1_.resize(n);
    v1_.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      x1_[i] = x[i] + (h / 6) * (v[i] + 2 * v2_[i] + 2 * v3_[i] + v4_[i]);
      v1_[i] = v[i] + (h / 6) * (force[i] + 2 * f2_[i] + 2 * f3_[i] + f4_[i]) / m[i];
    }
  }

  void accept(System<T>& s, std::vector<Vec3<T>>& force, std::vector<Vec3<T>>& new_force) {
    s.particles.position.swap(x1_);
    s.particles.velocity.swap(v1_);
    force.swap(new_force);
  }

  // The earliest event of the trial substep (x0 = s, x1_) as a fraction of
  // h, 1 if none; the pairs that switch there go to toggles_.
  T earliest_event(const System<T>& s, CellList<T>& cells, const Params& p, const std::vector<Vec3<T>>& force,
                   const T& h) {
    const auto& x = s.particles.position;
    const auto& v = s.particles.velocity;
    const auto& m = s.particles.mass;
    const auto& r = s.particles.radius;
    const Vec3<T> L = s.box.edges();
    T earliest = 1;
    toggles_.clear();
    auto consider = [&](std::size_t i, std::size_t j, bool touching) {
      auto wrong = [&](const Vec3<T>& xi, const Vec3<T>& xj, const Vec3<T>& vi, const Vec3<T>& vj) {
        const T value = switching_value<Law>(moving_pair_geometry<Law>(xi, xj, vi, vj, r[i], r[j], L, s.box.strain_rate), p.contact);
        return touching ? value < 0 : value > 0;
      };
      if (!wrong(x1_[i], x1_[j], v1_[i], v1_[j])) return;
      const HermiteSegment<Vec3<T>, T> xi{x[i], x1_[i], h * v[i], h * v1_[i]}, xj{x[j], x1_[j], h * v[j], h * v1_[j]};
      const HermiteSegment<Vec3<T>, T> vi{v[i], v1_[i], h * force[i] / m[i], h * force1_[i] / m[i]};
      const HermiteSegment<Vec3<T>, T> vj{v[j], v1_[j], h * force[j] / m[j], h * force1_[j] / m[j]};
      const T theta = first_event<T>([&](const T& t) { return wrong(xi.at(t), xj.at(t), vi.at(t), vj.at(t)); });
      if (theta < earliest) {
        earliest = theta;
        toggles_.clear();
      }
      if (theta == earliest) toggles_.push_back({i, j});
    };
    for (const auto& [i, j] : set_) consider(i, j, true);
    // A pair not in the set can start touching only if it overlaps at the end.
    stage_.box = s.box;
    stage_.particles.position.resize(x1_.size());
    for (std::size_t i = 0; i < x1_.size(); ++i) stage_.particles.position[i] = wrap(x1_[i], L);
    cells.update(stage_);
    cells.for_each_overlapping_pair(stage_, [&](std::size_t i, std::size_t j, const Vec3<T>&) {
      if (!set_.contains({i, j})) consider(i, j, false);
    });
    return earliest;
  }

  ContactSet set_;
  System<T> stage_;  // the trial end, wrapped, for the neighbour list
  std::vector<Vec3<T>> x1_, v1_, xs_, v2_, v3_, v4_, f2_, f3_, f4_, force1_;
  std::vector<ContactSet::Pair> toggles_;
  std::vector<ContactEvent<T>> events_;
  std::size_t substeps_ = 0;
};

}  // namespace veridem
