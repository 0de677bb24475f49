// The accuracy-cost frontier (docs/accuracy-cost.md): for every precision x
// scheme x dt = t_c / N, what the run gets wrong and what it costs.
//
//   build/bin/bench_frontier OUT.csv        (scripts/frontier runs it and plots)
//
// One CSV row per (precision, scheme, N):
//   e_error, t_c_error   the worst |x/x_exact - 1| over contact phases of
//                        the paper's smallest pair (r = 0.5 mm, rho = 2000,
//                        k = 1e8, gamma = 1, gamma_b = 0.1, v0 = 10 m/s)
//                        against reference/two_body_collision.hpp, given
//                        exactly the simulated problem;
//   energy_error         max_t |E(t)/E(0) - 1| of an undamped agitated dense
//                        packing (128 spheres of the paper's radii jammed at
//                        0.66 by veridem's protocol, then given random
//                        velocities of up to 1 m/s per component and run
//                        with the spring alone for 20 t_c; contacts open and
//                        close every step), E = E_kin + E_el sampled 200
//                        times; energy_drift = |E(end)/E(0) - 1|;
//   ns_per_particle_step the wall time of that run's steps per particle-step,
//                        and collision_ns_per_particle_step that of the
//                        two-body runs (measurement included);
//   substeps_per_step, events_per_particle_step   of the packing run
//                        (rk4_events: 1 + the events per step).
// Fewer phases and N for the wide types (bin50 costs ~100 doubles).
#include "reference/two_body_collision.hpp"
#include "support/packing.hpp"
#include "veridem/contact/model_parameters.hpp"
#include "veridem/contact/pair_timescales.hpp"
#include "veridem/observables/snapshot.hpp"
#include "veridem/protocol/collision.hpp"
#include "veridem/protocol/compiled_models.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

