// The probes' part of the accuracy-cost frontier (docs/accuracy-cost.md):
// what the probe route to the moduli gets wrong in each precision, and what
// its relaxation costs at each dt.
//
//   build/bin/bench_probe_frontier AMPLITUDES.csv RELAXATION.csv   (scripts/frontier runs it and plots)
//
// AMPLITUDES.csv, one row per (precision, probe amplitude e): an FCC lattice
// of 32 spheres (r = 1 mm, paper's law), every bond overlapping by 5 % of
// the diameter, under the pure-shear pre-strain -0.02 (1, 0, -1), so that
// B, A1, A2 and G all differ (tests/moduli/test_prestrained_lattice.cpp).
// A Bravais lattice relaxes nothing, so the probe is one affine step and its
// error has two parts only, each against reference/prestrained_lattice_moduli.hpp:
//   dsigma_error    max over both probes and all components of
//                   |d sigma - d sigma_exact secant(e)| / max |d sigma_exact|:
//                   round-off alone, which grows as u/e;
//   dsigma_bound    the a-priori round-off bound of that test,
//                   32 u (L/delta_min) |sigma|_max / e, relative likewise;
//   moduli_error    max over B, A1, A2, G of |M(e) - M_tangent| / |B|: what a
//                   user gets, round-off plus the secant's O(e) term.
// Neither dt nor the scheme enters (no relaxation step is taken, a column
// says so).
//
// RELAXATION.csv, one row per (precision, relaxation method, dt = t_c/N): an
// ideal HCP lattice of 108 spheres (overlap 1 % of the diameter), whose
// deviatoric probe must relax (its B sublattice shifts), against the closed
// form of reference/hcp_lattice_moduli.hpp.  Probes at +-e (e = 1e-6), the
// mean cancels the O(e) term (tests/moduli/test_hcp_lattice.cpp); t_c that
// of the lattice's own pair:
//   G_error          |mean G - G_exact| / G_exact;
//   criterion_bound  what the relaxation criterion tau allows, 2 tau |sigma| / e / G
//                    (test_probe_route.cpp);
//   series_bound     the bound on the O(e^2) term the mean keeps, (B/G) (e/e_c)^2,
//                    e_c = delta0/d the strain at which a bond would open;
//   steps, seconds, ns_per_particle_step   of the two deviatoric relaxations.
// The probes relax with velocity Verlet whatever the scene's scheme.
#include "reference/hcp_lattice_moduli.hpp"
#include "reference/prestrained_lattice_moduli.hpp"
#include "support/packing.hpp"
#include "veridem/lattice/hcp_lattice.hpp"
#include "veridem/lattice/lattice.hpp"
#include "veridem/moduli/probe.hpp"
#include "veridem/protocol/compiled_models.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

