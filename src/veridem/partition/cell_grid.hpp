// The cells that the neighbour list is built from (partition/cell_list.hpp).
//
// The box is cut into n_d = floor(L_d / w) cells per direction (at least
// one), w the search width, so a cell is never narrower than w and every
// pair closer than w lies in the same or in adjacent cells.  With fewer than
// three cells along an edge the periodic neighbours -1 and +1 are the same
// cell (or the cell itself): the stencil is de-duplicated, so no pair is
// visited twice.  Stencils depend only on the cell counts and are kept until
// the counts change; every buffer is reused and the per-cell ones have room
// for the most cells the box's volume holds, so a rebuild allocates nothing
// once the particle count is fixed, unless the box grew in volume.
#pragma once

#include "veridem/space/particles.hpp"

#include <algorithm>
#include <array>
#include <cstddef>
#include <vector>

namespace veridem {

template <class T> class CellGrid {
 public:
  // Bins the particles of s into cells at least `width` wide.
  void bin(const System<T>& s, const T& width);

  // Calls visit(a, b) once for every unordered pair of particles in the same
  // or adjacent cells, in a deterministic order (cells in index order).
  template <class Visit> void for_each_nearby_pair(Visit&& visit) const {
    for (int c = 0; c + 1 < static_cast<int>(first_.size()); ++c) {
      const Stencil& stencil = stencil_[c];
      for (int n = 0; n < stencil.size; ++n) {
        const int other = stencil.cells[n];
        if (other < c) continue;
        for (std::size_t m = first_[c]; m < first_[c + 1]; ++m) {
          const std::size_t begin = other == c ? m + 1 : first_[other];
          for (std::size_t o = begin; o < first_[other + 1]; ++o) visit(members_[m], members_[o]);
        }
      }
    }
  }

 private:
  int cell_index(const Vec3<T>& x, const Vec3<T>& L) const {
    using std::floor;
    std::array<int, 3> c;
    for (int k = 0; k < 3; ++k) {
      c[k] = static_cast<int>(T(floor(x[k] / L[k] * cells_[k])));
      c[k] = std::clamp(c[k], 0, cells_[k] - 1);  // x == L after rounding lands in the last cell
    }
    return (c[2] * cells_[1] + c[1]) * cells_[0] + c[0];
  }

  struct Stencil {
    std::array<int, 27> cells;
    int size;
  };

  // Room for as many cells as the box's volume can hold: n_0 n_1 n_2 <=
  // V / width^3 while every edge is at least `width` wide, so a change of the
  // cell counts at constant volume (pure shear) allocates nothing.
  void reserve_cells(const std::array<int, 3>& cells, const Vec3<T>& L, const T& width);

  // For every cell, the distinct cells adjacent to it (periodically, itself
  // included), sorted.
  void make_stencils();

  std::array<int, 3> cells_{0, 0, 0};  // none yet: the first bin() makes the stencils
  std::vector<int> cell_of_;
  std::vector<std::size_t> first_;  // members of cell c: members_[first_[c] .. first_[c+1])
  std::vector<std::size_t> fill_;   // scratch of bin()
  std::vector<std::size_t> members_;
  std::vector<Stencil> stencil_;    // per cell
};

// The members other files call are defined outside the class, so that a file
// which sees the explicit instantiation declaration below does not compile
// them again.
template <class T> void CellGrid<T>::bin(const System<T>& s, const T& width) {
  using std::floor;
  const Vec3<T> L = s.box.edges();
  std::array<int, 3> cells;
  for (int k = 0; k < 3; ++k) cells[k] = std::max(1, static_cast<int>(T(floor(L[k] / width))));
  reserve_cells(cells, L, width);
  if (cells != cells_) {
    cells_ = cells;
    make_stencils();
  }
  const std::size_t n = s.particles.size();
  first_.assign(stencil_.size() + 1, 0);
  cell_of_.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    cell_of_[i] = cell_index(s.particles.position[i], L);
    ++first_[cell_of_[i] + 1];
  }
  for (std::size_t c = 0; c + 1 < first_.size(); ++c) first_[c + 1] += first_[c];
  fill_.assign(first_.begin(), first_.end() - 1);
  members_.resize(n);
  for (std::size_t i = 0; i < n; ++i) members_[fill_[cell_of_[i]]++] = i;
}

template <class T> void CellGrid<T>::reserve_cells(const std::array<int, 3>& cells, const Vec3<T>& L, const T& width) {
  const T volume_bound = L[0] / width * (L[1] / width) * (L[2] / width);
  const std::size_t most = std::max(static_cast<std::size_t>(cells[0]) * cells[1] * cells[2],
                                    static_cast<std::size_t>(static_cast<double>(volume_bound)));
  if (stencil_.capacity() >= most) return;
  stencil_.reserve(most);
  first_.reserve(most + 1);
  fill_.reserve(most);
}

template <class T> void CellGrid<T>::make_stencils() {
  stencil_.resize(cells_[0] * cells_[1] * cells_[2]);
  for (int c = 0; c < static_cast<int>(stencil_.size()); ++c) {
    const std::array<int, 3> home{c % cells_[0], (c / cells_[0]) % cells_[1], c / (cells_[0] * cells_[1])};
    Stencil& st = stencil_[c];
    int n = 0;
    for (int dz = -1; dz <= 1; ++dz)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          const int cx = (home[0] + dx + cells_[0]) % cells_[0];
          const int cy = (home[1] + dy + cells_[1]) % cells_[1];
          const int cz = (home[2] + dz + cells_[2]) % cells_[2];
          st.cells[n++] = (cz * cells_[1] + cy) * cells_[0] + cx;
        }
    std::sort(st.cells.begin(), st.cells.begin() + n);
    st.size = static_cast<int>(std::unique(st.cells.begin(), st.cells.begin() + n) - st.cells.begin());
  }
}

// Compiled once per precision, in app/model_free_<precision>.cpp (docs/building.md).
#define VERIDEM_CELL_GRID(how, T) how template class CellGrid<T>;
VERIDEM_FOR_EACH_PRECISION(VERIDEM_CELL_GRID, extern)

}  // namespace veridem
