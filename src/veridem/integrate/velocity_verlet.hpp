// Velocity Verlet (kick-drift-kick) with the affine box deformation.
//
//   v(t+dt/2) = v(t) + dt/2 F(t)/m
//   x(t+dt)   = x(t) + dt v(t+dt/2), then the box strains to
//               eps(start of rate) + n dt rate after n steps at this rate
//               and every position is scaled with it (affine), then wrapped
//   F(t+dt)   = F(x(t+dt), v(t+dt/2))    velocity-dependent forces (dashpot,
//               background) see the half-step velocity, as in LAMMPS
//   v(t+dt)   = v(t+dt/2) + dt/2 F(t+dt)/m
//
// Second order for conservative forces; the observed order with damping is
// reported in docs/verification.md.
//
// A Simulation made with Scheme::rk4_events steps by integrate/event_rk4.hpp
// instead (chosen at run time: docs/accuracy-cost.md).
#pragma once

#include "veridem/contact/forces.hpp"
#include "veridem/contact/overlap_limit.hpp"
#include "veridem/integrate/event_rk4.hpp"
#include "veridem/integrate/motion.hpp"
#include "veridem/integrate/scheme.hpp"
#include "veridem/partition/spatial_sort.hpp"

#include <stdexcept>
#include <string>
#include <vector>

