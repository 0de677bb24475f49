// Golden files (schema veridem-golden 1.x, docs/golden-format.md): the
// cases, their inputs and their expected quantities, read and validated.
// Any departure from the schema is a std::runtime_error naming the file and
// the object.
#pragma once

#include "veridem_golden/hdf5_reader.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <span>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

namespace veridem_golden {

// One expected result: /cases/<id>/expected/<quantity>.
struct Expected {
  std::string quantity;
  Array value;
  // value_expansion: value's shape plus a trailing axis of K float64 terms
  // whose exact sum is the value (docs/output-format.md, "Exact values").
  std::optional<Array> expansion;
  std::string units, convention, oracle, scheme, comparison, horizon, tolerance_reason, precision;
  double tolerance_abs = 0, tolerance_rel = 0;

  // The terms of element `flat` (row-major): the expansion's, else the value alone.
  std::span<const double> terms(std::size_t flat) const {
    if (!expansion) return {value.values.data() + flat, 1};
    const std::size_t k = expansion->shape.back();
    return {expansion->values.data() + flat * k, k};
  }
  // Element `flat` summed as long double, smallest term first.
  long double exact(std::size_t flat) const {
    const std::span<const double> t = terms(flat);
    long double sum = 0;
    for (std::size_t k = t.size(); k-- > 0;) sum += t[k];
    return sum;
  }
};

// /cases/<id>/input/parameters/<name>: a float64 with its units and the
// decimal text veridem read, or a string (contact_end).
struct Parameter {
  std::string name;
  std::optional<double> number;
  std::string text;           // string parameters
  std::string units, decimal;  // float64 parameters
};

// /cases/<id>/input/particles/all: the initial state.
struct Particles {
  std::array<double, 3> edges{};
  std::vector<std::string> boundary;  // one per axis
  std::vector<std::int64_t> id;       // 0 … N−1
  Array position, velocity;           // [N, 3]
  std::vector<double> radius, mass;   // [N]
  std::size_t count() const { return id.size(); }
};

struct Input {
  std::string scene;                  // TOML that reproduces the case (veridem run)
  std::vector<Parameter> parameters;  // sorted by name
  Particles particles;
};

struct Case {
  std::string id, comment, kind;
  std::vector<std::string> flags;
  Input input;
  std::vector<Expected> expected;  // sorted by quantity

  const Expected* find(std::string_view quantity) const {
    for (const auto& e : expected)
      if (e.quantity == quantity) return &e;
    return nullptr;
  }
};

struct GoldenFile {
  std::string path, family, header, generator;
  std::array<std::int64_t, 2> schema_version{};
  std::map<std::string, std::string> conventions, flags;  // name → meaning
  std::vector<Case> cases;                                  // sorted by id

