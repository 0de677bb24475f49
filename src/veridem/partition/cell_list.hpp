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
// For the types wider than double, whose arithmetic costs 2 to 800 times
// double's (docs/performance.md), the list's own arithmetic is done in
// double: the screening of candidates in build() and the displacements of
// the rebuild criterion, each with a margin for the rounding to double.  So
// the list holds every pair the wide type would list (and at most a few
// more, within about 10^-16 m of the shell), and rebuilds no later than the
// wide type's criterion would.  The contacts are still decided in the run's
// precision every step; a list that holds more pairs, or is rebuilt
// earlier, changes no contact, no force and no bit of a run.  Buffers are reused with room ahead of
// need (reserve_ahead): a rebuild allocates only when its list is more than
// a quarter longer than the list of the last rebuild that did.
#pragma once

#include "veridem/partition/cell_grid.hpp"
#include "veridem/partition/skin.hpp"

#include <algorithm>
#include <cstddef>
#include <limits>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

namespace veridem {

template <class T> class CellList {
  // The type of the list's own arithmetic (see above).
  using Screen = std::conditional_t<(std::numeric_limits<T>::digits > std::numeric_limits<double>::digits), double, T>;
  static constexpr bool screened_in_double = !std::is_same_v<Screen, T>;

 public:
  // Builds the list for s with the default skin; r_max is the largest radius.
  void build(const System<T>& s, const T& r_max) {
    const T r_min = s.particles.smallest_radius();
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
    for (std::size_t i = 0; i + 1 < row_.size(); ++i) {
      for (std::size_t m = row_[i]; m < row_[i + 1]; ++m) {
        const std::size_t j = partner_[m];
        const Vec3<T> l = minimum_image(x[i], x[j], L);
        const T reach = r[i] + r[j];
        if (l.squaredNorm() < reach * reach) visit(i, j, l);
      }
    }
  }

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
  }

  static void check_edges(const Vec3<T>& L, const T& r_max);

  // The positions and radii the list's arithmetic reads: T's own, or for
  // the wide types a copy rounded to double.
  const std::vector<Vec3<Screen>>& screen_positions(const System<T>& s) {
    if constexpr (!screened_in_double) return s.particles.position;
    else {
      screen_position_.resize(s.particles.size());
      for (std::size_t i = 0; i < s.particles.size(); ++i) screen_position_[i] = s.particles.position[i].template cast<double>();
      return screen_position_;
    }
  }
  const std::vector<Screen>& screen_radii(const System<T>& s) {
    if constexpr (!screened_in_double) return s.particles.radius;
    else {
      screen_radius_.resize(s.particles.size());
      for (std::size_t i = 0; i < s.particles.size(); ++i) screen_radius_[i] = static_cast<double>(s.particles.radius[i]);
      return screen_radius_;
    }
  }

  CellGrid<T> grid_;
  T r_max_ = 0, skin_ = 0;
  Vec3<Screen> edges_at_build_;
  std::vector<Vec3<Screen>> fraction_at_build_;  // x / L at the build
  // Scratch of build() for the wide types: positions and radii in double.
  std::vector<Vec3<Screen>> screen_position_;
  std::vector<Screen> screen_radius_;
  std::vector<Pair> pairs_;              // scratch of build()
  std::vector<std::size_t> row_, fill_;  // partners of i: partner_[row_[i] .. row_[i+1])
  std::vector<std::size_t> partner_;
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
  const std::size_t n = s.particles.size();
  grid_.bin(s, T(2 * r_max + skin));
  const std::vector<Vec3<Screen>>& xs = screen_positions(s);
  const std::vector<Screen>& rs = screen_radii(s);
  const Vec3<Screen> Ls = L.template cast<Screen>();
  edges_at_build_ = Ls;
  fraction_at_build_.resize(n);
  for (std::size_t i = 0; i < n; ++i) fraction_at_build_[i] = xs[i].cwiseQuotient(Ls);
  // In double the shell is widened by the round-off of positions up to L_max
  // rounded to double, subtracted and wrapped, and of squared distances up
  // to (2 r_max + s)^2 (skin_rounding bounds these several times over), so
  // no pair that T's arithmetic puts inside the shell falls outside.
  const Screen shell = Screen(skin) + (screened_in_double ? skin_rounding(Ls.maxCoeff(), Screen(skin), Screen(r_max)) : Screen(0));
  // Candidates grouped by i (a counting sort), then each row sorted by j.
  pairs_.clear();
  grid_.for_each_nearby_pair([&](std::size_t a, std::size_t b) {
    const std::size_t i = std::min(a, b), j = std::max(a, b);
    const Screen reach = rs[i] + rs[j] + shell;
    if (minimum_image(xs[i], xs[j], Ls).squaredNorm() < reach * reach) pairs_.push_back({i, j});
  });
  reserve_ahead(pairs_.size());
  row_.assign(n + 1, 0);
  for (const Pair& p : pairs_) ++row_[p.i + 1];
  for (std::size_t i = 0; i < n; ++i) row_[i + 1] += row_[i];
  fill_.assign(row_.begin(), row_.end() - 1);
  partner_.resize(pairs_.size());
  for (const Pair& p : pairs_) partner_[fill_[p.i]++] = p.j;
  for (std::size_t i = 0; i < n; ++i) std::sort(partner_.begin() + row_[i], partner_.begin() + row_[i + 1]);
  ++builds_;
}

template <class T> void CellList<T>::update(const System<T>& s) {
  check_edges(s.box.edges(), r_max_);
  if (!still_valid(s)) build(s, r_max_, skin_);
}

// In Screen's arithmetic (double for the wide types: the rounding of the
// positions to double is one more rounding of at most eps L_max each, within
// what skin_rounding bounds).
template <class T> bool CellList<T>::still_valid(const System<T>& s) const {
  using std::sqrt;
  using S = Screen;
  const Vec3<S> L = s.box.edges().template cast<S>();
  const Vec3<S> inverse_L(1 / L[0], 1 / L[1], 1 / L[2]);
  S lambda_min = L[0] / edges_at_build_[0];
  for (int k = 1; k < 3; ++k) lambda_min = std::min(lambda_min, S(L[k] / edges_at_build_[k]));
  const S skin = S(skin_), r_max = S(r_max_);
  const S budget = skin_budget(skin, lambda_min, r_max, skin_rounding(L.maxCoeff(), skin, r_max));
  if (!(budget > 0)) return false;
  // q1 >= q2: the two largest squared displacements since the build, at the current scale.
  S q1 = 0, q2 = 0;
  const auto& x = s.particles.position;
  for (std::size_t i = 0; i < x.size(); ++i) {
    Vec3<S> d;
    for (int k = 0; k < 3; ++k) {
      S du = S(x[i][k]) * inverse_L[k] - fraction_at_build_[i][k];
      if (du > S(1) / 2) du -= 1;  // nearest image: the particle crossed the boundary
      else if (du < -S(1) / 2) du += 1;
      d[k] = du * L[k];
    }
    const S q = d.squaredNorm();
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

// Compiled once per precision, in app/model_free_<precision>.cpp (docs/building.md).
#define VERIDEM_CELL_LIST(how, T) how template class CellList<T>;
VERIDEM_FOR_EACH_PRECISION(VERIDEM_CELL_LIST, extern)

}  // namespace veridem
