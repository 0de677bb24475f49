// Contact sums of a static packing by brute force, written from the
// definitions (docs/model.md, "Contacts" and "Observables"), independent of
// src/: every pair is tried (O(N^2)), in 50-digit arithmetic, so that the
// values are those of the exact configuration a double code is given.
//
//   branch   l = x_j - x_i, each component shifted by a whole edge into [-L/2, L/2]
//   contact  delta = r_i + r_j - |l| > 0;  n = l/|l| from i to j
//   force    f = k delta (spring only; the packing is at rest); +f n on j, -f n on i
//   stress   sigma = (1/V) sum_c f |l| n n            (compression positive)
//   fabric   F = (1/V) sum_c (V_i + V_j) n n,  V_p = (4/3) pi r_p^3
//   energy   E = sum_c k delta^2 / 2
//   rattlers particles with fewer than 4 contacts are removed, with their
//            contacts, until none is left (C* of the non-rattlers)
#pragma once

#include "reference/real.hpp"

#include <boost/math/constants/constants.hpp>

#include <array>
#include <cstddef>
#include <utility>
#include <vector>

namespace veridem::reference {

using Vector3 = std::array<Real, 3>;
using Tensor3 = std::array<std::array<Real, 3>, 3>;

struct StaticPacking {
  std::vector<Vector3> position;  // [m]
  std::vector<Real> radius;       // [m]
  Vector3 edges;                  // [m], box [0, L)
  Real k;                         // spring [kg/s^2]
};

struct NaiveContact {
  std::size_t i, j;  // i < j
  Vector3 branch;    // l [m]
  Real distance, overlap;
};

struct NaiveSums {
  std::vector<NaiveContact> contacts;
  std::vector<Vector3> force;  // net contact force on each particle [N]
  Tensor3 stress{}, fabric{};
  Real elastic_energy = 0, volume_fraction = 0;
  std::size_t nonrattlers = 0, nonrattler_contacts = 0;
};

inline NaiveSums naive_contact_sums(const StaticPacking& p) {
  using boost::math::constants::pi;
  using std::sqrt;
  const std::size_t n = p.radius.size();
  const Real volume = p.edges[0] * p.edges[1] * p.edges[2];
  NaiveSums out;
  out.force.assign(n, Vector3{0, 0, 0});
  std::vector<Real> particle_volume(n);
  Real solid = 0;
  for (std::size_t i = 0; i < n; ++i) {
    particle_volume[i] = 4 * pi<Real>() * p.radius[i] * p.radius[i] * p.radius[i] / 3;
    solid += particle_volume[i];
  }
  out.volume_fraction = solid / volume;
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j) {
      Vector3 l;
      Real d2 = 0;
      for (int a = 0; a < 3; ++a) {
        l[a] = p.position[j][a] - p.position[i][a];
        while (l[a] > p.edges[a] / 2) l[a] -= p.edges[a];
        while (l[a] < -p.edges[a] / 2) l[a] += p.edges[a];
        d2 += l[a] * l[a];
      }
      const Real d = sqrt(d2), overlap = p.radius[i] + p.radius[j] - d;
      if (!(overlap > 0)) continue;
      out.contacts.push_back({i, j, l, d, overlap});
      const Real f = p.k * overlap;
      for (int a = 0; a < 3; ++a) {
        out.force[j][a] += f * l[a] / d;
        out.force[i][a] -= f * l[a] / d;
        for (int b = 0; b < 3; ++b) {
          out.stress[a][b] += f * l[a] * l[b] / (d * volume);
          out.fabric[a][b] += (particle_volume[i] + particle_volume[j]) * l[a] * l[b] / (d2 * volume);
        }
      }
      out.elastic_energy += p.k * overlap * overlap / 2;
    }
  std::vector<bool> removed(n, false);
  for (bool changed = true; changed;) {
    changed = false;
    std::vector<std::size_t> count(n, 0);
    for (const NaiveContact& c : out.contacts)
      if (!removed[c.i] && !removed[c.j]) ++count[c.i], ++count[c.j];
    for (std::size_t i = 0; i < n; ++i)
      if (!removed[i] && count[i] < 4) removed[i] = changed = true;
  }
  for (std::size_t i = 0; i < n; ++i) out.nonrattlers += !removed[i];
  for (const NaiveContact& c : out.contacts) out.nonrattler_contacts += !removed[c.i] && !removed[c.j];
  return out;
}

}  // namespace veridem::reference
