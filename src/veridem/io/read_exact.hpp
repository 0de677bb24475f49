// Reads back, in any precision T, the values write_exact stored
// (io/exact_values.hpp, docs/output-format.md "Reading a state back").
//
//   T double or narrower: dataset NAME, the nearest float64 of each value;
//   T wider: NAME_expansion, its terms summed smallest first in T; NAME when
//            the file has no expansion (it was written in float or double).
//
// A file written in T or a narrower precision reads back exactly, bit for
// bit: every partial sum of an expansion is a value of the writing precision.
// A file written in a wider precision rounds each value: to nearest into
// double (NAME is the nearest float64), through double into float (so twice),
// within one ulp into long double or float128.
#pragma once

#include "veridem/io/exact_values.hpp"

#include <string>

namespace veridem {

namespace detail {
inline std::string shape_text(const std::vector<std::size_t>& shape) {
  std::string text = "(";
  for (std::size_t k = 0; k < shape.size(); ++k) text += (k ? ", " : "") + std::to_string(shape[k]);
  return text + ")";
}
}  // namespace detail

template <class T> h5::Array<T> read_exact(const h5::InputFile& file, const std::string& dataset) {
  const h5::Array<double> nearest = file.read_float64(dataset);
  h5::Array<T> out{{}, nearest.shape};
  out.values.reserve(nearest.values.size());
  const std::string expansion_name = dataset + "_expansion";
  if (expansion_terms<T>() == 1 || !file.exists(expansion_name)) {
    for (double x : nearest.values) out.values.push_back(T(x));
    return out;
  }
  const h5::Array<double> terms = file.read_float64(expansion_name);
  std::vector<std::size_t> value_shape = terms.shape;
  if (!value_shape.empty()) value_shape.pop_back();
  if (terms.shape.empty() || terms.shape.back() == 0 || value_shape != nearest.shape)
    throw std::runtime_error(file.path() + ": " + expansion_name + " has shape " + detail::shape_text(terms.shape) +
                             ", expected " + detail::shape_text(nearest.shape) + " plus a trailing axis of terms");
  const std::size_t k = terms.shape.back();
  for (std::size_t i = 0; i < nearest.values.size(); ++i) {
    const double* t = &terms.values[i * k];
    T sum = 0;
    for (std::size_t j = k; j-- > 0;) sum += T(t[j]);
    // -0 expands to (-0, +0, ...), whose sum is +0: a zero keeps the sign of its leading term.
    out.values.push_back(sum == 0 ? T(t[0]) : sum);
  }
  return out;
}

}  // namespace veridem
