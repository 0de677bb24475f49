#include "physics/physics_support.hpp"
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>
#include <cstdio>
#include <chrono>

namespace veridem::physics {
namespace {

template <class T> struct Trace {
  std::vector<T> E, D, Ekin;
  std::size_t contacts_min = 1u << 30, contacts_max = 0;
};

template <class M, class T>
Trace<T> run(const System<T>& s0, const typename M::template Params<T>& p, const T& dt, long steps) {
  Simulation<M, T> sim(s0, p, dt);
  Trace<T> tr;
  for (long n = 0; n <= steps; ++n) {
    if (n) sim.step();
    const Snapshot<T> snap = snapshot(sim);
    tr.E.push_back(snap.kinetic_energy + snap.elastic_energy);
    tr.Ekin.push_back(snap.kinetic_energy);
    tr.D.push_back(snap.dissipation_rate);
    tr.contacts_min = std::min(tr.contacts_min, snap.contacts);
    tr.contacts_max = std::max(tr.contacts_max, snap.contacts);
  }
  return tr;
}

template <class T> double max_rel_err(const Trace<T>& t) {
  double m = 0;
  for (auto& e : t.E) m = std::max(m, std::abs(double(e / t.E[0] - 1)));
  return m;
}

TEST(Explore, Order) {
  for (std::uint64_t seed : {1, 2, 3}) {
    FccRecipe r{{2, 2, 3}, 20, 2, 1, 200, seed};
    auto s = build_fcc<double>(r);
    double k = stiffness<double>();
    double w = omega_bound(s, k);
    double period = 2 * M_PI / w;
    auto p = params<Spring>(k, 0.0, 0.0);
    double prev = 0;
    for (int N : {10, 20, 40, 80, 160}) {
      auto t0 = std::chrono::steady_clock::now();
      auto tr = run<Spring>(s, p, period / N, 20L * N);
      double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      double e = max_rel_err(tr);
      std::printf("seed %lu N %d contacts %zu..%zu (6N=%zu) E0 %.3e Ekin0 %.3e maxrel %.3e order %.3f  %.3fs\n", seed, N,
                  tr.contacts_min, tr.contacts_max, 6 * s.particles.size(), double(tr.E[0]), double(tr.Ekin[0]), e,
                  prev ? std::log2(prev / e) : 0.0, secs);
      prev = e;
    }
  }
}


template <class T> void residuals(const Trace<T>& t, double h, double& R, double& Rc, double& rise) {
  double W = 0; R = Rc = rise = 0;
  for (std::size_t n = 1; n < t.E.size(); ++n) {
    W += h * double(t.D[n - 1] + t.D[n]) / 2;
    double r = double(t.E[n] - t.E[0]) + W;
    double rc = r - h / 4 * double(t.D[n] - t.D[0]);
    R = std::max(R, std::abs(r) / double(t.E[0]));
    Rc = std::max(Rc, std::abs(rc) / double(t.E[0]));
    rise = std::max(rise, double(t.E[n] - t.E[n - 1]) / double(t.E[0]));
  }
}

template <class M> void explore_dissipation(const char* name, FccRecipe r, double gamma, double gamma_b, int periods) {
  auto s = build_fcc<double>(r);
  double k = stiffness<double>();
  double period = 2 * M_PI / omega_bound(s, k);
  auto p = params<M>(k, gamma, gamma_b);
  double pR = 0, pRc = 0, prise = 0;
  for (int N : {10, 20, 40, 80, 160}) {
    double h = period / N;
    auto tr = run<M>(s, p, h, long(periods) * N);
    double R, Rc, rise;
    residuals(tr, h, R, Rc, rise);
    std::printf("%s N %d contacts %zu..%zu E %.3e -> %.3e R %.3e (%.2f) Rc %.3e (%.2f) rise %.3e (%.2f)\n", name, N,
                tr.contacts_min, tr.contacts_max, double(tr.E[0]), double(tr.E.back()), R, pR ? std::log2(pR / R) : 0,
                Rc, pRc ? std::log2(pRc / Rc) : 0, rise, prise > 0 && rise > 0 ? std::log2(prise / rise) : 0);
    pR = R, pRc = Rc, prise = rise;
  }
}

TEST(Explore, Dissipation) {
  FccRecipe lat{{2, 2, 3}, 20, 2, 1, 200, 1};
  explore_dissipation<SpringBackground>("lattice bg 0.1", lat, 0, 0.1, 20);
  explore_dissipation<SpringBackground>("lattice bg 10", lat, 0, 10, 20);
  explore_dissipation<SpringDashpot>("lattice dashpot 1", lat, 1, 0, 20);
  explore_dissipation<SpringDashpotForceEnd>("lattice dashpot force end 1", lat, 1, 0, 20);
  explore_dissipation<Paper>("lattice paper", lat, 1, 0.1, 20);
  FccRecipe col{{2, 2, 3}, 3, 5, 30, 1500, 1};
  explore_dissipation<Spring>("colliding spring", col, 0, 0, 20);
  explore_dissipation<SpringBackground>("colliding bg 1", col, 0, 1, 20);
  explore_dissipation<SpringDashpot>("colliding dashpot", col, 1, 0, 20);
  explore_dissipation<SpringDashpotForceEnd>("colliding dashpot force end", col, 1, 0, 20);
  explore_dissipation<Paper>("colliding paper", col, 1, 0.1, 20);
}

TEST(Explore, Drift) {
  for (bool persistent : {true, false}) {
    FccRecipe r = persistent ? FccRecipe{{2, 2, 3}, 20, 2, 1, 200, 1} : FccRecipe{{2, 2, 3}, 3, 5, 30, 1500, 1};
    auto s = build_fcc<double>(r);
    double k = stiffness<double>();
    double period = 2 * M_PI / omega_bound(s, k);
    auto p = params<Spring>(k, 0.0, 0.0);
    for (int N : {20, 40}) {
      auto t0 = std::chrono::steady_clock::now();
      long steps = 20000;
      auto tr = run<Spring>(s, p, period / N, steps);
      double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      // linear fit
      double sx = 0, sy = 0, sxx = 0, sxy = 0; long n = tr.E.size();
      std::vector<double> e(n);
      for (long i = 0; i < n; ++i) { e[i] = double(tr.E[i] / tr.E[0] - 1); double x = double(i) / steps; sx += x; sy += e[i]; sxx += x * x; sxy += x * e[i]; }
      double b = (n * sxy - sx * sy) / (n * sxx - sx * sx), a = (sy - b * sx) / n;
      double amp = 0, fh = 0, sh = 0;
      for (long i = 0; i < n; ++i) { amp = std::max(amp, std::abs(e[i] - a - b * double(i) / steps)); if (i < n/2) fh = std::max(fh, std::abs(e[i])); else sh = std::max(sh, std::abs(e[i])); }
      std::printf("drift %s N %d contacts %zu..%zu slope*T %.3e amplitude %.3e  max first half %.3e second half %.3e %.2fs\n",
                  persistent ? "persistent" : "colliding", N, tr.contacts_min, tr.contacts_max, b, amp, fh, sh, secs);
    }
  }
}

TEST(Explore, DriftSeries) {
  for (std::uint64_t seed : {1, 2, 3}) {
    FccRecipe r{{2, 2, 3}, 3, 5, 30, 1500, seed};
    auto s = build_fcc<double>(r);
    double k = stiffness<double>();
    double period = 2 * M_PI / omega_bound(s, k);
    auto p = params<Spring>(k, 0.0, 0.0);
    for (int N : {20, 28, 40, 80}) {
      long steps = 20000;
      auto tr = run<Spring>(s, p, period / N, steps);
      std::printf("seed %lu N %2d:", seed, N);
      for (long i = 0; i <= steps; i += 2000) std::printf(" %+.2e", double(tr.E[i] / tr.E[0] - 1));
      std::printf("\n");
    }
  }
}

template <class T> void time_type(const char* name) {
  FccRecipe r{{2, 2, 3}, 20, 2, 1, 200, 1};
  auto s = build_fcc<T>(r);
  T k = stiffness<T>();
  T period = 2 * pi<T>() / omega_bound(s, k);
  auto p = params<Paper>(k, T(1), T(1) / 10);
  Simulation<Paper, T> sim(s, p, period / 40);
  auto t0 = std::chrono::steady_clock::now();
  for (int i = 0; i < 200; ++i) sim.step();
  auto t1 = std::chrono::steady_clock::now();
  for (int i = 0; i < 200; ++i) { auto sn = snapshot(sim); (void)sn; }
  auto t2 = std::chrono::steady_clock::now();
  std::printf("%s: step %.1f us snapshot %.1f us\n", name, std::chrono::duration<double>(t1 - t0).count() / 200 * 1e6,
              std::chrono::duration<double>(t2 - t1).count() / 200 * 1e6);
}
TEST(Explore, Timing) {
  time_type<double>("double");
  time_type<long double>("long double");
  time_type<float128>("float128");
}
}  // namespace
}  // namespace veridem::physics
