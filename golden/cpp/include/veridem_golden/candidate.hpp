// Candidate files (format veridem-candidate 1.x, docs/golden-format.md): the
// values another code computed, by case id and quantity.
#pragma once

#include "veridem_golden/hdf5_reader.hpp"

#include <array>
#include <cstdint>
#include <map>
#include <string>

namespace veridem_golden {

struct Candidate {
  std::string path, code, scheme;
  std::array<std::int64_t, 2> format_version{};
  // case id → quantity → value; a case may be present with no quantity.
  std::map<std::string, std::map<std::string, Array>> cases;
};

// Reads and validates one candidate file; its values may be anything
// (NaN included: the checker judges them), but each must be a dataset of
// floats or integers (read as float64, as the Python module does).
inline Candidate load_candidate(const std::string& path) {
  const hdf5::File f(path);
  Candidate c;
  c.path = path;
  const std::string format = f.string_attribute("/", "format");
  if (format != "veridem-candidate") throw f.error("/ attribute format", "is \"" + format + "\", expected \"veridem-candidate\"");
  const std::vector<std::int64_t> version = f.integer_attribute("/", "format_version");
  if (version.size() != 2 || version[0] != 1) throw f.error("/ attribute format_version", "is not [1, minor]; this reader reads version 1.x");
  c.format_version = {version[0], version[1]};
  c.code = f.one_line_attribute("/", "code");  // both printed in the report's first line
  c.scheme = f.one_line_attribute("/", "scheme");
  for (const auto& id : f.children("/cases")) {
    const std::string group = "/cases/" + id;
    if (f.kind(group) != hdf5::File::Kind::group) throw f.error(group, "is not a group (a case holds one dataset per quantity)");
    auto& quantities = c.cases[id];
    for (const auto& quantity : f.children(group)) quantities[quantity] = f.real_dataset(hdf5::child_path(group, quantity));
  }
  return c;
}

}  // namespace veridem_golden
