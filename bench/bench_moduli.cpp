// What a moduli measurement costs on the paper's scale: a full probe (both
// strain steps and both relaxations, FIRE; also from the state sorted in
// space and sorting every 1000 steps) and the Hessian route, in double and
// bin50, on one relaxed random packing.
//
//   build/bin/bench_moduli PACKING.h5 [benchmark flags]
//
// PACKING.h5: a veridem run file (its last state), e.g. of
// bench/packing-9261.toml (9261 spheres at volume fraction 0.70, the paper's
// radii and law).  Its state is first relaxed with FIRE to the probe
// criterion (r_F <= tau = 1e-9, docs/model.md "Relaxation"), once and not
// timed, so that the probe measured is what a probe of a relaxed state
// costs: the volumetric and the deviatoric relaxation.  Each benchmark runs
// once per repetition (a measurement takes seconds).  scripts/bench-vs-lammps
// runs it after the step benchmark.
#include "veridem/contact/model_parameters.hpp"
#include "veridem/contact/pair_timescales.hpp"
#include "veridem/space/widen.hpp"
#include "veridem/io/state_reader.hpp"
#include "veridem/protocol/compiled_models.hpp"

#include "paper_time_step.hpp"

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdio>
#include <stdexcept>
#include <string>

namespace veridem {
namespace {

using Paper = PaperModel;

template <class T> typename Paper::template Params<T> paper_params() {
  return make_params<Paper>(T(100000000), T(1), T(1) / 10);
}

using bench::paper_dt;

// The probe settings of the paper's scenes with FIRE: e = 1e-6, tau = 1e-9.
template <class T> ProbeSettings<T> fire_probe() {
  return {T(1) / 1000000, {T(1) / 1000000000, T(1) / 100, RelaxationMethod::fire}};
}

// The packing relaxed to the probe criterion (once per process).
const System<double>& relaxed(const std::string& file) {
  static const System<double> s = [&] {
    const System<double> start = read_state<double>(file);
    Simulation<Paper, double> sim(start, paper_params<double>(), paper_dt(start));
    const RelaxationOutcome out = relax_to_equilibrium(sim, fire_probe<double>().equilibrium);
    if (!out.relaxed) throw std::runtime_error("bench_moduli: FIRE did not relax " + file + " to r_F <= 1e-9");
    std::fprintf(stderr, "bench_moduli: %s relaxed by FIRE in %zu steps (r_F = %.3g)\n", file.c_str(), out.steps,
                 out.unbalanced_force);
    return sim.system();
  }();
  return s;
}

// The relaxed packing sorted once in space, as a run that sorts hands it
// to its probes (not timed).
const System<double>& relaxed_and_sorted(const std::string& file) {
  static const System<double> s = [&] {
    const System<double>& unsorted = relaxed(file);
    Simulation<Paper, double> sim(unsorted, paper_params<double>(), paper_dt(unsorted));
    sim.sort_spatially();
    return sim.system();
  }();
  return s;
}

// Both probes of an already relaxed state, sorting in space every
// `sort_every` steps of each relaxation (0: never; [pair_search]); counts the
// relaxation steps.
void probe(benchmark::State& state, const System<double>& s, std::size_t sort_every) {
  const double dt = paper_dt(s);
  ProbeSettings<double> settings = fire_probe<double>();
  settings.sort_every = sort_every;
  ProbeResult<double> p;
  for (auto _ : state) p = probe_moduli<Paper>(s, paper_params<double>(), dt, settings);
  if (!p.relaxed()) state.SkipWithError("a probe did not relax");
  state.counters["particles"] = double(s.particles.size());
  state.counters["base_steps"] = double(p.base_relaxation.steps);
  state.counters["volumetric_steps"] = double(p.modes[0].relaxation.steps);
  state.counters["deviatoric_steps"] = double(p.modes[1].relaxation.steps);
  state.counters["contacts_opened"] = double(p.modes[0].opened + p.modes[1].opened);
  state.counters["contacts_closed"] = double(p.modes[0].closed + p.modes[1].closed);
}

// The Hessian route in T (CHOLMOD in double, refined from a double factor in
// wider types: docs/model.md "The Hessian route"), from the state to the moduli.
template <class T> void hessian(benchmark::State& state, const std::string& file) {
  const System<T> s = widen<T>(relaxed(file));
  LinearResponse<T> r;
  for (auto _ : state) {
    Simulation<Paper, T> sim(s, paper_params<T>(), paper_dt(s));
    r = linear_response<Paper>(sim.system(), sim.cells(), sim.params());
    benchmark::DoNotOptimize(r.d_stress);
  }
  state.SetLabel(solve_route_name(r.route));
  state.counters["particles"] = double(r.particles);
  state.counters["unstable_modes"] = double(r.unstable_modes);
}

void register_all(const std::string& file) {
  benchmark::RegisterBenchmark("Probe/double/fire", [file](benchmark::State& st) { probe(st, relaxed(file), 0); })
      ->Unit(benchmark::kSecond)
      ->Iterations(1);
  benchmark::RegisterBenchmark("Probe/double/fire/sorted", [file](benchmark::State& st) {
    probe(st, relaxed_and_sorted(file), 1000);
  })
      ->Unit(benchmark::kSecond)
      ->Iterations(1);
  benchmark::RegisterBenchmark("Hessian/double", [file](benchmark::State& st) { hessian<double>(st, file); })
      ->Unit(benchmark::kSecond)
      ->Iterations(1);
  benchmark::RegisterBenchmark("Hessian/bin50", [file](benchmark::State& st) { hessian<bin50>(st, file); })
      ->Unit(benchmark::kSecond)
      ->Iterations(1);
}

}  // namespace
}  // namespace veridem

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s PACKING.h5 [benchmark flags]\n", argv[0]);
    return 2;
  }
  veridem::register_all(argv[1]);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
}
