// FIRE, the fast inertial relaxation engine (Bitzek, Koskinen, Gähler,
// Moseler & Gumbsch, PRL 97, 170201 (2006)): a static solver that reaches
// the same equilibrium as the damped dynamics in far fewer steps
// (docs/model.md, "Relaxation").
//
// Each step is one velocity-Verlet step of the scene's forces at the current
// step dt_F (fixed box), followed by the FIRE update, with P = F . v and the
// norms over all 3N components:
//   v <- (1 - alpha) v + alpha |v| F/|F|          (steer along the force)
//   P > 0 for more than N_min steps:  dt_F <- min(f_inc dt_F, dt_max),
//                                     alpha <- f_alpha alpha
//   P <= 0 (going uphill):            v <- 0, dt_F <- f_dec dt_F,
//                                     alpha <- alpha_start
// The paper's parameters: N_min = 5 (steps downhill before speeding up, so
// a single lucky step does not), f_inc = 1.1 and f_dec = 0.5 (grow slowly,
// cut hard at an overshoot), alpha_start = 0.1 and f_alpha = 0.99 (start
// with strong steering, relax it while the descent goes well) and
// dt_max ~ 10 dt_MD.  Here dt_max = 10 dt with dt the scene's step: for the
// usual dt = t_c / 50 of the lightest pair, omega_0 dt_max = pi / 5 = 0.63,
// inside the Verlet stability limit 2.
//
// The scene's velocity-dependent forces (dashpot, background) stay in: they
// only add damping and vanish at rest, so the static state is the same.
// Velocities start from the state's (zero in the paper; tiny for a relaxed
// state or a strain jump from one).
//
// A scene that sorts its particles in space ([pair_search] sort_every)
// sorts them here too, after every that many FIRE steps
// (partition/spatial_sort.hpp).
#pragma once

#include "veridem/contact/forces.hpp"
#include "veridem/partition/spatial_sort.hpp"

#include <cmath>
#include <cstddef>
#include <vector>

namespace veridem {

template <class Model, class T> class Fire {
 public:
  using Params = typename Model::template Params<T>;

  // Relaxes at fixed box (the strain rate is set to zero); dt is the scene's step.
  Fire(System<T> system, Params params, const T& dt)
      : s_(std::move(system)), p_(std::move(params)), dt_(dt), dt_max_(10 * dt), alpha_(alpha_start()),
        r_max_(s_.particles.largest_radius()) {
    s_.box.strain_rate.setZero();
    cells_.build(s_, r_max_);
    compute_forces<Model>(s_, cells_, p_, force_);
  }

  // Sorts the particles in space after every `steps` steps from now on, 0: never.
  void sort_spatially_every(std::size_t steps) { sort_.set_every(steps); }

  void step() {
    using std::sqrt;
    auto& x = s_.particles.position;
    auto& v = s_.particles.velocity;
    const auto& m = s_.particles.mass;
    const std::size_t n = s_.particles.size();
    for (std::size_t i = 0; i < n; ++i) v[i] += (dt_ / 2) * force_[i] / m[i];
    for (std::size_t i = 0; i < n; ++i) x[i] += dt_ * v[i];
    const Vec3<T> L = s_.box.edges();
    for (auto& xi : x) xi = wrap(xi, L);
    refresh_forces();
    for (std::size_t i = 0; i < n; ++i) v[i] += (dt_ / 2) * force_[i] / m[i];
    s_.time += dt_;

    T power = 0, v2 = 0, f2 = 0;
    for (std::size_t i = 0; i < n; ++i) {
      power += force_[i].dot(v[i]);
      v2 += v[i].squaredNorm();
      f2 += force_[i].squaredNorm();
    }
    if (power > 0) {
      if (f2 > 0) {
        const T keep = 1 - alpha_, steer = alpha_ * sqrt(v2 / f2);  // steer: alpha |v| / |F|
        for (std::size_t i = 0; i < n; ++i) v[i] = keep * v[i] + steer * force_[i];
      }
      if (++downhill_ > n_min) {
        dt_ *= f_inc();
        if (dt_ > dt_max_) dt_ = dt_max_;
        alpha_ *= f_alpha();
      }
    } else {
      for (auto& vi : v) vi.setZero();
      dt_ *= f_dec();
      alpha_ = alpha_start();
      downhill_ = 0;
    }
    if (sort_.count_step()) sort_and_rebuild(sort_, s_, force_, cells_, r_max_);
  }

  const System<T>& system() const { return s_; }
  const Params& params() const { return p_; }
  const CellList<T>& cells() const { return cells_; }
  const std::vector<Vec3<T>>& forces() const { return force_; }

 private:
  static constexpr std::size_t n_min = 5;
  static T f_inc() { return T(11) / 10; }
  static T f_dec() { return T(1) / 2; }
  static T alpha_start() { return T(1) / 10; }
  static T f_alpha() { return T(99) / 100; }

  // The neighbour list is rebuilt only when its skin criterion asks
  // (partition/skin.hpp): it depends on the positions alone, however FIRE
  // moved them, so the contacts are those of a rebuild every step.
  void refresh_forces() {
    cells_.update(s_);
    compute_forces<Model>(s_, cells_, p_, force_);
  }

  System<T> s_;
  Params p_;
  T dt_, dt_max_, alpha_, r_max_;
  std::size_t downhill_ = 0;  // steps with P > 0 since the last P <= 0
  CellList<T> cells_;
  std::vector<Vec3<T>> force_;
  SpatialSort<T> sort_;
};

}  // namespace veridem
