// Lossless storage of any precision in plain float64 datasets.
//
// A value x of the run's type is written as its nearest double (dataset
// NAME) and, for types wider than double, also as an expansion
// (dataset NAME_expansion, one more trailing axis of K float64 terms):
//     x = t_1 + t_2 + ... + t_K   exactly,   t_1 = round(x), t_{k+1} = round(x - t_1 - ... - t_k),
// K = 2 for long double, 3 for float128, 4 for bin50 (docs/output-format.md).
// Each subtraction is exact, so the terms are too; the writer checks that
// the sum reads back to x.  Any reader can recover x with exact rational
// (e.g. Python fractions.Fraction) summation; no custom HDF5 type is needed.
#pragma once

#include "veridem/io/h5_file.hpp"
#include "veridem/linalg.hpp"

#include <cmath>
#include <stdexcept>
#include <vector>

namespace veridem {

template <class T> constexpr int expansion_terms() {
  constexpr int bits = std::numeric_limits<T>::digits;
  return bits <= 53 ? 1 : (bits + 52) / 53;
}

// A non-finite x (the dump of a run stopped by its guard) is its double
// followed by zeros.
template <class T> std::vector<double> expansion(const T& x) {
  using std::isfinite;
  std::vector<double> terms;
  if (!isfinite(x)) {
    terms.assign(expansion_terms<T>(), 0.0);
    terms[0] = static_cast<double>(x);
    return terms;
  }
  T rest = x;
  for (int k = 0; k < expansion_terms<T>(); ++k) {
    terms.push_back(static_cast<double>(rest));
    rest -= T(terms.back());
  }
  T sum = 0;
  for (auto it = terms.rbegin(); it != terms.rend(); ++it) sum += T(*it);  // smallest first: exact
  if (rest != 0 || sum != x) throw std::runtime_error("exact storage: value does not round-trip through float64 terms");
  return terms;
}

// Writes values (row-major, given shape) exactly; see the header comment.
template <class T>
void write_exact(const h5::Node& group, const std::string& name, const std::vector<T>& values,
                 const std::vector<std::size_t>& shape) {
  std::vector<double> nearest;
  nearest.reserve(values.size());
  for (const T& v : values) nearest.push_back(static_cast<double>(v));
  group.dataset(name, nearest, shape);
  if constexpr (expansion_terms<T>() > 1) {
    std::vector<double> terms;
    for (const T& v : values)
      for (double t : expansion(v)) terms.push_back(t);
    std::vector<std::size_t> expanded = shape;
    expanded.push_back(expansion_terms<T>());
    group.dataset(name + "_expansion", terms, expanded)
        .attribute("meaning", "the exact value of " + name + " is the sum of the float64 terms along the last axis");
  }
}

template <class T> std::vector<T> flatten(const std::vector<Vec3<T>>& v) {
  std::vector<T> flat;
  flat.reserve(3 * v.size());
  for (const auto& x : v) flat.insert(flat.end(), {x.x(), x.y(), x.z()});
  return flat;
}

}  // namespace veridem