namespace veridem {
namespace {

using Clock = std::chrono::steady_clock;
using R = bin50;  // the reference's precision

double seconds_since(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }
template <class T> double unit_roundoff() { return double(std::numeric_limits<T>::epsilon()) / 2; }
template <class T> T radius() { return T(1) / 1000; }
template <class T> std::string name() { return std::string(precision_name<T>()); }

// ---------------------------------------------------------------- amplitudes

template <class T> void amplitude_rows(std::FILE* out, int smallest_exponent, const T& tau) {
  const T overlap = T(5) / 100 * 2 * radius<T>(), s = T(2) / 100;
  const Vec3<T> box_strain(-s, T(0), s);
  const System<T> lattice = prestrained_lattice(cubic_lattice(LatticeKind::fcc, 2, radius<T>(), overlap, T(2000)), box_strain);
  const std::array<R, 3> eps0{R(-box_strain[0]), R(-box_strain[1]), R(-box_strain[2])};  // compression positive
  const auto kind = reference::CubicLattice::fcc;
  const R rr(radius<T>()), kr(100000000), delta0(overlap);
  const auto tangent = reference::prestrained_lattice_moduli(kind, rr, kr, delta0, eps0);
  const auto sigma0 = reference::lattice_stress_at_strain(kind, rr, kr, delta0, eps0);
  double sigma_max = 0;
  for (const auto& row : sigma0)
    for (const R& x : row) sigma_max = std::max(sigma_max, std::abs(double(x)));
  const double L = double(lattice.box.edges().maxCoeff()), delta_min = double(reference::min_overlap(kind, rr, delta0, eps0));
  for (int exponent = -2; exponent >= smallest_exponent; --exponent) {
    const T e = pow(T(10), exponent);
    const Clock::time_point start = Clock::now();
    const ProbeResult<T> p = probe_moduli<PaperModel>(lattice, testing::paper_params<T>(), testing::paper_time_step<T>(),
                                                      ProbeSettings<T>{e, {tau, T(1) / 1000}});
    const double seconds = seconds_since(start);
    double error = 0, scale = 0;
    std::size_t steps = p.base_relaxation.steps, changed = 0;
    for (ProbeMode mode : probe_modes) {
      const Vec3<T> d = probe_direction<T>(mode);
      const auto secant = reference::secant_stress_response(kind, rr, kr, delta0, eps0, {R(d[0]), R(d[1]), R(d[2])}, R(e));
      const ModeProbe<T>& m = p.modes[static_cast<int>(mode)];
      steps += m.relaxation.steps;
      changed += m.opened + m.closed;
      for (int a = 0; a < 3; ++a)
        for (int b = 0; b < 3; ++b) {
          error = std::max(error, std::abs(double(R(m.d_stress(a, b)) - secant[a][b])));
          scale = std::max(scale, std::abs(double(secant[a][b])));
        }
    }
    const std::array<R, 4> got{R(p.moduli.B), R(p.moduli.A1), R(p.moduli.A2), R(p.moduli.G)};
    const std::array<R, 4> exact{tangent.B, tangent.A1, tangent.A2, tangent.G};
    double moduli_error = 0;
    for (int m = 0; m < 4; ++m) moduli_error = std::max(moduli_error, std::abs(double(got[m] - exact[m])));
    const double bound = 32 * unit_roundoff<T>() * (L / delta_min) * sigma_max / double(e);
    std::fprintf(out, "%s,%.0e,%.6e,%.6e,%.6e,%zu,%zu,%d,%.6e\n", name<T>().c_str(), double(e), error / scale, bound / scale,
                 moduli_error / std::abs(double(tangent.B)), steps, changed, p.relaxed() ? 1 : 0, seconds);
    std::fflush(out);
  }
  std::fprintf(stderr, "%s: amplitudes 1e-2 ... 1e%d\n", name<T>().c_str(), smallest_exponent);
}

// ---------------------------------------------------------------- relaxation

template <class T>
void relaxation_rows(std::FILE* out, const T& tau, const std::vector<RelaxationMethod>& methods, const std::vector<int>& divisors) {
  const T e = T(1) / 1000000, overlap = T(2) * radius<T>() / 100;
  const System<T> lattice = hcp_lattice(3, radius<T>(), overlap, T(2000));
  const auto exact = reference::hcp_lattice_moduli(R(radius<T>()), R(100000000), R(overlap)).relaxed;
  const T mass = sphere_volume(radius<T>()) * 2000;
  const T t_c = contact_duration(reduced_mass(mass, mass), T(100000000), T(1));
  const double d = double(2 * radius<T>() - overlap), x = double(e) / (double(overlap) / d);
  for (RelaxationMethod method : methods)
    for (int n : divisors) {
      const ProbeSettings<T> plus{e, {tau, T(1) / 100, method}}, minus{-e, {tau, T(1) / 100, method}};
      const Clock::time_point start = Clock::now();
      const ProbeResult<T> a = probe_moduli<PaperModel>(lattice, testing::paper_params<T>(), t_c / n, plus);
      const ProbeResult<T> b = probe_moduli<PaperModel>(lattice, testing::paper_params<T>(), t_c / n, minus);
      const double seconds = seconds_since(start);
      const std::size_t steps = a.modes[1].relaxation.steps + b.modes[1].relaxation.steps;
      const R mean_G = (R(a.moduli.G) + R(b.moduli.G)) / 2;
      const double G_error = std::abs(double(mean_G / exact.G - 1));
      const double criterion = 2 * double(tau) * double(a.base_stress.norm()) / double(e) / double(exact.G);
      const double series = double(exact.B) * x * x / double(exact.G);
      const double particle_steps = double(steps) * double(lattice.particles.size());
      std::fprintf(out, "%s,%s,%d,%.0e,%.0e,%.6e,%.6e,%.6e,%zu,%d,%.6e,%.6e\n", name<T>().c_str(),
                   method == RelaxationMethod::fire ? "fire" : "damped", n, double(e), double(tau), G_error, criterion, series, steps,
                   a.relaxed() && b.relaxed() ? 1 : 0, seconds, steps ? 1e9 * seconds / particle_steps : 0.0);
      std::fflush(out);
      std::fprintf(stderr, "%s %s N=%d: G error %.2e, %zu steps\n", name<T>().c_str(),
                   method == RelaxationMethod::fire ? "fire" : "damped", n, G_error, steps);
    }
}

}  // namespace
}  // namespace veridem

int main(int argc, char** argv) {
  using namespace veridem;
  if (argc != 3) {
    std::fprintf(stderr, "usage: %s AMPLITUDES.csv RELAXATION.csv\n", argv[0]);
    return 2;
  }
  std::FILE* amplitudes = std::fopen(argv[1], "w");
  std::FILE* relaxation = amplitudes ? std::fopen(argv[2], "w") : nullptr;
  if (!relaxation) {
    std::fprintf(stderr, "cannot write %s\n", amplitudes ? argv[2] : argv[1]);
    return 1;
  }
  const Clock::time_point start = Clock::now();
  std::fprintf(amplitudes, "precision,amplitude,dsigma_error,dsigma_bound,moduli_error,relaxation_steps,contacts_changed,"
                           "relaxed,seconds\n");
  // tau: far above each type's round-off, so the lattice (in equilibrium to
  // round-off) takes no relaxation step; float's floor is near 1e-5.
  amplitude_rows<float>(amplitudes, -7, 1e-3f);
  amplitude_rows<double>(amplitudes, -15, 1e-9);
  amplitude_rows<long double>(amplitudes, -18, 1e-9L);
  amplitude_rows<float128>(amplitudes, -33, float128(1e-9));
  amplitude_rows<bin50>(amplitudes, -49, bin50(1e-9));
  std::fclose(amplitudes);

  std::fprintf(relaxation, "precision,relaxation,tc_divisor,amplitude,tau,G_error,criterion_bound,series_bound,steps,relaxed,seconds,"
                           "ns_per_particle_step\n");
  const std::vector<int> all{10, 20, 50, 100, 200};
  const std::vector<RelaxationMethod> both{RelaxationMethod::damped, RelaxationMethod::fire};
  relaxation_rows<double>(relaxation, 1e-10, both, all);
  relaxation_rows<long double>(relaxation, 1e-13L, both, all);
  relaxation_rows<float128>(relaxation, float128(1e-20), {RelaxationMethod::damped}, {10, 50});
  relaxation_rows<float128>(relaxation, float128(1e-20), {RelaxationMethod::fire}, {10, 50, 200});
  relaxation_rows<bin50>(relaxation, bin50(1e-20), {RelaxationMethod::fire}, {50});
  std::fclose(relaxation);
  std::fprintf(stderr, "bench_probe_frontier: %.0f s\n", seconds_since(start));
}
