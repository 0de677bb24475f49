// Micro-macro identities for a contact network and the deviatoric magnitude
// of eq. (1) of the paper (docs/model.md, "Observables"). SI units.
//
//   P   = tr(sigma)/3 = (1/3V) sum_c f_c l_c                 (pressure, compression > 0)
//   F_v = tr F = (1/V) sum_p V_p C_p                          (F = (1/V) sum_p V_p sum_{c in p} n n,
//                                                              C_p contacts of particle p, |n| = 1)
//   C   = 2 N_c / N                                           (coordination number)
//   Q_dev = sqrt([(Q1-Q2)^2 + (Q2-Q3)^2 + (Q3-Q1)^2] / 2)     (eq. 1, eigenvalues Q_i)
// Eq. (1) equals sqrt(3/2 s:s), s = Q - tr(Q)/3 I; here it is evaluated from
// the eigenvalues (symmetric_eigenvalues.hpp) so that a simulator's invariant
// form can be tested against it.
// The Goncu, Duran & Luding 2010 forms are in goncu_relations.hpp.
#pragma once

#include "reference/contact_data.hpp"
#include "reference/goncu_relations.hpp"
#include "reference/symmetric_eigenvalues.hpp"

#include <array>
#include <cstddef>
#include <stdexcept>
#include <vector>

namespace veridem::reference {

template <class T>
T pressure_from_contacts(const std::vector<ContactData<T>>& contacts, const T& volume) {
  T sum = 0;
  for (const auto& c : contacts) sum += c.normal_force * c.branch_length;
  return sum / (3 * volume);
}

// particle_volumes[p] = V_p, contacts_per_particle[p] = C_p
template <class T>
T isotropic_fabric(const std::vector<T>& particle_volumes, const std::vector<std::size_t>& contacts_per_particle,
                   const T& volume) {
  if (particle_volumes.size() != contacts_per_particle.size())
    throw std::invalid_argument("isotropic_fabric: one contact count per particle");
  T sum = 0;
  for (std::size_t p = 0; p < particle_volumes.size(); ++p) sum += particle_volumes[p] * T(contacts_per_particle[p]);
  return sum / volume;
}

template <class T>
T coordination_number(std::size_t contacts, std::size_t particles) {
  return T(2 * contacts) / T(particles);
}

template <class T>
T deviatoric_magnitude(const std::array<T, 3>& eigenvalues) {
  using std::sqrt;
  const T a = eigenvalues[0] - eigenvalues[1];
  const T b = eigenvalues[1] - eigenvalues[2];
  const T c = eigenvalues[2] - eigenvalues[0];
  return sqrt((a * a + b * b + c * c) / 2);
}

template <class T>
T deviatoric_magnitude(const Tensor2<T>& symmetric_tensor) {
  return deviatoric_magnitude(symmetric_eigenvalues(symmetric_tensor));
}

}  // namespace veridem::reference