  const Case* find(std::string_view id) const {
    for (const auto& c : cases)
      if (c.id == id) return &c;
    return nullptr;
  }
};

namespace detail {

inline std::vector<std::string> split_words(const std::string& text) {
  std::istringstream in(text);
  std::vector<std::string> words;
  for (std::string w; in >> w;) words.push_back(w);
  return words;
}

inline std::string one_of(const hdf5::File& f, const std::string& object, const std::string& name,
                          std::initializer_list<std::string_view> allowed) {
  std::string value = f.string_attribute(object, name);
  for (const auto a : allowed)
    if (value == a) return value;
  std::string list;
  for (const auto a : allowed) list += (list.empty() ? "\"" : ", \"") + std::string(a) + "\"";
  throw f.error(object + " attribute " + name, "is \"" + value + "\", expected one of " + list);
}

// "schema_version"/"format_version": int64[2] whose major is 1.
inline std::array<std::int64_t, 2> version_1(const hdf5::File& f, const std::string& name) {
  const std::vector<std::int64_t> v = f.integer_attribute("/", name);
  if (v.size() != 2) throw f.error("/ attribute " + name, "has " + std::to_string(v.size()) + " elements, expected 2");
  if (v[0] != 1)
    throw f.error("/ attribute " + name, "is [" + std::to_string(v[0]) + ", " + std::to_string(v[1]) + "]; this reader reads version 1.x");
  return {v[0], v[1]};
}

// Every attribute of a group, each a string.
inline std::map<std::string, std::string> string_attributes(const hdf5::File& f, const std::string& group) {
  if (f.kind(group) != hdf5::File::Kind::group) throw f.error(group, "missing or not a group");
  std::map<std::string, std::string> out;
  for (const auto& name : f.attribute_names(group)) out[name] = f.string_attribute(group, name);
  return out;
}

inline bool all_finite(const Array& a) {
  for (const double v : a.values)
    if (!std::isfinite(v)) return false;
  return true;
}

inline double tolerance(const hdf5::File& f, const std::string& object, const std::string& name) {
  const double t = f.float64_attribute(object, name);
  if (!(t >= 0) || !std::isfinite(t)) throw f.error(object + " attribute " + name, "is " + number_text(t) + ", expected a finite value ≥ 0");
  return t;
}

inline Expected read_expected(const hdf5::File& f, const std::string& group, const std::string& quantity) {
  Expected e;
  e.quantity = quantity;
  const std::string value_path = hdf5::child_path(group, "value");
  e.value = f.float64_dataset(value_path);
  if (!all_finite(e.value)) throw f.error(value_path, "holds a value that is not finite");
  const std::string expansion_path = hdf5::child_path(group, "value_expansion");
  if (f.kind(expansion_path) != hdf5::File::Kind::missing) {
    Array x = f.float64_dataset(expansion_path);
    std::vector<std::size_t> expected_shape = e.value.shape;
    expected_shape.push_back(x.shape.empty() ? 0 : x.shape.back());
    if (x.shape != expected_shape || x.shape.back() == 0)
      throw f.error(expansion_path, "has shape " + shape_text(x.shape) + "; the value's shape " + shape_text(e.value.shape) +
                                        " plus an axis of terms was expected");
    if (!all_finite(x)) throw f.error(expansion_path, "holds a term that is not finite");
    const std::size_t k = x.shape.back();
    for (std::size_t i = 0; i < e.value.size(); ++i)
      if (x.values[i * k] != e.value.values[i])
        throw f.error(expansion_path, "first term of element " + std::to_string(i) + " differs from the value (it must be the value)");
    e.expansion = std::move(x);
  }
  e.units = f.string_attribute(group, "units");
  e.convention = f.string_attribute(group, "convention");
  e.oracle = f.string_attribute(group, "oracle");
  e.scheme = f.one_line_attribute(group, "scheme");  // printed in a skip line ("scheme …; the candidate's is …")
  e.comparison = one_of(f, group, "comparison", {"elementwise", "rows-unordered"});
  e.horizon = one_of(f, group, "horizon", {"stepwise", "statistic"});
  e.tolerance_abs = tolerance(f, group, "tolerance_abs");
  e.tolerance_rel = tolerance(f, group, "tolerance_rel");
  e.tolerance_reason = f.string_attribute(group, "tolerance_reason");
  e.precision = f.string_attribute(group, "precision");
  if (e.comparison == "rows-unordered" && e.value.rank() == 0)
    throw f.error(group, "compares rows-unordered but its value is a scalar");
  return e;
}

inline Parameter read_parameter(const hdf5::File& f, const std::string& dataset, const std::string& name) {
  Parameter p;
  p.name = name;
  if (f.type_class(dataset) == H5T_STRING) {
    p.text = f.string_dataset(dataset);
    return p;
  }
  const Array a = f.float64_dataset(dataset);
  if (a.rank() != 0) throw f.error(dataset, "has shape " + shape_text(a.shape) + ", expected a scalar");
  p.number = a.values.front();
  p.units = f.string_attribute(dataset, "units");
  p.decimal = f.string_attribute(dataset, "decimal");
  return p;
}

inline Array rows_of_3(const hdf5::File& f, const std::string& dataset, std::size_t n) {
  Array a = f.float64_dataset(dataset);
  if (a.shape != std::vector<std::size_t>{n, 3}) throw f.error(dataset, "has shape " + shape_text(a.shape) + ", expected " + shape_text({n, 3}));
  return a;
}

inline std::vector<double> vector_of(const hdf5::File& f, const std::string& dataset, std::size_t n) {
  Array a = f.float64_dataset(dataset);
  if (a.shape != std::vector<std::size_t>{n}) throw f.error(dataset, "has shape " + shape_text(a.shape) + ", expected " + shape_text({n}));
  return std::move(a.values);
}

inline Particles read_particles(const hdf5::File& f, const std::string& all) {
  Particles p;
  const std::string box = hdf5::child_path(all, "box");
  const std::vector<std::int64_t> dimension = f.integer_attribute(box, "dimension");
  if (dimension != std::vector<std::int64_t>{3}) throw f.error(box + " attribute dimension", "is not 3");
  p.boundary = f.string_list_attribute(box, "boundary");
  if (p.boundary.size() == 1) p.boundary = split_words(p.boundary.front());
  if (p.boundary.size() != 3) throw f.error(box + " attribute boundary", "does not name one boundary per axis");
  const std::vector<double> edges = vector_of(f, hdf5::child_path(box, "edges"), 3);
  std::copy(edges.begin(), edges.end(), p.edges.begin());
  const std::string id_path = hdf5::child_path(all, "id");
  hdf5::IntegerArray id = f.int64_dataset(id_path);
  if (id.shape.size() != 1) throw f.error(id_path, "has shape " + shape_text(id.shape) + ", expected (N,)");
  for (std::size_t i = 0; i < id.values.size(); ++i)
    if (id.values[i] != static_cast<std::int64_t>(i)) throw f.error(id_path, "is not 0 … N−1 in order (element " + std::to_string(i) + ")");
  p.id = std::move(id.values);
  const std::size_t n = p.id.size();
  p.position = rows_of_3(f, hdf5::child_path(all, "position"), n);
  p.velocity = rows_of_3(f, hdf5::child_path(all, "velocity"), n);
  p.radius = vector_of(f, hdf5::child_path(all, "radius"), n);
  p.mass = vector_of(f, hdf5::child_path(all, "mass"), n);
  return p;
}

inline Input read_input(const hdf5::File& f, const std::string& input) {
  Input in;
  in.scene = f.string_dataset(hdf5::child_path(input, "scene"));
  const std::string parameters = hdf5::child_path(input, "parameters");
  for (const auto& name : f.children(parameters))
    in.parameters.push_back(read_parameter(f, hdf5::child_path(parameters, name), name));
  in.particles = read_particles(f, hdf5::child_path(input, "particles/all"));
  return in;
}

// docs/golden-format.md, "Families, cases and quantities": a family's file holds one kind of case.
inline std::string kind_of_family(const hdf5::File& f, const std::string& family) {
  static const std::map<std::string, std::string> kinds = {{"collisions", "collision"},    {"energy", "energy"},
                                                           {"packings", "packing"},        {"lattices", "lattice_moduli"},
                                                           {"moduli", "packing_moduli"},   {"protocol", "protocol"}};
  const auto at = kinds.find(family);
  if (at == kinds.end()) throw f.error("/ attribute family", "is \"" + family + "\", not a family docs/golden-format.md names");
  return at->second;
}

inline Case read_case(const hdf5::File& f, const std::string& group, const std::string& id, const std::string& kind,
                      const std::map<std::string, std::string>& flags) {
  if (f.kind(group) != hdf5::File::Kind::group) throw f.error(group, "is not a group");
  Case c;
  c.id = id;
  c.comment = f.string_attribute(group, "comment");
  c.kind = f.string_attribute(group, "kind");
  if (c.kind != kind) throw f.error(group + " attribute kind", "is \"" + c.kind + "\"; this family's cases are \"" + kind + "\"");
  c.flags = split_words(f.string_attribute(group, "flags"));
  for (const auto& flag : c.flags)
    if (!flags.count(flag)) throw f.error(group + " attribute flags", "names flag \"" + flag + "\", which /flags does not list");
  c.input = read_input(f, hdf5::child_path(group, "input"));
  const std::string expected = hdf5::child_path(group, "expected");
  for (const auto& quantity : f.children(expected)) {
    const std::string q = hdf5::child_path(expected, quantity);
    if (f.kind(q) != hdf5::File::Kind::group) throw f.error(q, "is not a group");
    c.expected.push_back(read_expected(f, q, quantity));
  }
  if (c.expected.empty()) throw f.error(expected, "holds no expected quantity");
  return c;
}

}  // namespace detail

// Reads and validates one golden file.
inline GoldenFile load_golden(const std::string& path) {
  const hdf5::File f(path);
  GoldenFile g;
  g.path = path;
  const std::string schema = f.string_attribute("/", "schema");
  if (schema != "veridem-golden") throw f.error("/ attribute schema", "is \"" + schema + "\", expected \"veridem-golden\"");
  g.schema_version = detail::version_1(f, "schema_version");
  g.family = f.string_attribute("/", "family");
  g.header = f.string_attribute("/", "header");
  g.generator = f.string_attribute("/", "generator");
  g.conventions = detail::string_attributes(f, "/conventions");
  g.flags = detail::string_attributes(f, "/flags");
  const std::string kind = detail::kind_of_family(f, g.family);
  for (const auto& id : f.children("/cases")) g.cases.push_back(detail::read_case(f, "/cases/" + id, id, kind, g.flags));
  if (g.cases.empty()) throw f.error("/cases", "holds no case");
  return g;
}

// Every *.h5 in `directory`, sorted by file name.  Throws when there is none
// or when a flag or convention means different things in two files.
inline std::vector<GoldenFile> load_golden_directory(const std::string& directory) {
  std::error_code ec;
  if (!std::filesystem::is_directory(directory, ec)) throw std::runtime_error(directory + ": no such directory");
  std::vector<std::string> paths;
  for (const auto& entry : std::filesystem::directory_iterator(directory, ec))
    if (entry.path().extension() == ".h5") paths.push_back(entry.path().string());
  if (ec) throw std::runtime_error(directory + ": cannot list the directory (" + ec.message() + ")");
  if (paths.empty()) throw std::runtime_error(directory + ": no golden files (*.h5)");
  std::sort(paths.begin(), paths.end());
  std::vector<GoldenFile> files;
  std::map<std::string, std::string> flags, conventions;  // a name means the same in every file
  const auto agree = [](std::map<std::string, std::string>& seen, const GoldenFile& g, const std::map<std::string, std::string>& names,
                        const std::string& group) {
    for (const auto& [name, meaning] : names)
      if (seen.emplace(name, meaning).first->second != meaning)
        throw std::runtime_error(g.path + ": " + group + " attribute " + name + ": differs from an earlier file's");
  };
  for (const auto& path : paths) {
    files.push_back(load_golden(path));
    agree(flags, files.back(), files.back().flags, "/flags");
    agree(conventions, files.back(), files.back().conventions, "/conventions");
  }
  return files;
}

}  // namespace veridem_golden