namespace veridem {
namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

struct CollisionErrors {
  double e = 0, t_c = 0, ns_per_particle_step = 0;
};

template <class T> CollisionErrors worst_collision(Scheme scheme, int n, int phases) {
  CollisionSetup<T> c;
  c.r1 = c.r2 = T(1) / 2000;
  c.m1 = c.m2 = sphere_volume(c.r1) * 2000;
  const T k = 100000000, gamma = 1, gamma_b = T(1) / 10;
  c.dt = contact_duration(reduced_mass(c.m1, c.m2), k, gamma) / n;
  c.v1 = 5;
  c.v2 = -5;
  c.scheme = scheme;
  CollisionErrors worst;
  double seconds = 0, particle_steps = 0;
  for (int i = 0; i < phases; ++i) {
    c.gap = (3 + (T(i) + T(1) / 2) / phases) * c.dt * 10;
    const Clock::time_point start = Clock::now();
    const CollisionMeasurement<T> m = measure_collision<PaperModel>(c, make_params<PaperModel>(k, gamma, gamma_b), T(200 * n) * c.dt);
    seconds += seconds_since(start);
    particle_steps += 2.0 * double(m.steps);
    using reference::Real;
    const reference::CollisionSetup setup{Real(c.r1), Real(c.r2),  Real(c.m1),  Real(c.m2), Real(k),
                                          Real(gamma), Real(gamma_b), Real(c.gap), Real(c.v1), Real(c.v2),
                                          reference::ContactEnd::overlap};
    const reference::CollisionResult x = reference::TwoBodyCollision(setup).result(reference::TwoBodyCollision::Work::skip);
    using std::abs;
    worst.e = std::max(worst.e, double(abs(Real(m.e) / x.e - 1)));
    worst.t_c = std::max(worst.t_c, double(abs(Real(m.t_c) / x.t_c - 1)));
  }
  worst.ns_per_particle_step = 1e9 * seconds / particle_steps;
  return worst;
}

// The jammed packing with random velocities (the same for every precision:
// drawn in double, converted exactly).
System<double> agitated_packing() {
  System<double> s = testing::jammed_packing(128, "0.66", 7);
  std::mt19937_64 random(11);
  std::uniform_real_distribution<double> speed(-1, 1);
  for (auto& v : s.particles.velocity) v = Vec3<double>(speed(random), speed(random), speed(random));
  return s;
}

struct EnergyRun {
  double error = 0, drift = 0, ns_per_particle_step = 0, substeps_per_step = 0, events_per_particle_step = 0;
};

template <class T> EnergyRun energy_run(const System<double>& start, Scheme scheme, int n) {
  const T m_min = sphere_volume(T(1) / 2000) * 2000;
  const T t_c = contact_duration(reduced_mass(m_min, m_min), T(100000000), T(0));
  Simulation<SpringModel, T> sim(widen<T>(start), make_params<SpringModel>(T(100000000), T(0), T(0)), t_c / n,
                                 scheme);
  auto energy = [&] {
    const Snapshot<T> s = snapshot(sim);
    return s.kinetic_energy + s.elastic_energy;
  };
  const T e0 = energy();
  const std::size_t steps = std::size_t(20) * std::size_t(n), sample_every = std::max<std::size_t>(1, steps / 200);
  EnergyRun out;
  double seconds = 0, substeps = 0, events = 0;
  using std::abs;
  for (std::size_t done = 0; done < steps;) {
    const Clock::time_point begin = Clock::now();
    for (std::size_t i = 0; i < sample_every && done < steps; ++i, ++done) {
      sim.step();
      if (scheme == Scheme::rk4_events) {
        substeps += double(sim.substeps());
        events += double(sim.events().size());
      }
    }
    seconds += seconds_since(begin);
    out.error = std::max(out.error, double(abs(energy() / e0 - 1)));
  }
  out.drift = double(abs(energy() / e0 - 1));
  const double particle_steps = double(steps) * double(start.particles.size());
  out.ns_per_particle_step = 1e9 * seconds / particle_steps;
  out.substeps_per_step = scheme == Scheme::rk4_events ? substeps / double(steps) : 1;
  out.events_per_particle_step = events / particle_steps;
  return out;
}

template <class T>
void frontier(std::FILE* out, const System<double>& packing, const std::vector<int>& divisors,
              const std::vector<int>& energy_divisors, int phases) {
  for (Scheme scheme : {Scheme::velocity_verlet, Scheme::rk4_events})
    for (int n : divisors) {
      const CollisionErrors c = worst_collision<T>(scheme, n, phases);
      EnergyRun e;
      const bool with_energy = std::find(energy_divisors.begin(), energy_divisors.end(), n) != energy_divisors.end();
      if (with_energy) e = energy_run<T>(packing, scheme, n);
      // Empty where the energy run was left out (the wide types at fine dt).
      auto field = [&](double x) {
        char text[32] = "";
        if (with_energy) std::snprintf(text, sizeof text, "%.6e", x);
        return std::string(text);
      };
      std::fprintf(out, "%s,%s,%d,%d,%.6e,%.6e,%s,%s,%s,%.6e,%s,%s\n", std::string(precision_name<T>()).c_str(),
                   std::string(scheme_name(scheme)).c_str(), n, phases, c.e, c.t_c, field(e.error).c_str(),
                   field(e.drift).c_str(), field(e.ns_per_particle_step).c_str(), c.ns_per_particle_step,
                   field(e.substeps_per_step).c_str(), field(e.events_per_particle_step).c_str());
      std::fflush(out);
      std::fprintf(stderr, "%s %s N=%d: e %.2e, t_c %.2e\n", std::string(precision_name<T>()).c_str(),
                   std::string(scheme_name(scheme)).c_str(), n, c.e, c.t_c);
    }
}

}  // namespace
}  // namespace veridem

int main(int argc, char** argv) {
  using namespace veridem;
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s OUT.csv\n", argv[0]);
    return 2;
  }
  std::FILE* out = std::fopen(argv[1], "w");
  if (!out) {
    std::fprintf(stderr, "cannot write %s\n", argv[1]);
    return 1;
  }
  const Clock::time_point start = Clock::now();
  const System<double> packing = agitated_packing();
  std::fprintf(out,
               "precision,scheme,tc_divisor,phases,e_error,t_c_error,energy_error,energy_drift,ns_per_particle_step,"
               "collision_ns_per_particle_step,substeps_per_step,events_per_particle_step\n");
  const std::vector<int> all{10, 20, 50, 100, 200, 500, 1000};
  frontier<float>(out, packing, all, all, 16);
  frontier<double>(out, packing, all, all, 16);
  frontier<long double>(out, packing, all, all, 16);
  frontier<float128>(out, packing, all, {10, 20, 50, 100}, 8);
  frontier<bin50>(out, packing, {10, 20, 50, 100, 200}, {10, 20, 50}, 4);
  std::fclose(out);
  std::fprintf(stderr, "bench_frontier: %.0f s\n", seconds_since(start));
}
