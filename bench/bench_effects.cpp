// What an effect costs, and that an effect a scene does not name costs
// nothing: the force loop of each registry model on one dense packing,
// next to a hand-written spring-only loop with no effect machinery at all.
//
//   build/bin/bench_effects --benchmark_repetitions=10 --benchmark_report_aggregates_only=true
//
// Expected: Registry/spring == Handwritten/spring (the machinery is free);
// adding the dashpot or the background costs what their arithmetic costs.
#include "veridem/contact/forces.hpp"
#include "veridem/contact/model_parameters.hpp"
#include "veridem/protocol/initial_state.hpp"

#include <benchmark/benchmark.h>

namespace veridem {
namespace {

// 4000 spheres (the paper's radii) at volume fraction 0.66, placed at random
// with overlaps allowed: every sphere has about 6 to 8 contacts.
const System<double>& packing() {
  static const System<double> s = [] {
    System<double> sys;
    RandomStream random(42);
    const double r_min = 0.5e-3, r_max = 1.5e-3;
    double solid = 0;
    for (int i = 0; i < 4000; ++i) {
      sys.particles.radius.push_back(r_min + random.uniform() * (r_max - r_min));
      solid += sphere_volume(sys.particles.radius.back());
    }
    const double edge = std::cbrt(solid / 0.66);
    sys.box.reference_edges = Vec3<double>(edge, edge, edge);
    for (std::size_t i = 0; i < sys.particles.radius.size(); ++i) {
      sys.particles.position.emplace_back(random.uniform() * edge, random.uniform() * edge, random.uniform() * edge);
      sys.particles.velocity.emplace_back(random.uniform() - 0.5, random.uniform() - 0.5, random.uniform() - 0.5);
    }
    set_masses(sys.particles, 2000.0);
    return sys;
  }();
  return s;
}

template <class M> typename M::template Params<double> paper_params() { return make_params<M>(1e8, 1.0, 0.1); }

template <std::size_t Index> void Registry(benchmark::State& state) {
  const System<double>& s = packing();
  CellList<double> cells;
  cells.build(s, 1.5e-3);
  std::vector<Vec3<double>> force;
  with_model(Index, [&]<class M>() {
    const auto p = paper_params<M>();
    for (auto _ : state) {
      compute_forces<M>(s, cells, p, force);
      benchmark::DoNotOptimize(force.data());
    }
  });
}

// The spring-only force loop written out by hand: no effects, no registry.
void Handwritten_spring(benchmark::State& state) {
  const System<double>& s = packing();
  CellList<double> cells;
  cells.build(s, 1.5e-3);
  std::vector<Vec3<double>> force;
  const double k = 1e8;
  for (auto _ : state) {
    force.assign(s.particles.size(), Vec3<double>::Zero());
    cells.for_each_overlapping_pair(s, [&](std::size_t i, std::size_t j, const Vec3<double>& l) {
      const double distance = std::sqrt(l.squaredNorm());
      const Vec3<double> f = (k * (s.particles.radius[i] + s.particles.radius[j] - distance)) * (l / distance);
      force[i] -= f;
      force[j] += f;
    });
    benchmark::DoNotOptimize(force.data());
  }
}

// The same without the pair search: the contact list is found once, so only
// geometry, law and accumulation are timed and the effects' cost is visible.
struct Contact {
  std::size_t i, j;
  Vec3<double> l;
};
const std::vector<Contact>& contacts() {
  static const std::vector<Contact> list = [] {
    std::vector<Contact> out;
    CellList<double> cells;
    cells.build(packing(), 1.5e-3);
    cells.for_each_overlapping_pair(packing(), [&](std::size_t i, std::size_t j, const Vec3<double>& l) { out.push_back({i, j, l}); });
    return out;
  }();
  return list;
}

template <std::size_t Index> void Kernel(benchmark::State& state) {
  const System<double>& s = packing();
  std::vector<Vec3<double>> force(s.particles.size(), Vec3<double>::Zero());
  with_model(Index, [&]<class M>() {
    using Law = typename M::contact_law;
    const auto p = paper_params<M>();
    for (auto _ : state) {
      for (const Contact& c : contacts()) {
        PairGeometry<double> g = pair_geometry(c.l, s.particles.radius[c.i] + s.particles.radius[c.j]);
        if constexpr (Law::reads_overlap_rate)
          g.overlap_rate = overlap_rate(g, c.l, s.particles.velocity[c.i], s.particles.velocity[c.j], s.box.strain_rate);
        const Vec3<double> f = Law::normal_force(g, p.contact) * g.normal;
        force[c.i] -= f;
        force[c.j] += f;
      }
      benchmark::DoNotOptimize(force.data());
    }
    state.counters["contacts"] = double(contacts().size());
  });
}

void Kernel_handwritten_spring(benchmark::State& state) {
  const System<double>& s = packing();
  std::vector<Vec3<double>> force(s.particles.size(), Vec3<double>::Zero());
  const double k = 1e8;
  for (auto _ : state) {
    for (const Contact& c : contacts()) {
      const double distance = std::sqrt(c.l.squaredNorm());
      const Vec3<double> f = (k * (s.particles.radius[c.i] + s.particles.radius[c.j] - distance)) * (c.l / distance);
      force[c.i] -= f;
      force[c.j] += f;
    }
    benchmark::DoNotOptimize(force.data());
  }
}

BENCHMARK(Kernel_handwritten_spring);
BENCHMARK(Kernel<0>)->Name("Kernel/spring");
BENCHMARK(Kernel<1>)->Name("Kernel/spring+dashpot");
BENCHMARK(Kernel<2>)->Name("Kernel/spring+dashpot, force end");
BENCHMARK(Handwritten_spring);
BENCHMARK(Registry<0>)->Name("Registry/spring");
BENCHMARK(Registry<1>)->Name("Registry/spring+dashpot");
BENCHMARK(Registry<2>)->Name("Registry/spring+dashpot, force end");
BENCHMARK(Registry<3>)->Name("Registry/spring+background");
BENCHMARK(Registry<4>)->Name("Registry/spring+dashpot+background");

}  // namespace
}  // namespace veridem

BENCHMARK_MAIN();
