// How far a packing is from static equilibrium, in two dimensionless
// numbers (docs/model.md, "Relaxation"):
//   unbalanced force   r_F = sqrt(<|F_i|^2>_i) / <f_c>_c
//                      (rms net force on a particle over the mean contact
//                      force; 0 in mechanical equilibrium)
//   kinetic ratio      r_K = E_kin / E_el
#pragma once

#include "veridem/integrate/velocity_verlet.hpp"

#include <limits>
#include <type_traits>

namespace veridem {

template <class T> struct ForceBalance {
  T unbalanced_force = 0;  // r_F
  T kinetic_ratio = 0;     // r_K (infinite when there is no elastic energy)
  std::size_t contacts = 0;
};

// Of any dynamics that offers system(), cells(), params() and forces() (the
// damped Simulation, relax/fire.hpp's Fire).
template <class Model, class Dynamics> auto force_balance(const Dynamics& sim) {
  using Law = typename Model::contact_law;
  using std::sqrt;
  const auto& s = sim.system();
  using T = typename std::decay_t<decltype(s.time)>;
  T contact_force = 0, elastic = 0, kinetic = 0, net = 0;
  std::size_t contacts = 0;
  for_each_contact<Model>(s, sim.cells(), sim.params(),
                          [&](std::size_t, std::size_t, const Vec3<T>&, const PairGeometry<T>& g, const T& f_n) {
                            contact_force += f_n;
                            elastic += Law::potential_energy(g, sim.params().contact);
                            ++contacts;
                          });
  const std::size_t n = s.particles.size();
  for (std::size_t i = 0; i < n; ++i) {
    net += sim.forces()[i].squaredNorm();
    kinetic += s.particles.mass[i] * s.particles.velocity[i].squaredNorm() / 2;
  }
  ForceBalance<T> b;
  b.contacts = contacts;
  b.unbalanced_force = contacts ? sqrt(net / T(n)) / (contact_force / T(contacts)) : std::numeric_limits<T>::infinity();
  b.kinetic_ratio = elastic > 0 ? kinetic / elastic : std::numeric_limits<T>::infinity();
  return b;
}

template <class Model, class T> ForceBalance<T> force_balance(const Simulation<Model, T>& sim) {
  return force_balance<Model, Simulation<Model, T>>(sim);
}

}  // namespace veridem
