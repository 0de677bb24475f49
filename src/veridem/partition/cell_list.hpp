// Cell-list neighbour search, exact for any cuboid box.
//
// The box is cut into n_d = floor(L_d / (2 r_max)) cells per direction (at
// least one), so a cell is never narrower than the largest contact distance
// and every contact partner of a particle lies in its own or an adjacent
// cell.  With fewer than three cells along an edge the periodic neighbours
// -1 and +1 are the same cell (or the cell itself): the stencil is
// de-duplicated, so no pair is visited twice.  Cells are rebuilt on every
// call, so a strongly deformed box needs no special care.
#pragma once

#include "veridem/space/particles.hpp"

#include <algorithm>
#include <array>
#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

namespace veridem {

template <class T> class CellList {
 public:
  // Bins the particles of s; r_max is the largest radius.
  void build(const System<T>& s, const T& r_max) {
    using std::floor;
    const Vec3<T> L = s.box.edges();
    for (int k = 0; k < 3; ++k) {
      if (!(L[k] > 4 * r_max))
        throw std::runtime_error("box edge " + std::to_string(k) + " (" + to_decimal(L[k]) +
                                 " m) is no longer than twice the largest contact distance 4 r_max = " +
                                 to_decimal(T(4 * r_max)) + " m: minimum images would be ambiguous; use more particles");
      const T fit = floor(L[k] / (2 * r_max));
      cells_[k] = std::max(1, static_cast<int>(fit));
    }
    const int total = cells_[0] * cells_[1] * cells_[2];
    first_.assign(total + 1, 0);
    cell_of_.resize(s.particles.size());
    for (std::size_t i = 0; i < s.particles.size(); ++i) {
      cell_of_[i] = cell_index(s.particles.position[i], L);
      ++first_[cell_of_[i] + 1];
    }
    for (int c = 0; c < total; ++c) first_[c + 1] += first_[c];
    members_.resize(s.particles.size());
    std::vector<std::size_t> fill(first_.begin(), first_.end() - 1);
    for (std::size_t i = 0; i < s.particles.size(); ++i) members_[fill[cell_of_[i]]++] = i;
    stencil_.resize(total);
    for (int c = 0; c < total; ++c) stencil_[c] = neighbour_cells(coordinates(c));
  }

  // Calls visit(i, j, l) for every overlapping pair i < j (same contract as
  // for_each_overlapping_pair_all_pairs), in a deterministic order: each
  // unordered pair of adjacent cells (c, c') with c <= c' is visited once.
  template <class Visit> void for_each_overlapping_pair(const System<T>& s, Visit&& visit) const {
    const Vec3<T> L = s.box.edges();
    const auto& x = s.particles.position;
    const auto& r = s.particles.radius;
    auto check = [&](std::size_t a, std::size_t b) {
      const std::size_t i = std::min(a, b), j = std::max(a, b);
      const Vec3<T> l = minimum_image(x[i], x[j], L);
      const T reach = r[i] + r[j];
      if (l.squaredNorm() < reach * reach) visit(i, j, l);
    };
    for (int c = 0; c + 1 < static_cast<int>(first_.size()); ++c) {
      const Stencil& stencil = stencil_[c];
      for (int n = 0; n < stencil.size; ++n) {
        const int other = stencil.cells[n];
        if (other < c) continue;
        for (std::size_t m = first_[c]; m < first_[c + 1]; ++m) {
          const std::size_t begin = other == c ? m + 1 : first_[other];
          for (std::size_t o = begin; o < first_[other + 1]; ++o) check(members_[m], members_[o]);
        }
      }
    }
  }

  std::array<int, 3> cells_per_edge() const { return cells_; }

 private:
  int cell_index(const Vec3<T>& x, const Vec3<T>& L) const {
    using std::floor;
    std::array<int, 3> c;
    for (int k = 0; k < 3; ++k) {
      c[k] = static_cast<int>(floor(x[k] / L[k] * cells_[k]));
      c[k] = std::clamp(c[k], 0, cells_[k] - 1);  // x == L after rounding lands in the last cell
    }
    return (c[2] * cells_[1] + c[1]) * cells_[0] + c[0];
  }

  std::array<int, 3> coordinates(int index) const {
    return {index % cells_[0], (index / cells_[0]) % cells_[1], index / (cells_[0] * cells_[1])};
  }

  struct Stencil {
    std::array<int, 27> cells;
    int size;
  };

  // The distinct cells adjacent to home (periodically, home included), sorted.
  Stencil neighbour_cells(const std::array<int, 3>& home) const {
    Stencil st;
    auto& out = st.cells;
    int n = 0;
    for (int dz = -1; dz <= 1; ++dz)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          const int cx = (home[0] + dx + cells_[0]) % cells_[0];
          const int cy = (home[1] + dy + cells_[1]) % cells_[1];
          const int cz = (home[2] + dz + cells_[2]) % cells_[2];
          out[n++] = (cz * cells_[1] + cy) * cells_[0] + cx;
        }
    std::sort(out.begin(), out.begin() + n);
    st.size = static_cast<int>(std::unique(out.begin(), out.begin() + n) - out.begin());
    return st;
  }

  std::array<int, 3> cells_{1, 1, 1};
  std::vector<int> cell_of_;
  std::vector<std::size_t> first_;   // members of cell c: members_[first_[c] .. first_[c+1])
  std::vector<std::size_t> members_;
  std::vector<Stencil> stencil_;  // per cell
};

}  // namespace veridem
