// The pair search: a Verlet neighbour list with a skin, built from cells.
//
// (The name is the one every caller knows; it was a cell list rebuilt every
// step before the skin was added.)  build() bins the particles into cells
// at least 2 r_max + s wide (partition/cell_grid.hpp) and keeps every pair
// closer than r_i + r_j + s, s the skin; update() rebuilds only when the
// criterion of partition/skin.hpp says a pair outside the list might touch.
// Contacts are then decided from the current positions in the run's
// precision, exactly as partition/all_pairs.hpp decides them, and visited in
// its order (i ascending, then j): the contact set, the branch vectors and
// the visiting order equal the all-pairs search bit for bit, for the state
// of the last build() or update().
//
// The force loop visits the pairs in another order, the particles' order in
// the cells (sum_pair_vectors): neighbours in space are then visited one
// after another, whatever the order of the particles in memory (a generated
// packing's is random), so what a step reads stays in the cache.  Each pair's
// vector is kept, and each particle's sum is then made over its partners in
// ascending order, the order in which the all-pairs visiting order adds them:
// the sums are the same bit for bit (docs/model.md, "Pair search").
//
// Buffers are reused with room ahead of need (reserve_ahead): a rebuild
// allocates only when its list is more than a quarter longer than the list
// of the last rebuild that did.
#pragma once

#include "veridem/partition/cell_grid.hpp"
#include "veridem/partition/skin.hpp"

#include <algorithm>
#include <cstddef>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace veridem {

