// Affine incremental stiffness of a pre-stressed network of normal springs,
// docs/model.md "Moduli" — a naive, exact functional of a contact list. SI units.
//
// Conventions. Stress AND strain are compression positive: a strain increment
// eps (symmetric) maps every branch vector to l' = (I - eps) l, and
//   sigma = (1/V) sum_c f_c l_c n_c (x) n_c                                  (A1)
// is the Cauchy stress of the current configuration (current volume
// V = V0 det(I - eps)), f_c > 0 repulsive. With the paper's tension-positive
// strain (l' = (I + eps) l, "compression < 0") the same C gives d sigma = -C : eps.
// Contact law: f = k (d - l) with d the stress-free contact distance, so df = -k dl.
//
// Derivation to first order in eps, no non-affine relaxation:
//   l' = l (1 - n.eps.n),   n' = n - eps n + (n.eps.n) n,   f' = f + k l (n.eps.n),
//   1/V' = (1 + tr eps)/V, and inserting into (A1):
//   d sigma_ij = C_ijkl eps_kl with
//   C_ijkl = (1/V) sum_c (k l^2 + f l) n_i n_j n_k n_l
//            - (delta_ik s_jl + delta_jl s_ik + delta_il s_jk + delta_jk s_il)/2
//            + s_ij delta_kl,                                                 (A2)
//   s = sigma0 the stress before the increment; C is symmetric in ij and in kl
//   (not in general under ij <-> kl). Its stress terms are
//   -(delta_ik s_lj + s_ik delta_jl) symmetrised in kl, + s_ij delta_kl.
// Voigt (affine) moduli, the isotropic projections of (A2), valid for any network:
//   K_aff = C_iijj/9                = (1/9V) sum_c k l^2 + (2/3) p0,          (A3)
//   G_aff = (3 C_ijij - C_iijj)/30  = (1/15V) sum_c k l^2 - (4/5) p0,         (A4)
//   p0 = tr(sigma0)/3.
#pragma once

#include "reference/contact_data.hpp"

#include <vector>

namespace veridem::reference {

// (A1)
template <class T>
Tensor2<T> contact_stress(const std::vector<ContactData<T>>& contacts, const T& volume) {
  Tensor2<T> s{};
  for (const auto& c : contacts)
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) s[i][j] += c.normal_force * c.branch_length * c.normal[i] * c.normal[j];
  for (auto& row : s)
    for (auto& x : row) x /= volume;
  return s;
}

// (A2)
template <class T>
Tensor4<T> affine_stiffness(const std::vector<ContactData<T>>& contacts, const T& volume) {
  const Tensor2<T> s = contact_stress(contacts, volume);
  const auto delta = [](int a, int b) { return T(a == b ? 1 : 0); };
  Tensor4<T> C{};
  for (const auto& c : contacts) {
    const T w = (c.stiffness * c.branch_length * c.branch_length + c.normal_force * c.branch_length) / volume;
    const auto& n = c.normal;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        for (int k = 0; k < 3; ++k)
          for (int l = 0; l < 3; ++l) C[i][j][k][l] += w * n[i] * n[j] * n[k] * n[l];
  }
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 3; ++k)
        for (int l = 0; l < 3; ++l)
          C[i][j][k][l] += -(delta(i, k) * s[j][l] + delta(j, l) * s[i][k] + delta(i, l) * s[j][k] +
                             delta(j, k) * s[i][l]) / 2 +
                           s[i][j] * delta(k, l);
  return C;
}

// (C : eps)_ij = C_ijkl eps_kl
template <class T>
Tensor2<T> double_contraction(const Tensor4<T>& C, const Tensor2<T>& eps) {
  Tensor2<T> r{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 3; ++k)
        for (int l = 0; l < 3; ++l) r[i][j] += C[i][j][k][l] * eps[k][l];
  return r;
}

template <class T>
T sum_k_l_squared(const std::vector<ContactData<T>>& contacts) {
  T sum = 0;
  for (const auto& c : contacts) sum += c.stiffness * c.branch_length * c.branch_length;
  return sum;
}

// (A3)
template <class T>
T affine_bulk_modulus(const std::vector<ContactData<T>>& contacts, const T& volume) {
  const Tensor2<T> s = contact_stress(contacts, volume);
  const T p0 = (s[0][0] + s[1][1] + s[2][2]) / 3;
  return sum_k_l_squared(contacts) / (9 * volume) + 2 * p0 / 3;
}

// (A4)
template <class T>
T affine_shear_modulus(const std::vector<ContactData<T>>& contacts, const T& volume) {
  const Tensor2<T> s = contact_stress(contacts, volume);
  const T p0 = (s[0][0] + s[1][1] + s[2][2]) / 3;
  return sum_k_l_squared(contacts) / (15 * volume) - 4 * p0 / 5;
}

}  // namespace veridem::reference
