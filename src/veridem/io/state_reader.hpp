// Reads a run file back (layout: io/run_writer.hpp, docs/output-format.md):
// the stages it holds, the state at the end of one of them, exactly, and the
// scene and precision it was run with.
#pragma once

#include "veridem/io/read_exact.hpp"
#include "veridem/space/particles.hpp"

#include <algorithm>
#include <charconv>
#include <utility>

namespace veridem {

// Opens a file; throws unless its root attribute format is "veridem-run".
inline h5::InputFile open_run_file(const std::string& file) {
  h5::InputFile run(file);
  if (!run.has_attribute("/", "format") || run.read_string_attribute("/", "format") != "veridem-run")
    throw std::runtime_error(file + ": not a veridem run file (root attribute format is not \"veridem-run\")");
  return run;
}

// The stages in the order they ran: by the leading integer of "1_randomise",
// "2_compress", ..., so "10_shear" comes after "9_relax".
inline std::vector<std::string> stage_names(const h5::InputFile& run) {
  std::vector<std::pair<unsigned long, std::string>> numbered;
  for (const std::string& name : run.children("/stages")) {
    unsigned long index = 0;
    const auto [end, status] = std::from_chars(name.data(), name.data() + name.size(), index);
    if (status != std::errc() || end == name.data() + name.size() || *end != '_')
      throw std::runtime_error(run.path() + ": /stages/" + name + " is not named like a stage (\"3_relax\")");
    numbered.emplace_back(index, name);
  }
  std::sort(numbered.begin(), numbered.end());
  std::vector<std::string> names;
  for (auto& [index, name] : numbered) names.push_back(std::move(name));
  return names;
}

inline std::vector<std::string> stage_names(const std::string& file) { return stage_names(open_run_file(file)); }

// The scene file the run was made from, verbatim.
inline std::string read_scene_text(const std::string& file) { return open_run_file(file).read_string("/scene"); }

// The precision the run was made in (root attribute precision).
inline Precision read_precision(const std::string& file) {
  const std::string name = open_run_file(file).read_string_attribute("/", "precision");
  const auto found = std::find(std::begin(precision_names), std::end(precision_names), name);
  if (found == std::end(precision_names))
    throw std::runtime_error(file + ": unknown precision \"" + name + "\" (root attribute precision)");
  return static_cast<Precision>(found - std::begin(precision_names));
}

namespace detail {
template <class T>
std::vector<T> values_of_shape(const h5::InputFile& run, const std::string& dataset, const std::vector<std::size_t>& shape) {
  h5::Array<T> a = read_exact<T>(run, dataset);
  if (a.shape != shape)
    throw std::runtime_error(run.path() + ": " + dataset + " has shape " + shape_text(a.shape) + ", expected " +
                             shape_text(shape));
  return std::move(a.values);
}

template <class T> std::vector<Vec3<T>> vectors(const std::vector<T>& flat) {
  std::vector<Vec3<T>> v;
  v.reserve(flat.size() / 3);
  for (std::size_t i = 0; i + 2 < flat.size(); i += 3) v.emplace_back(flat[i], flat[i + 1], flat[i + 2]);
  return v;
}
}  // namespace detail

// The state write_state (io/run_writer.hpp) wrote into `group`, e.g.
// "/stages/5_shear/state", in precision T (exact when T is the file's
// precision or wider, io/read_exact.hpp).  The box strain rate is not
// stored: the box comes back at rest, as a stage leaves it.
template <class T> System<T> read_state_at(const h5::InputFile& run, const std::string& group) {
  const std::string at = group + "/";
  System<T> s;
  const std::size_t n = run.read_float64(at + "radius").values.size();  // particles, as many as radii
  s.particles.radius = detail::values_of_shape<T>(run, at + "radius", {n});
  s.particles.mass = detail::values_of_shape<T>(run, at + "mass", {n});
  s.particles.position = detail::vectors(detail::values_of_shape<T>(run, at + "position", {n, 3}));
  s.particles.velocity = detail::vectors(detail::values_of_shape<T>(run, at + "velocity", {n, 3}));
  s.box.reference_edges = detail::vectors(detail::values_of_shape<T>(run, at + "box_reference_edges", {3}))[0];
  s.box.strain = detail::vectors(detail::values_of_shape<T>(run, at + "box_strain", {3}))[0];
  s.time = detail::values_of_shape<T>(run, at + "time", {})[0];
  return s;
}

// The state at the end of `stage` (empty: the last stage).
template <class T> System<T> read_state(const h5::InputFile& run, const std::string& stage) {
  const std::vector<std::string> stages = stage_names(run);
  if (stages.empty()) throw std::runtime_error(run.path() + ": no stages in /stages");
  const std::string name = stage.empty() ? stages.back() : stage;
  if (std::find(stages.begin(), stages.end(), name) == stages.end()) {
    std::string present;
    for (const std::string& s : stages) present += (present.empty() ? "" : ", ") + s;
    throw std::runtime_error(run.path() + ": no stage " + name + " (the file has " + present + ")");
  }
  return read_state_at<T>(run, "/stages/" + name + "/state");
}

template <class T> System<T> read_state(const std::string& file, const std::string& stage = "") {
  return read_state<T>(open_run_file(file), stage);
}

// Compiled once per precision, in app/model_free_<precision>.cpp (docs/building.md).
#define VERIDEM_READ_STATE(how, T)                                                    \
  how template System<T> read_state_at<T>(const h5::InputFile&, const std::string&); \
  how template System<T> read_state<T>(const h5::InputFile&, const std::string&);    \
  how template System<T> read_state<T>(const std::string&, const std::string&);
VERIDEM_FOR_EACH_PRECISION(VERIDEM_READ_STATE, extern)

}  // namespace veridem
