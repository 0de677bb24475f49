// The pairs the event scheme (integrate/event_rk4.hpp) treats as touching
// during a substep, sorted (i < j, i ascending, then j): the force loop
// walks them in a fixed order, so the forces are deterministic.
#pragma once

#include <algorithm>
#include <cstddef>
#include <utility>
#include <vector>

namespace veridem {

class ContactSet {
 public:
  using Pair = std::pair<std::size_t, std::size_t>;  // i < j

  void clear() { pairs_.clear(); }
  bool contains(const Pair& p) const { return std::binary_search(pairs_.begin(), pairs_.end(), p); }
  // Adds p if absent, removes it if present.
  void toggle(const Pair& p) {
    const auto at = std::lower_bound(pairs_.begin(), pairs_.end(), p);
    if (at != pairs_.end() && *at == p) pairs_.erase(at);
    else pairs_.insert(at, p);
  }
  auto begin() const { return pairs_.begin(); }
  auto end() const { return pairs_.end(); }
  std::size_t size() const { return pairs_.size(); }

 private:
  std::vector<Pair> pairs_;
};

}  // namespace veridem
