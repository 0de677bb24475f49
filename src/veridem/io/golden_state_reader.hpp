// Reads the initial state of a golden case (docs/golden-format.md):
// /cases/<id>/input/particles/all/{position, velocity, radius, mass,
// box/edges}, exactly in any precision (io/read_exact.hpp honours the
// *_expansion datasets).  The box comes back at rest with zero strain and
// the time is 0.  Errors name the file and the object.
#pragma once

#include "veridem/io/read_exact.hpp"
#include "veridem/io/state_reader.hpp"

namespace veridem {

inline h5::InputFile open_golden_file(const std::string& file) {
  h5::InputFile golden(file);
  if (!golden.has_attribute("/", "schema") || golden.read_string_attribute("/", "schema") != "veridem-golden")
    throw std::runtime_error(file + ": not a veridem golden file (root attribute schema is not \"veridem-golden\")");
  return golden;
}

template <class T> System<T> read_golden_state(const h5::InputFile& golden, const std::string& case_id) {
  const std::string group = "/cases/" + case_id;
  if (!golden.exists(group)) throw std::runtime_error(golden.path() + ": no case " + group);
  const std::string at = group + "/input/particles/all/";
  System<T> s;
  const std::size_t n = golden.read_float64(at + "radius").values.size();  // "file: no dataset ..." if missing
  s.particles.radius = detail::values_of_shape<T>(golden, at + "radius", {n});
  s.particles.mass = detail::values_of_shape<T>(golden, at + "mass", {n});
  s.particles.position = detail::vectors(detail::values_of_shape<T>(golden, at + "position", {n, 3}));
  s.particles.velocity = detail::vectors(detail::values_of_shape<T>(golden, at + "velocity", {n, 3}));
  s.box.reference_edges = detail::vectors(detail::values_of_shape<T>(golden, at + "box/edges", {3}))[0];
  return s;
}

template <class T> System<T> read_golden_state(const std::string& file, const std::string& case_id) {
  return read_golden_state<T>(open_golden_file(file), case_id);
}

// Compiled once per precision, in app/model_free_<precision>.cpp (docs/building.md).
#define VERIDEM_READ_GOLDEN_STATE(how, T)                                                     \
  how template System<T> read_golden_state<T>(const h5::InputFile&, const std::string&); \
  how template System<T> read_golden_state<T>(const std::string&, const std::string&);
VERIDEM_FOR_EACH_PRECISION(VERIDEM_READ_GOLDEN_STATE, extern)

}  // namespace veridem