template <class T> class CellList {
 public:
  // Builds the list for s with the default skin; r_max is the largest radius.
  void build(const System<T>& s, const T& r_max) {
    const T r_min = *std::min_element(s.particles.radius.begin(), s.particles.radius.end());
    build(s, r_max, default_skin(r_min));
  }

  void build(const System<T>& s, const T& r_max, const T& skin);

  // Rebuilds if a pair outside the list might now touch (partition/skin.hpp).
  void update(const System<T>& s);

  // True while no pair outside the list can be in contact in s.
  bool still_valid(const System<T>& s) const;

  // Calls visit(i, j, l) for every overlapping pair i < j, with l the
  // minimum image of x_j - x_i (the contract of all_pairs.hpp), in the order
  // i ascending, then j.  s must be the system of the last build or update.
  template <class Visit> void for_each_overlapping_pair(const System<T>& s, Visit&& visit) const {
    const Vec3<T> L = s.box.edges();
    const auto& x = s.particles.position;
    const auto& r = s.particles.radius;
    for (std::size_t i = 0; i < slot_of_.size(); ++i) {
      const std::size_t a = slot_of_[i];
      for (std::size_t q = row_[a]; q < row_[a + 1]; ++q) {
        const std::size_t j = partner_[q];
        const Vec3<T> l = minimum_image(x[i], x[j], L);
        const T reach = r[i] + r[j];
        if (l.squaredNorm() < reach * reach) visit(i, j, l);
      }
    }
  }

  // total[m] = sum over m's overlapping pairs of +v(k, m) for partners
  // k < m and -v(m, j) for partners j > m, where v(i, j) is the vector of
  // pair i < j (for a force: the force on j; i gets its opposite).  The sum
  // runs over the partners in ascending order, which is the order in which
  // `total[i] -= v; total[j] += v` over for_each_overlapping_pair adds them,
  // so the totals are the same bit for bit.  The pairs themselves are visited
  // cell by cell, each once, on a copy of the particles in the cells' order
  // (positions, radii and, if `with_velocities`, velocities): v is called as
  // v(copy, a, b, l) with a, b the slots of i and j in the copy
  // (particle_in_slot(a) == i) and l the minimum image of x_j - x_i.  A pair
  // not in contact counts as +0, which leaves a sum unchanged: a sum that
  // starts at +0 never becomes -0, and x + 0 = x - 0 = x for every other x.
  // s must be the system of the last build or update.
  template <bool with_velocities, class PairVector>
  void sum_pair_vectors(const System<T>& s, PairVector&& v, std::vector<Vec3<T>>& total) {
    const std::size_t n = particle_in_slot_.size();
    in_slots_.box = s.box;
    for (std::size_t a = 0; a < n; ++a) in_slots_.particles.position[a] = s.particles.position[particle_in_slot_[a]];
    if constexpr (with_velocities) {
      in_slots_.particles.velocity.resize(n);
      for (std::size_t a = 0; a < n; ++a) in_slots_.particles.velocity[a] = s.particles.velocity[particle_in_slot_[a]];
    }
    const Vec3<T> L = s.box.edges();
    const auto& x = in_slots_.particles.position;
    const auto& r = in_slots_.particles.radius;
    pair_vector_.resize(partner_.size());
    for (std::size_t a = 0; a < n; ++a) {
      for (std::size_t q = row_[a]; q < row_[a + 1]; ++q) {
        const std::size_t b = partner_slot_[q];
        const Vec3<T> l = minimum_image(x[a], x[b], L);
        const T reach = r[a] + r[b];
        pair_vector_[q] = l.squaredNorm() < reach * reach ? Vec3<T>(v(std::as_const(in_slots_), a, b, l)) : Vec3<T>::Zero();
      }
    }
    total.resize(n);
    for (std::size_t a = 0; a < n; ++a) {
      Vec3<T> sum = Vec3<T>::Zero();
      for (std::size_t p = incoming_row_[a]; p < incoming_row_[a + 1]; ++p) sum += pair_vector_[incoming_[p]];
      for (std::size_t q = row_[a]; q < row_[a + 1]; ++q) sum -= pair_vector_[q];
      total[particle_in_slot_[a]] = sum;
    }
  }

  std::size_t particle_in_slot(std::size_t a) const { return particle_in_slot_[a]; }

  std::size_t builds() const { return builds_; }        // full builds so far
  std::size_t candidates() const { return partner_.size(); }  // pairs in the list
  const T& skin() const { return skin_; }

 private:
  struct Pair {
    std::size_t i, j;
  };

  // When this list does not fit the candidate buffers, they are given room
  // for a quarter more: a rebuild allocates only when its list is longer
  // than that, so a run whose longest list is c_max times its first
  // allocates at about log(c_max) / log(1.25) rebuilds, none once the
  // list has reached its working length.
  void reserve_ahead(std::size_t pairs) {
    if (partner_.capacity() >= pairs) return;
    const std::size_t room = pairs + pairs / 4;
    pairs_.reserve(room);
    partner_.reserve(room);
    partner_slot_.reserve(room);
    incoming_.reserve(room);
    pair_vector_.reserve(room);
  }

  static void check_edges(const Vec3<T>& L, const T& r_max);

  CellGrid<T> grid_;
  T r_max_ = 0, skin_ = 0;
  Vec3<T> edges_at_build_;
  std::vector<Vec3<T>> fraction_at_build_;  // x / L at the build
  std::vector<Pair> pairs_;  // scratch of build()
  std::vector<std::size_t> fill_;  // scratch of build()
  // Slot a holds particle particle_in_slot_[a] (the cells' order), particle i
  // is in slot slot_of_[i].  Rows are kept by slot:
  std::vector<std::size_t> particle_in_slot_, slot_of_;
  std::vector<std::size_t> row_;      // partners j > i of the particle in slot a: partner_[row_[a] .. row_[a+1])
  std::vector<std::size_t> partner_;  // ascending within each row
  std::vector<std::size_t> partner_slot_;  // slot of partner_[q]
  // The pairs (k, m), k < m, of the particle m in slot a, as positions in
  // partner_: incoming_[incoming_row_[a] .. incoming_row_[a+1]), ascending k.
  std::vector<std::size_t> incoming_row_, incoming_;
  std::vector<Vec3<T>> pair_vector_;  // scratch of sum_pair_vectors(), by position in partner_
  System<T> in_slots_;  // scratch of sum_pair_vectors(): the particles in slot order (radii set by build())
  std::size_t builds_ = 0;
};

