// Whole time steps of the paper's model on a jammed packing: particle-steps
// per second in every precision, the cost of each effect, the scaling with
// N, and the bare arithmetic per precision (what a wider type costs without
// any pair search or memory traffic around it: the spring alone, the paper's
// spring and dashpot, and everything a step computes).
//
//   build/bin/bench_steps PACKING.h5 [SMALL_PACKING.h5] [benchmark flags]
//
// PACKING.h5: a veridem run file (its last state), e.g. of
// bench/packing-9261.toml; SMALL_PACKING.h5, tiled n x n x n for the
// scaling (n = 1 .. 5), e.g. of bench/packing-1000.toml.  The box is fixed
// and dt = t_c / 50 of the two smallest spheres, as in the paper.
// scripts/bench-vs-lammps runs this next to LAMMPS on the same packing.
#include "veridem/contact/law_registry.hpp"
#include "veridem/contact/model_parameters.hpp"
#include "veridem/contact/pair_timescales.hpp"
#include "veridem/integrate/velocity_verlet.hpp"
#include "veridem/io/state_reader.hpp"
#include "veridem/protocol/collision_setup.hpp"
#include "veridem/protocol/compiled_models.hpp"

#include "paper_time_step.hpp"

#include <benchmark/benchmark.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <cstdio>
#include <numeric>
#include <random>
#include <string>