namespace veridem {

template <class Model, class T> class Simulation {
 public:
  using Params = typename Model::template Params<T>;

  Simulation(System<T> system, Params params, T dt, Scheme scheme = Scheme::velocity_verlet);
  // Continues from motion() of an earlier velocity Verlet simulation with the
  // same params and dt (the event scheme's contact set is not part of Motion).
  Simulation(Motion<T> motion, Params params, T dt);
  // Declared here and defined below, so that files which see the explicit
  // instantiation declaration do not compile the destructor of every member
  // again; copying and moving stay the members' own.
  ~Simulation();
  Simulation(const Simulation&) = default;
  Simulation(Simulation&&) = default;
  Simulation& operator=(const Simulation&) = default;
  Simulation& operator=(Simulation&&) = default;
  Motion<T> motion() const { return {s_, force_, strain_at_rate_start_, steps_at_rate_, sort_.steps_since()}; }
  void step();
  // Prescribed true strain rate of the box edges from now on [1/s].
  void set_strain_rate(const Vec3<T>& rate);
  // Sorts the particles in space after every `steps` steps from now on, 0:
  // never (partition/spatial_sort.hpp); velocity Verlet only.
  void sort_spatially_every(std::size_t steps);
  std::size_t sort_every() const { return sort_.every(); }
  // Sorts them now (what a due sort does after a step).
  void sort_spatially();
  // Starts again from `system` (at rest or not) with the same params, dt,
  // scheme and sort interval; the sort count restarts.  What a FIRE
  // relaxation hands back (relax/relax_to_equilibrium.hpp).
  void restart_from(System<T> system);
  // Applies a strain step instantly (an affine jump, used by probes).
  void apply_strain(const Vec3<T>& strain);

  const System<T>& system() const { return s_; }
  const Params& params() const { return p_; }
  const CellList<T>& cells() const { return cells_; }
  const std::vector<Vec3<T>>& forces() const { return force_; }
  const T& dt() const { return dt_; }
  // The first pair beyond the overlap limit in the last force evaluation
  // (contact/overlap_limit.hpp); read by the run guard.
  const OverlapAlarm& overlap_alarm() const { return alarm_; }
  Scheme scheme() const { return scheme_; }
  // Scheme::rk4_events only: the contact events of the last step, and its substeps.
  const std::vector<ContactEvent<T>>& events() const { return events_.events(); }
  std::size_t substeps() const { return events_.substeps(); }

 private:
  // The box at the end of a step: the strain from the step count
  // (space/periodic_box.hpp, strain_after_steps), positions scaled with it.
  void deform_box() {
    if (s_.box.strain_rate.isZero()) {
      wrap_positions();
      return;
    }
    ++steps_at_rate_;
    scale_affinely([&] { s_.box.strain = strain_after_steps(strain_at_rate_start_, s_.box.strain_rate, steps_at_rate_, dt_); });
  }
  // A substep of the event scheme: `duration` of the rate; the step's end
  // (deform_box) then sets the strain from the step count, a rescale by
  // round-off.
  void deform_box_by(const T& duration) {
    if (s_.box.strain_rate.isZero()) {
      wrap_positions();
      return;
    }
    scale_affinely([&] { s_.box.strain += duration * s_.box.strain_rate; });
  }

  template <class Change> void scale_affinely(Change&& change_strain) {
    const Vec3<T> before = s_.box.edges();
    change_strain();
    const Vec3<T> factor = s_.box.edges().cwiseQuotient(before);
    for (auto& x : s_.particles.position) x = x.cwiseProduct(factor);
    wrap_positions();
  }

  void wrap_positions() {
    const Vec3<T> L = s_.box.edges();
    for (auto& x : s_.particles.position) x = wrap(x, L);
  }

  void refresh_forces() {
    cells_.update(s_);  // rebuilds the neighbour list only when needed
    screened_forces();
  }

  // The forces, and the overlap alarm at the cost of one comparison per
  // contact: only when the deepest overlap exceeds the smallest radius of
  // the system (never in a healthy packing of moderate polydispersity) are
  // the pairs tested against their own limit.
  void screened_forces() {
    alarm_ = {};
    const T deepest = scheme_ == Scheme::velocity_verlet ? compute_forces<Model>(s_, cells_, p_, force_)
                                                         : events_.start(s_, cells_, p_, force_);
    if (deepest > r_min_) [[unlikely]] examine_deep_contacts();
  }

  void event_step();

  // The event scheme keeps its contacts by slot between substeps.
  void refuse_sorting_unless_velocity_verlet() const {
    if (scheme_ != Scheme::velocity_verlet)
      throw std::invalid_argument("sorting the particles in space is for the velocity_verlet scheme only");
  }

  // Raises the alarm for the first pair beyond its limit.  Coincident centres
  // (|l| = 0) have no normal (pair_geometry divides by |l|: 0/0), so their
  // force came out NaN: the forces are recomputed without them, which is
  // deterministic and NaN-free; such a pair overlaps by r_i + r_j, beyond
  // the limit, so the alarm names it and the run stops at this step.
  void examine_deep_contacts() {
    const auto& r = s_.particles.radius;
    bool coincident = false;
    for_each_contact<Model>(s_, cells_, p_, [&](std::size_t i, std::size_t j, const Vec3<T>&, const PairGeometry<T>& g,
                                                const T&) {
      if (!alarm_.raised && beyond_overlap_limit(g.overlap, r[i], r[j])) alarm_ = {true, i, j};
      coincident = coincident || !(g.distance > 0);
    });
    if (coincident)
      compute_forces<Model>(s_, cells_, p_, force_,
                            [](std::size_t, std::size_t, const PairGeometry<T>& g) { return g.distance > 0; });
  }

  System<T> s_;
  Params p_;
  T dt_;
  Scheme scheme_;
  EventRk4<Model, T> events_;  // used by Scheme::rk4_events only
  CellList<T> cells_;
  SpatialSort<T> sort_;
  std::vector<Vec3<T>> force_;
  T r_min_, r_max_;  // the smallest radius (for the overlap alarm) and the largest
  // The box strain when the current strain rate was set, and the steps since.
  Vec3<T> strain_at_rate_start_;
  std::size_t steps_at_rate_ = 0;
  OverlapAlarm alarm_;
};

// The members other files call are defined outside the class, so that a file
// which sees an explicit instantiation declaration of Simulation<Model, T>
// (protocol/compiled_models.hpp) does not compile them again.
template <class Model, class T>
Simulation<Model, T>::Simulation(System<T> system, Params params, T dt, Scheme scheme)
    : s_(std::move(system)), p_(std::move(params)), dt_(dt), scheme_(scheme), strain_at_rate_start_(s_.box.strain) {
  r_max_ = s_.particles.largest_radius();
  r_min_ = s_.particles.smallest_radius();
  cells_.build(s_, r_max_);
  screened_forces();
}

template <class Model, class T>
Simulation<Model, T>::Simulation(Motion<T> motion, Params params, T dt)
    : s_(std::move(motion.system)), p_(std::move(params)), dt_(dt), scheme_(Scheme::velocity_verlet), force_(std::move(motion.force)),
      strain_at_rate_start_(motion.strain_at_rate_start), steps_at_rate_(motion.steps_at_rate) {
  if (force_.size() != s_.particles.size())
    throw std::invalid_argument("Simulation: " + std::to_string(force_.size()) + " forces for " +
                                std::to_string(s_.particles.size()) + " particles");
  r_max_ = s_.particles.largest_radius();
  r_min_ = s_.particles.smallest_radius();
  cells_.build(s_, r_max_);
  sort_.set_steps_since(motion.steps_since_sort);
}

template <class Model, class T> Simulation<Model, T>::~Simulation() = default;

template <class Model, class T> void Simulation<Model, T>::step() {
  if (scheme_ == Scheme::rk4_events) return event_step();
  auto& x = s_.particles.position;
  auto& v = s_.particles.velocity;
  const auto& m = s_.particles.mass;
  const std::size_t n = s_.particles.size();
  for (std::size_t i = 0; i < n; ++i) v[i] += (dt_ / 2) * force_[i] / m[i];
  for (std::size_t i = 0; i < n; ++i) x[i] += dt_ * v[i];
  deform_box();
  refresh_forces();
  for (std::size_t i = 0; i < n; ++i) v[i] += (dt_ / 2) * force_[i] / m[i];
  s_.time += dt_;
  if (sort_.count_step() && !alarm_.raised) sort_spatially();  // a raised alarm names slots, and stops the run
}

// After a sort the slots hold other particles: the list is built anew.
template <class Model, class T> void Simulation<Model, T>::sort_spatially() {
  refuse_sorting_unless_velocity_verlet();
  sort_and_rebuild(sort_, s_, force_, cells_, r_max_);
}

template <class Model, class T> void Simulation<Model, T>::restart_from(System<T> system) {
  const std::size_t every = sort_.every();
  *this = Simulation(std::move(system), p_, dt_, scheme_);
  sort_.set_every(every);
}

template <class Model, class T> void Simulation<Model, T>::sort_spatially_every(std::size_t steps) {
  if (steps > 0) refuse_sorting_unless_velocity_verlet();
  sort_.set_every(steps);
}

template <class Model, class T> void Simulation<Model, T>::event_step() {
  const T deepest = events_.step(s_, cells_, p_, force_, dt_, [&](const T& tau) { deform_box_by(tau); });
  deform_box();
  s_.time += dt_;  // the whole step (its substeps' times are in the events)
  cells_.update(s_);  // for the observers, which search contacts in s_
  alarm_ = {};
  if (deepest > r_min_) [[unlikely]] examine_deep_contacts();
}

template <class Model, class T> void Simulation<Model, T>::set_strain_rate(const Vec3<T>& rate) {
  s_.box.strain_rate = rate;
  strain_at_rate_start_ = s_.box.strain;
  steps_at_rate_ = 0;
  refresh_forces();  // the overlap rate includes the affine flow
}

template <class Model, class T> void Simulation<Model, T>::apply_strain(const Vec3<T>& strain) {
  scale_affinely([&] { s_.box.strain += strain; });
  strain_at_rate_start_ = s_.box.strain;
  steps_at_rate_ = 0;
  refresh_forces();
}

}  // namespace veridem
