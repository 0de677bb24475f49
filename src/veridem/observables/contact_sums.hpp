// Contact sums over a static snapshot: stress, fabric, coordination.
//
//   stress   sigma = (1/V) sum_c f_n^c |l^c| n^c (x) n^c    [Pa], compression
//            positive.  This is the paper's (1/V) sum_c l^c (x) f^c with f^c
//            the force a particle exerts on its contact partner.
//   fabric   F = (1/V) sum_p V_p sum_{c in p} n^c (x) n^c   [1]
//            (each contact counts for both of its particles: (V_i + V_j) n (x) n)
//   contacts: a pair with overlap delta > 0.
#pragma once

#include "veridem/contact/forces.hpp"

#include <algorithm>
#include <cstddef>
#include <utility>
#include <vector>

namespace veridem {

template <class T> struct ContactSums {
  Mat3<T> stress = Mat3<T>::Zero();
  Mat3<T> fabric = Mat3<T>::Zero();
  T elastic_energy = 0;               // sum of the conservative effects' energies [J]
  T contact_dissipation_rate = 0;     // sum_c (f_n - f_elastic) d delta/dt [W]
  std::vector<int> contacts_of;       // contacts per particle
  std::size_t contacts = 0;
};

template <class Model, class T>
ContactSums<T> contact_sums(const System<T>& s, const CellList<T>& cells, const typename Model::template Params<T>& p) {
  using Law = typename Model::contact_law;
  ContactSums<T> sums;
  sums.contacts_of.assign(s.particles.size(), 0);
  const T volume = s.box.volume();
  for_each_contact<Model>(s, cells, p, [&](std::size_t i, std::size_t j, const Vec3<T>&, const PairGeometry<T>& g,
                                          const T& f_n) {
    const Mat3<T> nn = g.normal * g.normal.transpose();
    sums.stress += (f_n * g.distance) * nn;
    sums.fabric += (sphere_volume(s.particles.radius[i]) + sphere_volume(s.particles.radius[j])) * nn;
    sums.elastic_energy += Law::potential_energy(g, p.contact);
    if constexpr (Law::reads_overlap_rate)
      sums.contact_dissipation_rate += (f_n - Law::elastic_force(g, p.contact)) * g.overlap_rate;
    ++sums.contacts_of[i];
    ++sums.contacts_of[j];
    ++sums.contacts;
  });
  sums.stress /= volume;
  sums.fabric /= volume;
  return sums;
}

// Rattlers: particles with fewer than 4 contacts (a frictionless sphere needs
// d + 1 = 4 to be in stable equilibrium), removed repeatedly, since removing
// one lowers its partners' counts.  rattler_flags marks them, given the
// contact pairs (i, j); remove_rattlers returns the number of contacts among
// the remaining particles and how many particles remain.
inline std::vector<bool> rattler_flags(std::size_t particles,
                                       const std::vector<std::pair<std::size_t, std::size_t>>& pairs) {
  std::vector<int> count(particles, 0);
  for (auto [i, j] : pairs) ++count[i], ++count[j];
  std::vector<bool> rattler(particles, false);
  for (bool changed = true; changed;) {
    changed = false;
    for (std::size_t i = 0; i < count.size(); ++i)
      if (!rattler[i] && count[i] < 4) rattler[i] = changed = true;
    if (!changed) break;
    std::fill(count.begin(), count.end(), 0);
    for (auto [i, j] : pairs)
      if (!rattler[i] && !rattler[j]) ++count[i], ++count[j];
  }
  return rattler;
}

template <class Model, class T>
std::vector<std::pair<std::size_t, std::size_t>> contact_pairs(const System<T>& s, const CellList<T>& cells,
                                                               const typename Model::template Params<T>& p) {
  std::vector<std::pair<std::size_t, std::size_t>> pairs;
  for_each_contact<Model>(s, cells, p, [&](std::size_t i, std::size_t j, auto&&...) { pairs.emplace_back(i, j); });
  return pairs;
}

template <class Model, class T>
std::vector<bool> rattler_flags(const System<T>& s, const CellList<T>& cells, const typename Model::template Params<T>& p) {
  return rattler_flags(s.particles.size(), contact_pairs<Model>(s, cells, p));
}

struct NonRattlers {
  std::size_t particles = 0;
  std::size_t contacts = 0;
};

template <class Model, class T>
NonRattlers remove_rattlers(const System<T>& s, const CellList<T>& cells, const typename Model::template Params<T>& p) {
  const auto pairs = contact_pairs<Model>(s, cells, p);
  const std::vector<bool> rattler = rattler_flags(s.particles.size(), pairs);
  NonRattlers result;
  for (auto [i, j] : pairs) result.contacts += (!rattler[i] && !rattler[j]);
  for (bool r : rattler) result.particles += !r;
  return result;
}

}  // namespace veridem
