// The force loop: visits each contact once, asks the law for its normal
// force, and applies it with opposite signs to the two particles.
#pragma once

#include "veridem/contact/pair_geometry.hpp"
#include "veridem/partition/cell_list.hpp"

#include <vector>

namespace veridem {

// The geometry of pair (i, j) with branch vector l, with the parts only some
// laws read (the overlap rate, the reduced radius) computed only for those.
template <class Law, class T>
PairGeometry<T> law_geometry(const System<T>& s, std::size_t i, std::size_t j, const Vec3<T>& l) {
  const auto& x = s.particles;
  PairGeometry<T> g = pair_geometry(l, x.radius[i] + x.radius[j]);
  if constexpr (Law::reads_overlap_rate)
    g.overlap_rate = overlap_rate(g, l, x.velocity[i], x.velocity[j], s.box.strain_rate);
  if constexpr (Law::reads_reduced_radius) g.reduced_radius = reduced_radius(x.radius[i], x.radius[j]);
  return g;
}

// Calls visit(i, j, l, geometry, f_n) for every contact (delta > 0), where
// f_n is the law's normal force (repulsive positive).  The force on i is
// -f_n n and on j +f_n n.  Observables and the force loop share this, so
// they can never disagree on what a contact is.
template <class Model, class T, class Visit>
void for_each_contact(const System<T>& s, const CellList<T>& cells, const typename Model::template Params<T>& p,
                      Visit&& visit) {
  using Law = typename Model::contact_law;
  cells.for_each_overlapping_pair(s, [&](std::size_t i, std::size_t j, const Vec3<T>& l) {
    const PairGeometry<T> g = law_geometry<Law>(s, i, j, l);
    const T f_n = Law::normal_force(g, p.contact);
    visit(i, j, l, g, f_n);
  });
}

// Keeps every contact (the default of compute_forces).
struct KeepEveryContact {
  template <class T> constexpr bool operator()(std::size_t, std::size_t, const PairGeometry<T>&) const { return true; }
};

// Total force on every particle: contact forces plus body effects.  Returns
// the deepest overlap (0 without contacts), which the run guard screens
// (integrate/velocity_verlet.hpp).  `keep(i, j, geometry)` may drop a
// contact before its force is applied.
template <class Model, class T, class Keep = KeepEveryContact>
T compute_forces(const System<T>& s, const CellList<T>& cells, const typename Model::template Params<T>& p,
                 std::vector<Vec3<T>>& force, Keep keep = {}) {
  T deepest = 0;
  force.assign(s.particles.size(), Vec3<T>::Zero());
  for_each_contact<Model>(s, cells, p, [&](std::size_t i, std::size_t j, const Vec3<T>&, const PairGeometry<T>& g,
                                          const T& f_n) {
    if (!keep(i, j, g)) return;
    const Vec3<T> f = f_n * g.normal;
    force[i] -= f;
    force[j] += f;
    if (g.overlap > deepest) deepest = g.overlap;
  });
  for (std::size_t i = 0; i < s.particles.size(); ++i)
    Model::add_body_forces(force[i], s.particles.velocity[i], p);
  return deepest;
}

}  // namespace veridem
