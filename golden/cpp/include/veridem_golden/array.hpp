// A float64 array as the golden format stores it: values in row-major order
// and a shape (empty for a scalar).  docs/golden-format.md.
#pragma once

#include <charconv>
#include <cstddef>
#include <string>
#include <vector>

namespace veridem_golden {

struct Array {
  std::vector<double> values;
  std::vector<std::size_t> shape;
  std::string narrow_type;  // a candidate's float type when narrower than float64 ("float (32-bit)"), else ""

  std::size_t size() const { return values.size(); }
  std::size_t rank() const { return shape.size(); }
};

// "()" for a scalar, "(3, 3)" for a 3×3 tensor.
inline std::string shape_text(const std::vector<std::size_t>& shape) {
  std::string text = "(";
  for (std::size_t k = 0; k < shape.size(); ++k) text += (k ? ", " : "") + std::to_string(shape[k]);
  return text + (shape.size() == 1 ? ",)" : ")");
}

// The shortest text that reads back as the same double ("0.8", "1e-06", "nan").
inline std::string number_text(double v) {
  char text[32];
  return {text, std::to_chars(text, text + sizeof text, v).ptr};
}

// The multi-index of the flat (row-major) position `flat` in an array of `shape`.
inline std::vector<std::size_t> unravel(std::size_t flat, const std::vector<std::size_t>& shape) {
  std::vector<std::size_t> index(shape.size());
  for (std::size_t k = shape.size(); k-- > 0;) {
    index[k] = flat % shape[k];
    flat /= shape[k];
  }
  return index;
}

}  // namespace veridem_golden
