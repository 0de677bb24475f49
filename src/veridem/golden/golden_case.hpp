// One golden case as the generator builds it, before it is written
// (io layout: docs/golden-format.md).  Values are kept exactly, as bin50, so
// that a value computed wider than double (the exact references) is stored
// losslessly next to its nearest double.
#pragma once

#include "veridem/space/particles.hpp"

#include <string>
#include <vector>

namespace veridem::golden {

struct Parameter {
  std::string name;
  double value;         // the double a candidate should use
  std::string decimal;  // the exact decimal text veridem read
  std::string units;
};

struct Expected {
  std::string name;
  std::vector<std::size_t> shape;  // empty: a scalar
  std::vector<bin50> value;        // row-major
  std::string precision = "double";  // "bin50": value_expansion is stored too
  std::string units, convention, oracle;
  std::string scheme = "any";                 // or "velocity-verlet-halfstep"
  std::string comparison = "elementwise";     // or "rows-unordered"
  std::string horizon = "stepwise";           // or "statistic"
  double tolerance_abs = 0, tolerance_rel = 0;
  std::string tolerance_reason;
};

struct Case {
  std::string id, kind, comment;
  std::vector<std::string> flags;
  std::string scene;  // TOML, reproduces the case with `veridem run`
  std::vector<Parameter> parameters;
  std::vector<std::pair<std::string, std::string>> text_parameters;  // e.g. contact_end
  System<double> state;  // input/particles/all
  std::vector<Expected> expected;
};

// A scalar or an array of doubles (or wider values) as an Expected value.
template <class T> std::vector<bin50> exact_values(const std::vector<T>& v) { return {v.begin(), v.end()}; }

}  // namespace veridem::golden

namespace veridem::golden {

// An expected value with its tolerance; the other attributes keep their
// defaults (scheme any, elementwise, stepwise, double).
inline Expected expected(std::string name, std::vector<std::size_t> shape, std::vector<bin50> value, std::string units,
                         std::string oracle, double tolerance_abs, double tolerance_rel, std::string reason) {
  Expected q;
  q.name = std::move(name), q.shape = std::move(shape), q.value = std::move(value), q.units = std::move(units);
  q.oracle = std::move(oracle), q.tolerance_abs = tolerance_abs, q.tolerance_rel = tolerance_rel;
  q.tolerance_reason = std::move(reason);
  return q;
}

}  // namespace veridem::golden