// The members other files call are defined outside the class, so that a file
// which sees the explicit instantiation declaration below does not compile
// them again.
template <class T> void CellList<T>::build(const System<T>& s, const T& r_max, const T& skin) {
  const Vec3<T> L = s.box.edges();
  check_edges(L, r_max);
  r_max_ = r_max;
  skin_ = skin;
  edges_at_build_ = L;
  const auto& x = s.particles.position;
  const auto& r = s.particles.radius;
  const std::size_t n = x.size();
  fraction_at_build_.resize(n);
  for (std::size_t i = 0; i < n; ++i) fraction_at_build_[i] = x[i].cwiseQuotient(L);
  grid_.bin(s, T(2 * r_max + skin));
  particle_in_slot_ = grid_.particles_by_cell();
  slot_of_.resize(n);
  for (std::size_t a = 0; a < n; ++a) slot_of_[particle_in_slot_[a]] = a;
  in_slots_.particles.position.resize(n);
  in_slots_.particles.radius.resize(n);
  for (std::size_t a = 0; a < n; ++a) in_slots_.particles.radius[a] = r[particle_in_slot_[a]];
  // Candidates grouped by the slot of i (a counting sort), then each row sorted by j.
  pairs_.clear();
  grid_.for_each_nearby_pair([&](std::size_t a, std::size_t b) {
    const std::size_t i = std::min(a, b), j = std::max(a, b);
    const T reach = r[i] + r[j] + skin;
    if (minimum_image(x[i], x[j], L).squaredNorm() < reach * reach) pairs_.push_back({i, j});
  });
  reserve_ahead(pairs_.size());
  row_.assign(n + 1, 0);
  for (const Pair& p : pairs_) ++row_[slot_of_[p.i] + 1];
  for (std::size_t a = 0; a < n; ++a) row_[a + 1] += row_[a];
  fill_.assign(row_.begin(), row_.end() - 1);
  partner_.resize(pairs_.size());
  for (const Pair& p : pairs_) partner_[fill_[slot_of_[p.i]]++] = p.j;
  for (std::size_t a = 0; a < n; ++a) std::sort(partner_.begin() + row_[a], partner_.begin() + row_[a + 1]);
  partner_slot_.resize(partner_.size());
  for (std::size_t q = 0; q < partner_.size(); ++q) partner_slot_[q] = slot_of_[partner_[q]];
  // Each pair (k, m) also in m's incoming list; visiting k ascending leaves each list ascending.
  incoming_row_.assign(n + 1, 0);
  for (const std::size_t m : partner_) ++incoming_row_[slot_of_[m] + 1];
  for (std::size_t a = 0; a < n; ++a) incoming_row_[a + 1] += incoming_row_[a];
  fill_.assign(incoming_row_.begin(), incoming_row_.end() - 1);
  incoming_.resize(partner_.size());
  for (std::size_t k = 0; k < n; ++k)
    for (std::size_t q = row_[slot_of_[k]]; q < row_[slot_of_[k] + 1]; ++q) incoming_[fill_[slot_of_[partner_[q]]]++] = q;
  ++builds_;
}

template <class T> void CellList<T>::update(const System<T>& s) {
  check_edges(s.box.edges(), r_max_);
  if (!still_valid(s)) build(s, r_max_, skin_);
}

template <class T> bool CellList<T>::still_valid(const System<T>& s) const {
  using std::sqrt;
  const Vec3<T> L = s.box.edges();
  const Vec3<T> inverse_L(1 / L[0], 1 / L[1], 1 / L[2]);
  T lambda_min = L[0] / edges_at_build_[0];
  for (int k = 1; k < 3; ++k) lambda_min = std::min(lambda_min, T(L[k] / edges_at_build_[k]));
  const T budget = skin_budget(skin_, lambda_min, r_max_, skin_rounding(L.maxCoeff(), skin_, r_max_));
  if (!(budget > 0)) return false;
  // q1 >= q2: the two largest squared displacements since the build, at the current scale.
  T q1 = 0, q2 = 0;
  const auto& x = s.particles.position;
  for (std::size_t i = 0; i < x.size(); ++i) {
    Vec3<T> d;
    for (int k = 0; k < 3; ++k) {
      T du = x[i][k] * inverse_L[k] - fraction_at_build_[i][k];
      if (du > T(1) / 2) du -= 1;  // nearest image: the particle crossed the boundary
      else if (du < -T(1) / 2) du += 1;
      d[k] = du * L[k];
    }
    const T q = d.squaredNorm();
    if (q > q1) {
      q2 = q1;
      q1 = q;
    } else if (q > q2) {
      q2 = q;
    }
  }
  return sqrt(q1) + sqrt(q2) < budget;
}

template <class T> void CellList<T>::check_edges(const Vec3<T>& L, const T& r_max) {
  for (int k = 0; k < 3; ++k)
    if (!(L[k] > 4 * r_max))
      throw std::runtime_error("box edge " + std::to_string(k) + " (" + to_decimal(L[k]) +
                               " m) is no longer than twice the largest contact distance 4 r_max = " +
                               to_decimal(T(4 * r_max)) + " m: minimum images would be ambiguous; use more particles");
}

// Compiled once per precision, in app/run_<precision>.cpp (docs/building.md).
#define VERIDEM_CELL_LIST(how, T) how template class CellList<T>;
VERIDEM_FOR_EACH_PRECISION(VERIDEM_CELL_LIST, extern)

}  // namespace veridem