namespace veridem {
namespace {

using Spring = SpringModel;
using SpringDashpot = SpringDashpotModel;
using Paper = PaperModel;

using bench::paper_dt;

// Steps the model on s; reports particle-steps per second and rebuilds
// (and, for the event scheme, substeps per step).  sort_every > 0: the
// particles are sorted in space before the timing and every sort_every
// steps during it, as [pair_search] sort_every does (a run of fewer
// iterations pays less than its share of sorts: SpatialSort/ gives their cost).
template <class M, class T>
void steps(benchmark::State& state, const System<T>& s, Scheme scheme = Scheme::velocity_verlet, std::size_t sort_every = 0) {
  Simulation<M, T> sim(s, make_params<M>(T(100000000), T(1), T(1) / 10), paper_dt(s), scheme);
  if (sort_every > 0) {
    sim.sort_spatially();
    sim.sort_spatially_every(sort_every);
  }
  const std::size_t builds = sim.cells().builds();
  double substeps = 0;
  for (auto _ : state) {
    sim.step();
    if (scheme == Scheme::rk4_events) substeps += double(sim.substeps());
  }
  if (scheme == Scheme::rk4_events) state.counters["substeps_per_step"] = substeps / double(state.iterations());
  const double n = double(s.particles.size());
  state.counters["particle_steps_per_s"] = benchmark::Counter(n * double(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["ns_per_particle_step"] =
      benchmark::Counter(n * double(state.iterations()) * 1e-9, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.counters["particles"] = n;
  state.counters["rebuilds_per_1000_steps"] = 1000.0 * double(sim.cells().builds() - builds) / double(state.iterations());
  state.counters["candidates_per_particle"] = double(sim.cells().candidates()) / n;
}

// One build of the neighbour list of s in T: what a rebuild costs (a step
// rebuilds about once in 50 on the 9261 packing; Steps/<T> includes that
// share only when it runs that many steps).
template <class T> void list_build(benchmark::State& state, const System<T>& s) {
  CellList<T> cells;
  const T r_max = s.particles.largest_radius();
  for (auto _ : state) cells.build(s, r_max);
  state.counters["candidates_per_particle"] = double(cells.candidates()) / double(s.particles.size());
}

// The packing tiled n x n x n: the same local structure at n^3 times the size.
System<double> tiled(const System<double>& s, int n) {
  System<double> out;
  const Vec3<double> L = s.box.edges();
  out.box.reference_edges = L * double(n);
  for (int a = 0; a < n; ++a)
    for (int b = 0; b < n; ++b)
      for (int c = 0; c < n; ++c)
        for (std::size_t i = 0; i < s.particles.size(); ++i) {
          out.particles.position.push_back(s.particles.position[i] + L.cwiseProduct(Vec3<double>(a, b, c)));
          out.particles.velocity.push_back(s.particles.velocity[i]);
          out.particles.radius.push_back(s.particles.radius[i]);
          out.particles.mass.push_back(s.particles.mass[i]);
        }
  return out;
}

// s with its particles in random order (a fixed permutation): the order of
// a packing generated from a random gas, for a packing that is not.
System<double> shuffled(const System<double>& s) {
  const std::size_t n = s.particles.size();
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::mt19937_64 random(5);
  std::shuffle(order.begin(), order.end(), random);
  System<double> out;
  out.box = s.box;
  for (std::size_t i : order) {
    out.particles.position.push_back(s.particles.position[i]);
    out.particles.velocity.push_back(s.particles.velocity[i]);
    out.particles.radius.push_back(s.particles.radius[i]);
    out.particles.mass.push_back(s.particles.mass[i]);
  }
  return out;
}

// The contact arithmetic on a fixed list of branch vectors, in T, with no
// pair search and no scatter to particles: the spring alone (norm, normal,
// force, accumulated) or, with `dashpot`, the paper's law (also the overlap
// rate from the relative velocity and the dashpot force), the arithmetic
// that Steps/<T> does per contact.
template <class T> void bare_kernel(benchmark::State& state, const System<double>& s, bool dashpot) {
  std::vector<Vec3<T>> branch, relative_velocity;
  std::vector<T> reach;
  CellList<double> cells;
  cells.build(s, s.particles.largest_radius());
  cells.for_each_overlapping_pair(s, [&](std::size_t i, std::size_t j, const Vec3<double>& l) {
    branch.push_back(l.cast<T>());
    relative_velocity.push_back((s.particles.velocity[j] - s.particles.velocity[i]).cast<T>());
    reach.push_back(T(s.particles.radius[i]) + T(s.particles.radius[j]));
  });
  const T k = 100000000, gamma = 1;
  for (auto _ : state) {
    Vec3<T> total = Vec3<T>::Zero();
    for (std::size_t c = 0; c < branch.size(); ++c) {
      using std::sqrt;
      const T d = sqrt(branch[c].squaredNorm());
      const Vec3<T> n = branch[c] / d;
      T f = k * (reach[c] - d);
      if (dashpot) f += gamma * -n.dot(relative_velocity[c]);
      total += f * n;
    }
    benchmark::DoNotOptimize(total);
  }
  state.counters["contacts_per_s"] = benchmark::Counter(double(branch.size()) * double(state.iterations()), benchmark::Counter::kIsRate);
}

// The arithmetic of a whole step of the paper's model in T on fixed arrays,
// with no pair search, gather or scatter: per contact what Steps/<T> does
// (the minimum image, the overlap rate with the box's flow, the law, the
// force added to both particles' sums), per particle the background drag,
// both half kicks and the drift.  BareKernelPaper leaves out all but the law.
template <class T> void bare_step(benchmark::State& state, const System<double>& s) {
  struct Contact {
    Vec3<T> x_i, x_j, v_i, v_j;
    T reach;
  };
  const Particles<double>& p = s.particles;
  std::vector<Contact> contacts;
  CellList<double> cells;
  cells.build(s, p.largest_radius());
  cells.for_each_overlapping_pair(s, [&](std::size_t i, std::size_t j, const Vec3<double>&) {
    contacts.push_back({p.position[i].cast<T>(), p.position[j].cast<T>(), p.velocity[i].cast<T>(), p.velocity[j].cast<T>(),
                        T(p.radius[i]) + T(p.radius[j])});
  });
  std::vector<Vec3<T>> x, v, f(p.size());
  std::vector<T> m;
  for (std::size_t i = 0; i < p.size(); ++i) {
    x.push_back(p.position[i].cast<T>());
    v.push_back(p.velocity[i].cast<T>());
    m.push_back(T(p.mass[i]));
  }
  const Vec3<T> L = s.box.edges().cast<T>(), box_rate = Vec3<T>::Zero();
  const T k = 100000000, gamma = 1, gamma_b = T(1) / 10, dt = T(paper_dt(s));
  for (auto _ : state) {
    Vec3<T> on_i = Vec3<T>::Zero(), on_j = Vec3<T>::Zero();
    for (const Contact& c : contacts) {
      using std::sqrt;
      const Vec3<T> l = minimum_image(c.x_i, c.x_j, L);
      const T d = sqrt(l.squaredNorm());
      const Vec3<T> n = l / d;
      const T overlap_rate = -n.dot(c.v_j - c.v_i + box_rate.cwiseProduct(l));
      const Vec3<T> force = (k * (c.reach - d) + gamma * overlap_rate) * n;
      on_i -= force;
      on_j += force;
    }
    for (std::size_t i = 0; i < x.size(); ++i) {
      f[i] = -gamma_b * v[i];
      v[i] += (dt / 2) * f[i] / m[i];
      x[i] += dt * v[i];
      v[i] += (dt / 2) * f[i] / m[i];
    }
    benchmark::DoNotOptimize(on_i);
    benchmark::DoNotOptimize(on_j);
    benchmark::DoNotOptimize(x.data());
    benchmark::ClobberMemory();
  }
  state.counters["contacts_per_particle"] = double(contacts.size()) / double(x.size());
}

// One sort of the particles in space, with the list's rebuild that follows
// it: per step, a sort every 1000 steps costs a thousandth of this.
template <class T> void spatial_sort(benchmark::State& state, const System<T>& s) {
  Simulation<Paper, T> sim(s, make_params<Paper>(T(100000000), T(1), T(1) / 10), paper_dt(s));
  for (auto _ : state) sim.sort_spatially();
  state.counters["particles"] = double(s.particles.size());
}

// Steps/<T>: the packing in its stored order; Steps/<T>/sorted: sorted in
// space every 1000 steps ([pair_search] sort_every = 1000).
template <class T> void register_precision(const std::string& file) {
  const std::string name = std::string(precision_name<T>());
  benchmark::RegisterBenchmark(("Steps/" + name).c_str(), [file](benchmark::State& st) {
    static const System<T> s = read_state<T>(file);
    steps<Paper, T>(st, s);
  })->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark(("Steps/" + name + "/sorted").c_str(), [file](benchmark::State& st) {
    static const System<T> s = read_state<T>(file);
    steps<Paper, T>(st, s, Scheme::velocity_verlet, 1000);
  })->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark(("SpatialSort/" + name).c_str(), [file](benchmark::State& st) {
    static const System<T> s = read_state<T>(file);
    spatial_sort<T>(st, s);
  })->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark(("ListBuild/" + name).c_str(), [file](benchmark::State& st) {
    static const System<T> s = read_state<T>(file);
    list_build<T>(st, s);
  })->Unit(benchmark::kMillisecond);
  for (const bool dashpot : {false, true})
    benchmark::RegisterBenchmark(((dashpot ? "BareKernelPaper/" : "BareKernel/") + name).c_str(), [file, dashpot](benchmark::State& st) {
      static const System<double> s = read_state<double>(file);
      bare_kernel<T>(st, s, dashpot);
    })->Unit(benchmark::kMicrosecond);
  benchmark::RegisterBenchmark(("BareStep/" + name).c_str(), [file](benchmark::State& st) {
    static const System<double> s = read_state<double>(file);
    bare_step<T>(st, s);
  })->Unit(benchmark::kMicrosecond);
}

void register_all(const std::string& packing, const std::string& small) {
  register_precision<float>(packing);
  register_precision<double>(packing);
  register_precision<long double>(packing);
  register_precision<float128>(packing);
  register_precision<bin50>(packing);
  static const System<double> s = read_state<double>(packing);
  benchmark::RegisterBenchmark("Effects/spring", [](benchmark::State& st) { steps<Spring, double>(st, s); })
      ->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark("Effects/spring+dashpot", [](benchmark::State& st) { steps<SpringDashpot, double>(st, s); })
      ->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark("Effects/spring+dashpot+background", [](benchmark::State& st) { steps<Paper, double>(st, s); })
      ->Unit(benchmark::kMillisecond);
  // The event scheme on the same packing (docs/accuracy-cost.md), next to Steps/double.
  benchmark::RegisterBenchmark("Schemes/velocity_verlet", [](benchmark::State& st) { steps<Paper, double>(st, s); })
      ->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark("Schemes/rk4_events", [](benchmark::State& st) { steps<Paper, double>(st, s, Scheme::rk4_events); })
      ->Unit(benchmark::kMillisecond);
  // Two of the smallest spheres, 10 m/s apart, meeting once early on (then
  // the background damping parts them slowly): the per-step cost of the
  // schemes without a packing around them.
  static const System<double> pair = collision_system(CollisionSetup<double>{
      0.5e-3, 0.5e-3, sphere_volume(0.5e-3) * 2000, sphere_volume(0.5e-3) * 2000, 1e-5, 5, -5, 0});
  benchmark::RegisterBenchmark("Schemes/two_spheres/velocity_verlet", [](benchmark::State& st) { steps<Paper, double>(st, pair); });
  benchmark::RegisterBenchmark("Schemes/two_spheres/rk4_events",
                               [](benchmark::State& st) { steps<Paper, double>(st, pair, Scheme::rk4_events); });
  if (small.empty()) return;
  // The tiles in their own order (each tile's particles together), the same
  // systems shuffled (as a generated packing), and shuffled then sorted in
  // space every 1000 steps ([pair_search] sort_every = 1000).
  for (const std::string how : {"tiles", "tiles+sorted", "shuffled", "shuffled+sorted"})
    for (int n = 1; n <= 5; ++n) {
      const std::string name = "Scaling/" + how + "/" + std::to_string(n * n * n) + "x";
      benchmark::RegisterBenchmark(name.c_str(), [small, n, how](benchmark::State& st) {
        const System<double> tiles = tiled(read_state<double>(small), n);
        const std::size_t sort_every = how.ends_with("+sorted") ? 1000 : 0;
        if (how.starts_with("tiles")) steps<Paper, double>(st, tiles, Scheme::velocity_verlet, sort_every);
        else steps<Paper, double>(st, shuffled(tiles), Scheme::velocity_verlet, sort_every);  // no copy of tiles kept
      })->Unit(benchmark::kMillisecond);
    }
}

}  // namespace
}  // namespace veridem

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (argc < 2 || argc > 3) {
    std::fprintf(stderr, "usage: %s PACKING.h5 [SMALL_PACKING.h5] [benchmark flags]\n", argv[0]);
    return 2;
  }
  veridem::register_all(argv[1], argc == 3 ? argv[2] : "");
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
}
