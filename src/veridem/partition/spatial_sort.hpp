// Sorting the particles in space ([pair_search] sort_every, docs/model.md,
// "Sorting in space").
//
// A packing made from a random gas stores its particles in random order,
// so a particle's contact partners lie anywhere in memory and, once the
// arrays outgrow the caches, every partner is a cache miss: the cost per
// particle-step then grows with N (docs/performance.md, "Scaling").  Every
// `every` steps the particles are stored again in the Z-order (Morton
// order) of cells about r_max wide, in which cells near in space are near
// in the order; ties keep the current order, so the sort is deterministic.
// Each particle keeps its id (space/particles.hpp) and files list particles
// by id, so sorting changes no output's layout.  It does change the order
// in which the forces on a particle are summed, and so the rounding of a
// run: a run that sorts is another realisation of the same scene than one
// that does not, as deterministic as any.
//
// The schedule is a step count, not the neighbour list's rebuilds, so that
// a run resumed from a checkpoint (which keeps the count and the ids) sorts
// at the same steps as one never interrupted.  Buffers are kept: only the
// first sort allocates.
#pragma once

#include "veridem/partition/cell_list.hpp"
#include "veridem/space/particles.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <utility>
#include <vector>

namespace veridem {

namespace detail {
// Spreads the low 21 bits of v to every third bit (bit b to bit 3b).
inline std::uint64_t spread_bits(std::uint64_t v) {
  v &= 0x1fffff;
  v = (v | v << 32) & 0x1f00000000ffffULL;
  v = (v | v << 16) & 0x1f0000ff0000ffULL;
  v = (v | v << 8) & 0x100f00f00f00f00fULL;
  v = (v | v << 4) & 0x10c30c30c30c30c3ULL;
  v = (v | v << 2) & 0x1249249249249249ULL;
  return v;
}
// The Z-order code of cell (cx, cy, cz): their bits interleaved.
inline std::uint64_t morton_code(std::uint64_t cx, std::uint64_t cy, std::uint64_t cz) {
  return spread_bits(cx) | spread_bits(cy) << 1 | spread_bits(cz) << 2;
}
}  // namespace detail

template <class T> class SpatialSort {
 public:
  // 0: never sort.
  void set_every(std::size_t steps) { every_ = steps; }
  std::size_t every() const { return every_; }
  // Steps since the last sort (kept by checkpoints).
  std::size_t steps_since() const { return since_; }
  void set_steps_since(std::size_t steps) { since_ = steps; }

  // Counts one step; true when the particles are due to be sorted.
  bool count_step() {
    if (every_ == 0 || ++since_ < every_) return false;
    since_ = 0;
    return true;
  }

  // Stores the particles of s, and `force` with them, in the Z-order of
  // cells at least `cell_width` wide (fewer than 2^21 per edge).
  void sort(System<T>& s, std::vector<Vec3<T>>& force, double cell_width) {
    Particles<T>& p = s.particles;
    const std::size_t n = p.size();
    if (p.id.empty()) {
      p.id.resize(n);
      std::iota(p.id.begin(), p.id.end(), std::size_t{0});
    }
    const Vec3<T> L = s.box.edges();
    std::array<double, 3> cells;
    for (int k = 0; k < 3; ++k) cells[k] = std::clamp(std::floor(double(L[k]) / cell_width), 1.0, double(1 << 21) - 1);
    key_.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      std::array<std::uint64_t, 3> c;
      for (int k = 0; k < 3; ++k) {
        // Positions are wrapped into [0, L), so x / L in double is in [0, 1];
        // a NaN (a faulty state, which the run guard stops) goes to cell 0.
        const double cell = std::floor(double(p.position[i][k]) / double(L[k]) * cells[k]);
        c[k] = cell > 0 ? static_cast<std::uint64_t>(std::min(cell, cells[k] - 1)) : 0;
      }
      key_[i] = {detail::morton_code(c[0], c[1], c[2]), i};
    }
    std::sort(key_.begin(), key_.end());
    permute(p.position, vectors_);
    permute(p.velocity, vectors_);
    permute(force, vectors_);
    permute(p.radius, scalars_);
    permute(p.mass, scalars_);
    permute(p.id, ids_);
  }

 private:
  // a[k] <- a[old slot of k]; the scratch keeps a's old buffer for the next array.
  template <class V> void permute(V& a, V& scratch) const {
    scratch.resize(a.size());
    for (std::size_t k = 0; k < key_.size(); ++k) scratch[k] = a[key_[k].second];
    std::swap(a, scratch);
  }

  std::size_t every_ = 0, since_ = 0;
  std::vector<std::pair<std::uint64_t, std::size_t>> key_;  // (Z-order code, current slot), sorted
  std::vector<Vec3<T>> vectors_;
  std::vector<T> scalars_;
  std::vector<std::size_t> ids_;
};

// Sorts s (and `force` with it) into the Z-order of cells r_max + skin/2
// wide, and builds the neighbour list anew: its slots now hold other
// particles.  What a due sort does in every dynamics (the simulation, FIRE).
template <class T>
void sort_and_rebuild(SpatialSort<T>& sort, System<T>& s, std::vector<Vec3<T>>& force, CellList<T>& cells, const T& r_max) {
  sort.sort(s, force, static_cast<double>(r_max + cells.skin() / 2));
  cells.build(s, r_max, cells.skin());
}

}  // namespace veridem
