// How much memory a run will need, and refusing one the machine cannot hold
// before anything is allocated (docs/hard-cases.md, "Memory").
//
// The estimate is the measured peak of a run, 392 bytes per particle in
// double (docs/performance.md, "Peak memory"): 49 values of 8 bytes,
// scaled here to the size of the precision's value (16 for long double and
// float128, more for bin50).  A run that sorts its particles in space
// ([pair_search] sort_every, partition/spatial_sort.hpp) holds 64 bytes per
// particle more in double, counted, not measured: the ids and their scratch
// (8 + 8), the sort keys (16), and the scratch for a vector and a scalar
// array (24 + 8).  Sampled series and probe states come on top; they are
// small unless a long run samples nearly every step.
#pragma once

#include "veridem/precision.hpp"

#include <cstddef>
#include <fstream>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>

namespace veridem {

// The measured peak per particle of a run in double (docs/performance.md).
inline constexpr double peak_bytes_per_particle_in_double = 392;
inline constexpr double sort_bytes_per_particle_in_double = 64;

inline double estimated_run_bytes(std::size_t particles, Precision precision, bool sorts) {
  const std::size_t value_bytes = with_precision(precision, []<class T>() { return sizeof(T); });
  const double per_particle = peak_bytes_per_particle_in_double + (sorts ? sort_bytes_per_particle_in_double : 0);
  return double(particles) * per_particle / 8 * double(value_bytes < 8 ? 8 : value_bytes);
}

// MemAvailable of /proc/meminfo [bytes]; none where the kernel does not say.
inline std::optional<double> available_memory_bytes() {
  std::ifstream meminfo("/proc/meminfo");
  std::string key;
  double kibibytes = 0;
  std::string unit;
  while (meminfo >> key >> kibibytes >> unit)
    if (key == "MemAvailable:") return kibibytes * 1024;
  return std::nullopt;
}

// Throws if a run of `particles` in `precision` (sorting in space or not) would need more memory than is available.
inline void refuse_if_out_of_memory(const std::string& scene_path, std::size_t particles, Precision precision, bool sorts) {
  const std::optional<double> available = available_memory_bytes();
  const double needed = estimated_run_bytes(particles, precision, sorts);
  if (!available || needed <= *available) return;
  std::ostringstream m;
  m.precision(3);
  m << scene_path << ": a run of " << particles << " particles in " << precision_names[static_cast<int>(precision)]
    << " needs about " << needed / 1e9 << " GB (" << peak_bytes_per_particle_in_double << " bytes per particle in double"
    << (sorts ? ", 64 more to sort in space" : "") << ", scaled to the precision's "
    << "values; docs/hard-cases.md), but the machine has " << *available / 1e9 << " GB available: refused before it "
    << "starts";
  throw std::runtime_error(m.str());
}

}  // namespace veridem
