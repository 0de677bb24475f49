// The probe route to the moduli (paper eq. 3, "after sufficient relaxation
// to achieve mechanical equilibrium"): from a state, relax; then, from that
// relaxed base, apply a small purely volumetric and a small purely
// deviatoric strain step (moduli.hpp gives directions and signs), relax
// each to equilibrium, and divide the stress increment by the amplitude.
//
// The step is an instantaneous affine jump of the box and every particle
// (Simulation::apply_strain); the relaxation then finds the non-affine
// displacements dynamically.  Contacts may open or close on the way: both
// are counted, since the moduli are then secant, not tangent, values
// (moduli/linear_response.hpp is the tangent route).
#pragma once

#include "veridem/moduli/moduli.hpp"
#include "veridem/observables/contact_sums.hpp"
#include "veridem/relax/relax_to_equilibrium.hpp"

#include <algorithm>
#include <array>
#include <iterator>
#include <tuple>
#include <utility>
#include <vector>

namespace veridem {

template <class T> struct ProbeSettings {
  T amplitude;                           // e, compression positive (e < 0 probes in extension)
  EquilibriumCriterion<T> equilibrium;   // for the base state and each probe
  std::size_t sort_every = 0;            // the relaxations sort in space as the scene's stages do ([pair_search])
};

template <class T> struct ModeProbe {
  Mat3<T> d_stress = Mat3<T>::Zero();  // (sigma_after - sigma_base) / e  [Pa]
  std::size_t opened = 0, closed = 0;  // contacts lost / gained against the base
  RelaxationOutcome relaxation;
};

template <class T> struct ProbeResult {
  System<T> base;                     // the relaxed state the probes start from
  RelaxationOutcome base_relaxation;
  Mat3<T> base_stress;                // [Pa]
  std::size_t base_contacts = 0;
  std::array<ModeProbe<T>, 2> modes;  // index: ProbeMode
  Moduli<T> moduli;                   // [Pa]
  bool relaxed() const { return base_relaxation.relaxed && modes[0].relaxation.relaxed && modes[1].relaxation.relaxed; }
};

namespace detail {
template <class Model, class T> Mat3<T> static_stress(const Simulation<Model, T>& sim) {
  return contact_sums<Model>(sim.system(), sim.cells(), sim.params()).stress;
}

// The contacts (i < j) of the current configuration by particle id (a
// relaxation that sorts in space moves particles between slots), sorted.
template <class Model, class T> std::vector<std::pair<std::size_t, std::size_t>> sorted_contacts(const Simulation<Model, T>& sim) {
  auto pairs = contact_pairs<Model>(sim.system(), sim.cells(), sim.params());
  const Particles<T>& p = sim.system().particles;
  for (auto& [i, j] : pairs) std::tie(i, j) = std::minmax(p.id_of(i), p.id_of(j));
  std::sort(pairs.begin(), pairs.end());
  return pairs;
}

template <class Pairs> std::size_t count_missing(const Pairs& from, const Pairs& in) {
  Pairs missing;
  std::set_difference(from.begin(), from.end(), in.begin(), in.end(), std::back_inserter(missing));
  return missing.size();
}
}  // namespace detail

template <class Model, class T>
ProbeResult<T> probe_moduli(const System<T>& start, const typename Model::template Params<T>& params, const T& dt,
                            const ProbeSettings<T>& settings) {
  ProbeResult<T> result;
  Simulation<Model, T> base(start, params, dt);
  base.sort_spatially_every(settings.sort_every);
  base.set_strain_rate(Vec3<T>::Zero());
  result.base_relaxation = relax_to_equilibrium(base, settings.equilibrium);
  result.base = base.system();
  result.base_stress = detail::static_stress(base);
  const auto base_pairs = detail::sorted_contacts(base);
  result.base_contacts = base_pairs.size();
  for (ProbeMode mode : probe_modes) {
    Simulation<Model, T> probe(result.base, params, dt);
    probe.sort_spatially_every(settings.sort_every);
    probe.apply_strain(-settings.amplitude * probe_direction<T>(mode));  // box strain is tension positive
    ModeProbe<T>& m = result.modes[static_cast<int>(mode)];
    m.relaxation = relax_to_equilibrium(probe, settings.equilibrium);
    m.d_stress = (detail::static_stress(probe) - result.base_stress) / settings.amplitude;
    const auto pairs = detail::sorted_contacts(probe);
    m.opened = detail::count_missing(base_pairs, pairs);
    m.closed = detail::count_missing(pairs, base_pairs);
  }
  result.moduli = moduli_from_responses(result.modes[0].d_stress, result.modes[1].d_stress);
  return result;
}

}  // namespace veridem
