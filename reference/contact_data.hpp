// Plain contact and tensor data for the network formulas of reference/
// (affine_stiffness.hpp, isotropic_relations.hpp). No simulator types.
//
// One entry per contact (a pair of touching particles, counted once), SI units.
#pragma once

#include <array>

namespace veridem::reference {

template <class T>
using Tensor2 = std::array<std::array<T, 3>, 3>;

template <class T>
using Tensor4 = std::array<std::array<Tensor2<T>, 3>, 3>;  // C[i][j][k][l]

template <class T>
struct ContactData {
  T branch_length;          // l_c: centre-to-centre distance [m]
  std::array<T, 3> normal;  // n_c: unit vector along the branch (sign irrelevant)
  T normal_force;           // f_c: repulsive positive [N]
  T stiffness;              // k_c = -df_c/dl_c [N/m]
};

}  // namespace veridem::reference
