// A [probes] table -> the probes' settings, read from the exact decimal text
// in the precision of the run.  The one reader: a run's probe stage and
// `veridem moduli` (a stored state's table, or the defaults for a lattice)
// both start from it.
#pragma once

#include "veridem/moduli/probe.hpp"
#include "veridem/relax/relax_to_equilibrium.hpp"
#include "veridem/scene/scene.hpp"

#include <cstddef>
#include <string>

namespace veridem {

// `where` names the table in messages; the relaxations sort in space every
// `sort_every` steps, as the scene's stages do ([pair_search]).
template <class T> ProbeSettings<T> probe_settings(const ProbeSpec& probes, std::size_t sort_every, const std::string& where) {
  return {probes.amplitude.as<T>(),
          {probes.unbalanced_force.as<T>(), probes.max_duration.as<T>(), relaxation_method(probes.relaxation, where + " relaxation")},
          sort_every};
}

template <class T> ProbeSettings<T> probe_settings(const Scene& scene) {
  return probe_settings<T>(scene.probes, scene.sort_every, scene.path + ": [probes]");
}

}  // namespace veridem
