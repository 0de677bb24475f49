// When a contact ends (docs/model.md "Contact end").
//
//   EndAtZeroOverlap  (default, the paper's model): a pair interacts while
//                     delta > 0; near the end the dashpot can make the force
//                     tensile (attractive).
//   EndAtZeroForce    (Schwager & Poeschel 2007): the force is never tensile,
//                     f = max(0, k delta + gamma d delta/dt); the contact ends
//                     when it reaches zero.
#pragma once

#include <string_view>

namespace veridem {

struct EndAtZeroOverlap {
  static constexpr std::string_view name = "overlap";
  template <class T> static T apply(const T& f) { return f; }
};

struct EndAtZeroForce {
  static constexpr std::string_view name = "force";
  template <class T> static T apply(const T& f) { return f > 0 ? f : T(0); }
};

}  // namespace veridem
