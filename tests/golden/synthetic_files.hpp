// Synthetic golden and candidate files (docs/golden-format.md) with only
// what a test varies spelled out: cases, their quantities and tolerances.
#pragma once

#include "h5_writer.hpp"

#include <map>
#include <string>
#include <vector>

namespace veridem_golden::test {

struct Values {
  std::vector<double> values;
  std::vector<hsize_t> shape;  // empty: a scalar
};

struct Quantity {
  std::string name;
  Values value;
  double tolerance_abs = 0, tolerance_rel = 0;
  std::string scheme = "any", comparison = "elementwise";
  Values expansion;  // value_expansion when it has values
};

struct SyntheticCase {
  std::string id;
  std::vector<Quantity> quantities;
};

// A golden file of family "collisions" (kind "collision"), two particles per case.
inline void write_golden(const std::string& path, const std::vector<SyntheticCase>& cases) {
  const H5Writer w(path);
  w.string_attribute("/", "schema", "veridem-golden");
  w.int64_attribute("/", "schema_version", {1, 0});
  w.string_attribute("/", "family", "collisions");
  w.string_attribute("/", "header", "synthetic test file");
  w.string_attribute("/", "generator", "tests/golden");
  w.group("/conventions");
  w.string_attribute("/conventions", "units", "SI");
  w.group("/flags");
  w.string_attribute("/flags", "synthetic", "a test case");
  for (const auto& c : cases) {
    const std::string g = "/cases/" + c.id;
    w.group(g);
    w.string_attribute(g, "comment", "synthetic case " + c.id);
    w.string_attribute(g, "flags", "synthetic");
    w.string_attribute(g, "kind", "collision");
    w.string_dataset(g + "/input/scene", "[particles]\ncount = 2\n");
    w.float64_dataset(g + "/input/parameters/k", {1e5}, {});
    w.string_attribute(g + "/input/parameters/k", "units", "N/m");
    w.string_attribute(g + "/input/parameters/k", "decimal", "1e5");
    w.string_dataset(g + "/input/parameters/contact_end", "overlap");
    const std::string all = g + "/input/particles/all";
    w.group(all + "/box");
    w.int64_attribute(all + "/box", "dimension", {3});
    w.string_attribute(all + "/box", "boundary", "periodic periodic periodic");
    w.float64_dataset(all + "/box/edges", {1, 1, 1}, {3});
    w.int64_dataset(all + "/id", {0, 1}, {2});
    w.float64_dataset(all + "/position", {0.2, 0.5, 0.5, 0.8, 0.5, 0.5}, {2, 3});
    w.float64_dataset(all + "/velocity", {1, 0, 0, -1, 0, 0}, {2, 3});
    w.float64_dataset(all + "/radius", {0.1, 0.1}, {2});
    w.float64_dataset(all + "/mass", {1e-3, 1e-3}, {2});
    w.group(g + "/expected");
    for (const auto& q : c.quantities) {
      const std::string e = g + "/expected/" + q.name;
      w.float64_dataset(e + "/value", q.value.values, q.value.shape);
      if (!q.expansion.values.empty()) w.float64_dataset(e + "/value_expansion", q.expansion.values, q.expansion.shape);
      for (const auto& [name, text] : std::map<std::string, std::string>{{"units", "1"},
                                                                        {"convention", "none"},
                                                                        {"oracle", "synthetic"},
                                                                        {"scheme", q.scheme},
                                                                        {"comparison", q.comparison},
                                                                        {"horizon", "stepwise"},
                                                                        {"tolerance_reason", "synthetic"},
                                                                        {"precision", "double"}})
        w.string_attribute(e, name, text);
      w.float64_attribute(e, "tolerance_abs", q.tolerance_abs);
      w.float64_attribute(e, "tolerance_rel", q.tolerance_rel);
    }
  }
}

// case id → quantity → value.
using CandidateValues = std::map<std::string, std::map<std::string, Values>>;

inline void write_candidate(const std::string& path, const std::string& scheme, const CandidateValues& cases) {
  const H5Writer w(path);
  w.string_attribute("/", "format", "veridem-candidate");
  w.int64_attribute("/", "format_version", {1, 0});
  w.string_attribute("/", "code", "test code 1.0");
  w.string_attribute("/", "scheme", scheme);
  w.group("/cases");
  for (const auto& [id, quantities] : cases) {
    w.group("/cases/" + id);
    for (const auto& [name, v] : quantities) w.float64_dataset("/cases/" + id + "/" + name, v.values, v.shape);
  }
}

}  // namespace veridem_golden::test
