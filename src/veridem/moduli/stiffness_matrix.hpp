// The per-contact tangents of the linear-response route and their assembly
// into the stiffness matrix and the affine load (equations (LR2)-(LR7) of
// linear_response.hpp).  Blocks are 3x3, one per network particle, in the
// order of ContactNetwork::block_of.
#pragma once

#include "veridem/moduli/contact_network.hpp"

#include <Eigen/SparseCore>

#include <vector>

namespace veridem {

template <class T> using SparseMatrixOf = Eigen::SparseMatrix<T>;  // column-major, int indices
template <class T> using VectorOf = Eigen::Matrix<T, Eigen::Dynamic, 1>;

// (LR3) K = dh/dl for the force h = f(|l|) n on j: -k n n^T + (f/|l|)(I - n n^T).
template <class T> Mat3<T> pair_tangent(const NetworkContact<T>& c) {
  const Mat3<T> nn = c.normal * c.normal.transpose();
  return (c.force / c.distance) * (Mat3<T>::Identity() - nn) - c.stiffness * nn;
}

// (LR2) the affine part of dl per unit probe amplitude: -D l, D = diag(direction).
template <class T> Vec3<T> affine_branch_change(const NetworkContact<T>& c, const Vec3<T>& direction) {
  return -c.distance * direction.cwiseProduct(c.normal);
}

// (LR7) dg = (dg/dl) w for g(l) = f(|l|) l l^T / |l|:
// -(k |l| + f)(n.w) n n^T + f (w n^T + n w^T).
template <class T> Mat3<T> stress_tangent(const NetworkContact<T>& c, const Vec3<T>& w) {
  const Vec3<T>& n = c.normal;
  return (-(c.stiffness * c.distance + c.force) * n.dot(w)) * (n * n.transpose()) +
         c.force * (w * n.transpose() + n * w.transpose());
}

// (LR4) H without the rows and columns of block 0, the pinned particle
// (LR6): block (a, b) of H sits at rows 3(a-1).. and columns 3(b-1).. .
// Per contact, with S = -K:  H_ii += S,  H_jj += S,  H_ij = H_ji -= S.
template <class T> SparseMatrixOf<T> reduced_hessian(const ContactNetwork<T>& net) {
  const int size = 3 * (static_cast<int>(net.particles) - 1);
  std::vector<Eigen::Triplet<T>> entries;
  entries.reserve(36 * net.contacts.size());
  const auto add_block = [&](int a, int b, const Mat3<T>& m) {
    if (a == 0 || b == 0) return;
    for (int r = 0; r < 3; ++r)
      for (int q = 0; q < 3; ++q) entries.emplace_back(3 * (a - 1) + r, 3 * (b - 1) + q, m(r, q));
  };
  for (const NetworkContact<T>& c : net.contacts) {
    const Mat3<T> S = -pair_tangent(c);
    add_block(c.i, c.i, S);
    add_block(c.j, c.j, S);
    add_block(c.i, c.j, -S);
    add_block(c.j, c.i, -S);
  }
  SparseMatrixOf<T> h(size, size);
  h.setFromTriplets(entries.begin(), entries.end());
  return h;
}

// (LR5) b: the force change of the affine step per unit amplitude, all blocks.
// Per contact: b_j += K a,  b_i -= K a,  a = -D l.
template <class T> VectorOf<T> affine_force_change(const ContactNetwork<T>& net, const Vec3<T>& direction) {
  VectorOf<T> b = VectorOf<T>::Zero(3 * static_cast<Eigen::Index>(net.particles));
  for (const NetworkContact<T>& c : net.contacts) {
    const Vec3<T> df = pair_tangent(c) * affine_branch_change(c, direction);
    b.template segment<3>(3 * c.j) += df;
    b.template segment<3>(3 * c.i) -= df;
  }
  return b;
}

}  // namespace veridem
