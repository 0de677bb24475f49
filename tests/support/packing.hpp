// Small random jammed packings for the moduli tests, made by veridem's own
// protocol (randomise -> compress -> relax) with the paper's particles and
// contacts, in double.  widen<T> (space/widen.hpp) converts one exactly to a
// wider type, so every precision probes the same packing.
#pragma once

#include "veridem/contact/model_parameters.hpp"
#include "veridem/contact/pair_timescales.hpp"
#include "veridem/protocol/compiled_models.hpp"
#include "veridem/protocol/initial_state.hpp"
#include "veridem/protocol/stages.hpp"
#include "veridem/scene/scene.hpp"
#include "veridem/space/widen.hpp"

#include <random>
#include <string>

namespace veridem::testing {

// A draw in [-1, 1) from a 64-bit Mersenne twister (53 random bits), the
// same with every standard library (std::uniform_real_distribution is not).
inline double symmetric_unit(std::mt19937_64& stream) { return double(stream() >> 11) / 9007199254740992.0 * 2 - 1; }

// The paper's k, gamma, gamma_b in precision T.
template <class T> typename PaperModel::template Params<T> paper_params() {
  return make_params<PaperModel>(T(100000000), T(1), T(1) / 10);
}

// dt = t_c(two smallest spheres) / 50, the paper's step, for <r> = 1 mm, w = 3.
template <class T> T paper_time_step() {
  const T m = sphere_volume(T(1) / 2000) * 2000;
  return contact_duration(reduced_mass(m, m), T(100000000), T(1)) / 50;
}

inline std::string packing_scene(int particles, const std::string& volume_fraction, std::uint64_t seed) {
  return "seed = " + std::to_string(seed) + "\n[particles]\ncount = " + std::to_string(particles) +
         "\ndensity = 2000\nradius = { distribution = \"uniform\", mean = 1e-3, width_ratio = 3 }\n"
         "[box]\nvolume_fraction = 0.3\n"
         "[effects]\nlinear_spring = { k = 1e8 }\nnormal_dashpot = { gamma = 1 }\nbackground_dissipation = { gamma_b = 0.1 }\n"
         "[time_step]\ntc_divisor = 50\n"
         "[[stages]]\ntype = \"randomise\"\nspeed = 1\nduration = 1e-5\n"
         "[[stages]]\ntype = \"compress\"\nvolume_fraction = 0.6\nstrain_rate = 2000\n"
         "[[stages]]\ntype = \"compress\"\nvolume_fraction = " + volume_fraction + "\nstrain_rate = 200\n"
         "[[stages]]\ntype = \"relax\"\nkinetic_to_elastic = 1e-10\nmax_duration = 1e-3\n";
}

// A jammed packing of `particles` spheres at `volume_fraction` (decimal
// text), relaxed until E_kin <= 1e-10 E_el (or 1 ms).
inline System<double> jammed_packing(int particles, const std::string& volume_fraction, std::uint64_t seed) {
  const Scene scene = parse_scene(packing_scene(particles, volume_fraction, seed), "packing");
  RandomStream random(scene.seed);
  System<double> system = initial_system<double>(scene, random);
  randomise_positions(system, random);
  randomise_velocities(system, random, 1.0);
  Simulation<PaperModel, double> sim(std::move(system), paper_params<double>(), paper_time_step<double>());
  Progress quiet(false);
  StageRunner<double> runner(sim, 1000, ProbeSettings<double>{1e-6, {1e-9, 1e-2}}, quiet);
  for (std::size_t i = 0; i < scene.stages.size(); ++i) runner.run(scene.stages[i], i + 1);
  return sim.system();
}

}  // namespace veridem::testing
