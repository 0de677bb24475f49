// The rigid contact network of a static snapshot, the input of the linear-
// response route (linear_response.hpp): the contacts among non-rattlers,
// each with its geometry, its spring force f(delta) and its stiffness
// k = df/d delta = -df/d|l|, both from the contact law's spring.
//
// Only the conservative part of the contact law enters: the state is static,
// and a damper acts on the overlap rate, which is zero in equilibrium.
#pragma once

#include "veridem/contact/contact_law.hpp"
#include "veridem/observables/contact_sums.hpp"

#include <utility>
#include <vector>

namespace veridem {

template <class T> struct NetworkContact {
  int i, j;        // matrix blocks of the two particles; l = x_j - x_i (minimum image)
  Vec3<T> normal;  // n = l / |l|
  T distance;      // |l| [m]
  T force;         // f(delta) of the spring [N], repulsive positive
  T stiffness;     // k = df/d delta [N/m]
};

template <class T> struct ContactNetwork {
  std::vector<NetworkContact<T>> contacts;
  std::vector<int> block_of;  // particle -> matrix block 0 .. particles-1, or -1 for a rattler
  std::size_t particles = 0, rattlers = 0;
  T volume = 0;               // box volume [m^3]
  Mat3<T> stress = Mat3<T>::Zero();  // (1/V) sum over the network's contacts of f |l| n n^T [Pa]
};

template <class Model, class T>
ContactNetwork<T> contact_network(const System<T>& s, const CellList<T>& cells, const typename Model::template Params<T>& p) {
  using Law = typename Model::contact_law;
  ContactNetwork<T> net;
  net.volume = s.box.volume();
  struct Found {
    std::size_t i, j;
    PairGeometry<T> g;
  };
  std::vector<Found> found;
  std::vector<std::pair<std::size_t, std::size_t>> pairs;
  for_each_contact<Model>(s, cells, p, [&](std::size_t i, std::size_t j, const Vec3<T>&, const PairGeometry<T>& g,
                                          const T&) {
    found.push_back({i, j, g});
    pairs.emplace_back(i, j);
  });
  const std::vector<bool> rattler = rattler_flags(s.particles.size(), pairs);
  net.block_of.assign(s.particles.size(), -1);
  for (std::size_t q = 0; q < rattler.size(); ++q)
    if (rattler[q]) ++net.rattlers;
    else net.block_of[q] = static_cast<int>(net.particles++);
  for (const Found& c : found) {
    if (rattler[c.i] || rattler[c.j]) continue;
    const T f = Law::elastic_force(c.g, p.contact);
    net.contacts.push_back({net.block_of[c.i], net.block_of[c.j], c.g.normal, c.g.distance, f, Law::stiffness(c.g, p.contact)});
    net.stress += (f * c.g.distance) * (c.g.normal * c.g.normal.transpose());
  }
  net.stress /= net.volume;
  return net;
}

}  // namespace veridem
