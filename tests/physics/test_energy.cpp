// Energy conservation and energy balance of the velocity-Verlet run.
//
// E = E_kin + E_el (observables/snapshot.hpp), sampled after every whole
// step; h is the time step; P = 2 pi / omega_bound is the period of the
// Gershgorin bound on the fastest mode (physics_support.hpp), and h = P / N.
// Packings: jittered FCC (physics_support.hpp), "persistent" (the contact
// network never changes, so the force is smooth along the trajectory; every
// test checks the contact count stays 6 N) or "colliding" (contacts open
// and close all the time).
//
// Error model, and what each test asserts:
//  * Conservative spring, smooth force: velocity Verlet is symplectic and
//    second order; E_n - E_0 = h^2 e2(t_n) + O(h^4), a bounded oscillation
//    (backward error analysis: the modified energy H + O(h^2) is conserved
//    with no secular term).  -> observed order 2 when h is halved, no drift.
//    Sharper: E + h^2 H2 (ShadowEnergy below) is conserved to O(h^4).
//  * Contacts opening and closing: the spring force k delta is continuous
//    but its derivative jumps at delta = 0, so the modified energy jumps by
//    O(h^2) (a phase-dependent amount, derived below) at each event: still
//    O(h^2) over a fixed time, with a phase-dependent constant. -> after
//    removing the derived jumps, the residual is O(h^3).
//  * Dissipation on a smooth (persistent) network: the dashpot and the
//    background force see the half-step velocity v(t - h/2) (LAMMPS
//    convention, docs/model.md).  To first order that is the force at v(t)
//    plus gamma (h/2) dv/dt, so the balance E_n - E_0 + W_n (W the trapezoid
//    integral of the dissipation rate D) is only FIRST order, with the
//    leading term (h/4) (D_n - D_0): for the background force on particle p,
//    (gamma_b h / 2) a . v = d/dt [(gamma_b h / 4) |v|^2]; for a dashpot,
//    (gamma h / 2) delta'' delta' = d/dt [(gamma h / 4) delta'^2].  Measured:
//    the raw residual's observed order tends to 1 (1.04 at N = 160), and the
//    corrected residual R_c = E_n - E_0 + W_n - (h/4)(D_n - D_0) has order 2.
//    (The dashpot's turning work of test 5, O(h), is there too but tiny:
//    with the network's small tangential speeds it changed R_c at N = 1280
//    by < 0.5 %, and R_c's order over N = 20 -> 1280 was 1.985 .. 2.025
//    with or without it, 25 dashpot cases.)  -> R_c has observed order 2.
//  * Dissipation with contacts opening and closing: the dashpot force
//    gamma delta' jumps at contact start and end (delta' != 0 there); a jump
//    inside a step gives an O(h) impulse error (theta - 1/2) h [F], and the
//    trapezoid rule an O(h) error in W; these cancel to first order, and
//    what remains first order is the (h/4) D correction cut at each contact's
//    start and end, and the dashpot's reading of the half-step velocity
//    along the current normal, which turns (test 5).  -> with the event
//    terms and the turning work added, second order
//    (first order with contact_end = "force"); with background dissipation
//    alone, R_c minus the spring's crossing error model (shadow term and
//    jumps) second order.
//  * Monotonic decay: E sampled at whole steps is not monotone; it can rise
//    by the O(h^2) Verlet oscillation when the dissipation is weak compared
//    to it (measured: rises up to 3e-6 E_0 with gamma_b = 0.1 kg/s alone at
//    N = 10; none with the paper's dashpot at N >= 20).  -> asserted: the
//    dissipation rate is >= 0 at every sample (exactly, also in floating
//    point: sums of gamma delta'^2, gamma_b |v|^2, and for the force-end
//    clamp -k delta delta' with delta' < 0), and no step raises E by more
//    than the amplitude of E's oscillation in the same run without
//    dissipation (measured: the largest rise is 0.085 of that amplitude).
// Round-off floor of a relative energy error (each order test checks the
// finer error is 1000 times above it, 100 times for the O(h^4) and O(h^3)
// residuals and for test 5's h^2 residual at N = 1280, so the order is
// measurable): an
// overlap delta = r_i + r_j - |l| carries an absolute error ~ 2 eps |l|, so
// E_el carries 2 eps sum_c f_c |l_c| = 2 eps V tr(sigma); over n steps such
// errors enter the trajectory like a random walk: floor = 4 sqrt(n) eps V
// tr(sigma) / E_0.  It is ~1e-12 in double here, far below the h errors.
#include "physics/physics_support.hpp"
#include "physics/shadow_energy.hpp"
#include "veridem/protocol/compiled_models.hpp"

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <cmath>
#include <cstdio>
#include <optional>
#include <sstream>
#include <type_traits>

namespace veridem::physics {
namespace test_energy {

template <class T> struct Trace {
  std::vector<T> E, D;                  // after every whole step (index 0: the initial state)
  std::size_t contacts_min = SIZE_MAX, contacts_max = 0;
  double dissipation_min = 0;           // min D over the run (must be >= 0)
  double virial_max = 0;                // max |V tr sigma| = max sum_c |f l|
  // Spring alone or with background dissipation: after every whole step,
  // h^2 (H2_n - H2_0) minus the predicted crossing jumps so far [J]
  // (ShadowEnergy).
  std::vector<double> shadow_correction;
  // Laws with a dashpot: the event dissipation and the turning rate of
  // DashpotErrorTerms after every whole step [W].
  std::vector<double> event_dissipation, turning_rate;
};

// Spring alone: max_n |S_n - S_0 - sum of predicted crossing jumps| / E_0,
// S = E + h^2 H2.
template <class T> double shadow_residual(const Trace<T>& t) {
  double m = 0;
  for (std::size_t n = 0; n < t.shadow_correction.size(); ++n)
    m = std::max(m, std::abs(double(t.E[n] - t.E[0]) + t.shadow_correction[n]) / double(t.E[0]));
  return m;
}

// The two first-order terms of a dashpot that (h/4)(D_n - D_0) leaves out
// (test 5 explains both), from one walk over the contacts per whole step:
//  * event dissipation: the dissipation rate d_c = (f_n - f_elastic) delta'
//    of each contact at the first whole step it is in contact, summed over
//    the contacts that started, minus d_c at the last whole step, summed
//    over those that ended, since the start of the run [W];
//  * turning rate: sum_c (f_n - f_elastic) |w_t|^2 / |l| over the contacts
//    of the current state [W], w = v_j - v_i and w_t = w - (n.w) n its part
//    perpendicular to the contact's direction n (a box at rest).
template <class M, class T> class DashpotErrorTerms {
 public:
  explicit DashpotErrorTerms(const Simulation<M, T>& sim) : sim_(sim) { pairs_ = contacts(); }
  // Walks the state after a step: the event dissipation so far.
  double after_step() {
    auto now = contacts();
    for_each_contact_change(
        pairs_, now, [&](const auto& ended) { total_ -= ended.second; }, [&](const auto& started) { total_ += started.second; });
    pairs_ = std::move(now);
    return total_;
  }
  // Of the state walked last (the initial one before any after_step).
  double turning_rate() const { return turning_rate_; }

 private:
  using Pairs = std::vector<std::pair<std::pair<std::size_t, std::size_t>, double>>;
  // The contacts with their d_c, sorted by pair; sets turning_rate_.
  Pairs contacts() {
    using Law = typename M::contact_law;
    const auto& p = sim_.params();
    const System<T>& s = sim_.system();
    Pairs out;
    turning_rate_ = 0;
    for_each_contact<M>(s, sim_.cells(), p, [&](std::size_t i, std::size_t j, const Vec3<T>&, const PairGeometry<T>& g,
                                                const T& f_n) {
      const T dashpot = f_n - Law::elastic_force(g, p.contact);
      const Vec3<T> w = s.particles.velocity[j] - s.particles.velocity[i];
      const T nw = g.normal.dot(w);
      out.push_back({{i, j}, double(dashpot * g.overlap_rate)});
      turning_rate_ += double(dashpot * (w.squaredNorm() - nw * nw) / g.distance);
    });
    std::sort(out.begin(), out.end());
    return out;
  }

  const Simulation<M, T>& sim_;
  Pairs pairs_;
  double total_ = 0, turning_rate_ = 0;
};

template <class M, class T>
Trace<T> run(const System<T>& s0, const typename M::template Params<T>& p, const T& h, long steps,
             Scheme scheme = Scheme::velocity_verlet) {
  Simulation<M, T> sim(s0, p, h, scheme);
  Trace<T> tr;
  tr.E.reserve(steps + 1), tr.D.reserve(steps + 1);
  std::optional<ShadowEnergy<M, T>> shadow;
  std::optional<DashpotErrorTerms<M, T>> dashpot;
  if constexpr (M::contact_law::reads_overlap_rate) dashpot.emplace(sim);
  if constexpr (std::is_same_v<M, Spring> || std::is_same_v<M, SpringBackground>)
    if (scheme == Scheme::velocity_verlet) shadow.emplace(sim);  // the shadow energy is velocity Verlet's
  for (long n = 0; n <= steps; ++n) {
    if (n) sim.step();
    const Snapshot<T> snap = snapshot(sim);
    tr.E.push_back(snap.kinetic_energy + snap.elastic_energy);
    if (shadow) tr.shadow_correction.push_back(n ? shadow->correction_after_step() : 0.0);
    tr.D.push_back(snap.dissipation_rate);
    if (dashpot) {
      tr.event_dissipation.push_back(n ? dashpot->after_step() : 0.0);
      tr.turning_rate.push_back(dashpot->turning_rate());
    }
    tr.contacts_min = std::min(tr.contacts_min, snap.contacts);
    tr.contacts_max = std::max(tr.contacts_max, snap.contacts);
    tr.dissipation_min = std::min(tr.dissipation_min, double(snap.dissipation_rate));
    tr.virial_max = std::max(tr.virial_max, std::abs(double(snap.stress.trace() * sim.system().box.volume())));
  }
  return tr;
}

// max_n |E_n - E_0| / E_0
template <class T> double max_energy_error(const Trace<T>& t) {
  double m = 0;
  for (const T& e : t.E) m = std::max(m, std::abs(double((e - t.E[0]) / t.E[0])));
  return m;
}

struct Balance {
  double raw = 0;        // max_n |E_n - E_0 + W_n| / E_0
  double corrected = 0;  // max_n |R_c| / E_0, R_c = E_n - E_0 + W_n - (h/4)(D_n - D_0)
  double shadowed = 0;   // max_n |R_c + shadow correction| / E_0 (traces that have it)
  double with_events = 0;  // max_n |R_e| / E_0, R_e = R_c + (h/4) event dissipation - (h/2) turning work (traces that have them)
  double rise = 0;       // max_n (E_{n+1} - E_n), absolute [J]
};

template <class T> Balance balance(const Trace<T>& t, const T& h) {
  Balance b;
  T work = 0;
  double turning = 0;
  for (std::size_t n = 1; n < t.E.size(); ++n) {
    work += h * (t.D[n - 1] + t.D[n]) / 2;  // trapezoid over every step
    if (!t.turning_rate.empty()) turning += double(h) * (t.turning_rate[n - 1] + t.turning_rate[n]) / 2;
    const T raw = t.E[n] - t.E[0] + work;
    const T corrected = raw - h / 4 * (t.D[n] - t.D[0]);
    b.raw = std::max(b.raw, std::abs(double(raw / t.E[0])));
    b.corrected = std::max(b.corrected, std::abs(double(corrected / t.E[0])));
    if (!t.event_dissipation.empty())
      b.with_events = std::max(b.with_events, std::abs((double(corrected) + double(h) / 4 * t.event_dissipation[n] -
                                                        double(h) / 2 * turning) / double(t.E[0])));
    if (!t.shadow_correction.empty())
      b.shadowed = std::max(b.shadowed, std::abs((double(corrected) + t.shadow_correction[n]) / double(t.E[0])));
    b.rise = std::max(b.rise, double(t.E[n] - t.E[n - 1]));
  }
  return b;
}

template <class T> double floor_of(const Trace<T>& t, long steps) {
  return 4 * std::sqrt(double(steps)) * double(eps<T>()) * t.virial_max / double(t.E[0]);
}

template <class T> T period_of(const System<T>& s) { return 2 * pi<T>() / omega_bound(s, stiffness<T>()); }

template <class T> void log_system(const System<T>& s, const std::string& effects = "linear_spring = { k = 1e8 }\n") {
  RC_LOG() << "scene (first state; the time step of the failing run is printed above, not in the scene):\n"
           << testing::as_scene_toml(s, effects);
}

// A persistent FCC network keeps its 6 N contacts at every step of the run.
template <class T> void assert_network_persists(const Trace<T>& t, const System<T>& s) {
  RC_ASSERT(t.contacts_min == 6 * s.particles.size());
  RC_ASSERT(t.contacts_max == 6 * s.particles.size());
}

// Observed order window: err(h) = C h^2 (1 + a (omega h)^2 + s(h)), where
// s(h) <= (2 omega h)^2 / 8 is the relative amount by which a grid of
// spacing h can miss the peak of an oscillation of frequency <= 2 omega (E
// oscillates at twice the mode frequencies).  At N = 20, omega h <= 2 pi/20
// = 0.31 for the bound frequency (the true fastest mode is slower), so for a
// coefficient |a| <= 1 the observed order log2(err(h)/err(h/2)) lies within
// (0.1 + 0.05)/ln 2 ~ 0.2 of 2.  Measured: |p - 2| <= 0.03.
constexpr double order_low = 1.8, order_high = 2.2;

// The spring-only FCC network of `recipe` run for `periods` periods at h = P/20
// and at h/2 by `scheme`: both traces, their energy errors and the observed
// order log2(err(h)/err(h/2)); the floor is the finer run's.
template <class T> struct HalvedRuns {
  System<T> s;
  T period;
  Trace<T> coarse, fine;
  double e_coarse, e_fine, order, floor;
};

template <class T> HalvedRuns<T> halved_spring_runs(const FccRecipe& recipe, int periods, Scheme scheme) {
  const System<T> s = build_fcc<T>(recipe);
  const T period = period_of(s);
  const auto p = params<Spring>(stiffness<T>(), T(0), T(0));
  const int n = 20;
  Trace<T> coarse = run<Spring>(s, p, period / n, long(periods) * n, scheme);
  Trace<T> fine = run<Spring>(s, p, period / (2 * n), long(periods) * 2 * n, scheme);
  const double e_coarse = max_energy_error(coarse), e_fine = max_energy_error(fine);
  const double floor = floor_of(fine, long(periods) * 2 * n);
  return {s, period, std::move(coarse), std::move(fine), e_coarse, e_fine, std::log2(e_coarse / e_fine), floor};
}

// 1. Conservation to second order (spring only, persistent network).
template <class T> void check_second_order(const FccRecipe& recipe, int periods) {
  const HalvedRuns<T> h = halved_spring_runs<T>(recipe, periods, Scheme::velocity_verlet);
  const auto& [s, period, coarse, fine, e_coarse, e_fine, order, floor] = h;
  RC_LOG() << precision_name<T>() << ": N = " << s.particles.size() << ", contacts " << fine.contacts_min << ".."
           << fine.contacts_max << ", max |E - E0| / E0 = " << e_coarse << " (h), " << e_fine
           << " (h/2), observed order " << order << ", floor " << floor << "\n";
  RC_LOG() << std::hexfloat << "P = " << double(period) << " s, h = P / N\n" << std::defaultfloat;
  log_system(s);
  // The setting: a smooth force (no contact opened or closed) ...
  assert_network_persists(coarse, s), assert_network_persists(fine, s);
  // ... and a time-step error far above round-off, so the order is measurable.
  Measurements::record("energy order, conservative, " + std::string(precision_name<T>()), order);
  RC_ASSERT(e_fine > 1000 * floor);
  RC_ASSERT(order >= order_low);
  RC_ASSERT(order <= order_high);
  // The shadow energy S = E + h^2 H2 is conserved to O(h^4): the same window
  // derivation, centred on 4.  Its residual must be 100 floors up (1 % noise,
  // < 0.02 in the order), which holds in long double (floor ~1e-15) but not
  // in double: there the residual at h/2 is ~2e-10 against a floor of ~4e-12,
  // so the O(h^4) claim is checked in the extended precision only.
  const double coarse_shadow = shadow_residual(coarse), fine_shadow = shadow_residual(fine);
  const double shadow_order = std::log2(coarse_shadow / fine_shadow);
  RC_LOG() << "shadow residual " << coarse_shadow << " (h), " << fine_shadow << " (h/2), order "
           << shadow_order << "\n";
  Measurements::record("shadow energy order, persistent, " + std::string(precision_name<T>()), shadow_order);
  if (!(eps<T>() < T(1) / 100000000000000000)) return;  // double: not measurable (above)
  RC_ASSERT(fine_shadow > 100 * floor);
  RC_ASSERT(shadow_order >= 4 - (order_high - 2));
  RC_ASSERT(shadow_order <= 4 + (order_high - 2));
}

RC_GTEST_PROP(Energy, ConservedToSecondOrderInDouble, ()) {
  check_second_order<double>(*persistent_fcc_recipes(), 10);
}
// long double: 2x2x2 cells (32 spheres) and 6 periods keep it to seconds.
RC_GTEST_PROP(Energy, ConservedToSecondOrderInLongDouble, ()) {
  check_second_order<long double>(*persistent_fcc_recipes(2), 6);
}

// 1b. The event scheme (rk4_events, docs/accuracy-cost.md) on the same smooth
// network: classical RK4 has a local error O(h^5) per step, so over a fixed
// time its energy error is O(h^4), at least fourth order; it is not
// symplectic, so the error grows with time instead of staying bounded.  For a
// linear network the h^5 term of the energy cancels (|R(i omega h)|^2 =
// 1 - (omega h)^6/72 + ..., R the RK4 amplification factor) and the order
// is 5; the contacts' geometric nonlinearity brings in the h^4 term.  The
// window is the one above, around [4, 5]: any scheme of lower order (a
// velocity-Verlet step in disguise: 2) fails it.
template <class T> void check_event_scheme_order(const FccRecipe& recipe, int periods) {
  const HalvedRuns<T> h = halved_spring_runs<T>(recipe, periods, Scheme::rk4_events);
  const auto& [s, period, coarse, fine, e_coarse, e_fine, order, floor] = h;
  RC_LOG() << precision_name<T>() << " rk4_events: N = " << s.particles.size() << ", max |E - E0| / E0 = " << e_coarse
           << " (h), " << e_fine << " (h/2), observed order " << order << "\n";
  log_system(s);
  assert_network_persists(coarse, s), assert_network_persists(fine, s);
  Measurements::record("energy order, rk4_events, " + std::string(precision_name<T>()), order);
  RC_ASSERT(e_fine > 1000 * floor);
  RC_ASSERT(order >= 4 - (order_high - 2));
  RC_ASSERT(order <= 5 + (order_high - 2));
}

// In long double: at N = 40 the error of a nearly linear network (small
// speeds, no jitter) is down to ~1e-10, only ~40 double floors.
RC_GTEST_PROP(Energy, EventSchemeIsAtLeastFourthOrderInLongDouble, ()) {
  check_event_scheme_order<long double>(*persistent_fcc_recipes(2), 6);
}

// 2. Contacts opening and closing (spring only), N = 20 against N = 1280.
// The energy error is still O(h^2), but its constant depends on where in a
// step each contact starts and ends (the jumps J of ShadowEnergy, up to k
// h^2 delta'^2 / 8 each): measured, N^2 err(N) varies non-monotonically by
// up to a factor 1.8 as N goes from 20 to 320, and the observed order over
// an 8-fold refinement ranged 1.65 .. 2.29 over the cases (a two-point
// order window, or a bound C / N^2 from coarse N, both failed on it).  What
// is asserted instead is the error model itself: after subtracting the
// shadow term h^2 (H2_n - H2_0) and the predicted jump of every crossing,
// the residual is C(h) h^3 (the other forces during a crossing step, plus
// the smooth O(h^4)), where C(h) is again phase-dependent: within one case,
// N^3 times the residual at N = 20, 40, .., 1280 varies non-monotonically by
// a factor rho <= 3.48 (800 cases).  So the observed order over a
// refinement R lies within ln(rho) / ln(R) of 3, and an unexplained O(h^2)
// effect (a wrong jump formula) gives an order within ln(rho) / ln(R) of 2;
// the threshold 2.5, halfway, tells the two apart while rho < R^0.5.
// R = 64 allows rho < 8, over twice the largest measured (R = 8 allowed
// 2.83, and a case with rho = 3.0 failed it).  At N = 1280 the residual is
// ~1e-10 E_0, only 4 .. 40 double floors, so the runs are in long double
// (floor 2048 times lower).  Measured: residual order 2.77 .. 3.23 over
// 800 cases; with either term of the jump formula left out, 1.82 .. 2.11.
double observed_order(double coarse, double fine, int refinement) { return std::log(coarse / fine) / std::log(double(refinement)); }

RC_GTEST_PROP(Energy, CollidingPackingMatchesTheCrossingErrorModelInLongDouble, ()) {
  using T = long double;
  const FccRecipe recipe = *colliding_fcc_recipes(2);
  const System<T> s = build_fcc<T>(recipe);
  const T period = period_of(s);
  const auto p = params<Spring>(stiffness<T>(), T(0), T(0));
  const int periods = 5, n = 20, refinement = 64;
  const Trace<T> coarse = run<Spring>(s, p, period / n, long(periods) * n);
  const Trace<T> fine = run<Spring>(s, p, period / (refinement * n), long(periods) * refinement * n);
  const double e_coarse = max_energy_error(coarse), e_fine = max_energy_error(fine);
  const double order = observed_order(e_coarse, e_fine, refinement);
  const double coarse_shadow = shadow_residual(coarse), fine_shadow = shadow_residual(fine);
  const double residual_order = observed_order(coarse_shadow, fine_shadow, refinement);
  RC_LOG() << "max |E - E0| / E0 = " << e_coarse << " (N = " << n << "), " << e_fine << " (N = " << refinement * n
           << "), observed order " << order << "; residual after the error model " << coarse_shadow << ", "
           << fine_shadow << ", observed order " << residual_order << "; contacts " << fine.contacts_min
           << ".." << fine.contacts_max << "\n";
  RC_LOG() << std::hexfloat << "P = " << double(period) << " s, h = P / N\n" << std::defaultfloat;
  log_system(s);
  Measurements::record("energy order, colliding, N 20 -> 1280 (not asserted)", order);
  Measurements::record("energy residual order after shadow + crossing jumps, colliding, N 20 -> 1280", residual_order);
  Measurements::record("N^3 residual after shadow + crossing jumps, colliding, N = 1280",
                       fine_shadow * std::pow(refinement * n, 3));
  RC_ASSERT(fine.contacts_max > fine.contacts_min);  // contacts did open and close
  RC_ASSERT(fine_shadow > 100 * floor_of(fine, long(periods) * refinement * n));
  RC_ASSERT(residual_order >= 2.5);
}

// 3. No drift over long runs (persistent network, 20000 steps at N = 20).
// The error e_n = E_n / E_0 - 1 is fitted by a + b t_n / t_end; the secular
// change b is compared with the oscillation amplitude A = max |e - fit|.
// Bound: a bounded quasi-periodic error whose slowest component has period
// P_s gives |b| of order A P_s / t_end.  The run spans 1000 bound periods P;
// the slowest lattice modes are within a factor L / (2 d) <= 4.3 of the
// fastest, but E's error also oscillates at difference frequencies (beats),
// which can be slower; |b| <= A / 20 allows components up to t_end / 20 =
// 50 P.  A real drift (a non-symplectic or inconsistent step) grows
// linearly, ~ n h^3 per step, and would exceed A within a few thousand
// steps.  Round-off adds a random walk below the floor 4 sqrt(n) eps V
// tr(sigma) / E_0 ~ 1e-11 at n = 20000 in double, against A ~ 3e-6.
// Measured: |b| / A = 4e-4 .. 8e-4 (double), 8e-5 (long double), printed.
template <class T> void check_no_drift(const FccRecipe& recipe) {
  const System<T> s = build_fcc<T>(recipe);
  const T period = period_of(s);
  const auto p = params<Spring>(stiffness<T>(), T(0), T(0));
  const long steps = 20000;
  const Trace<T> t = run<Spring>(s, p, period / 20, steps);
  ASSERT_EQ(t.contacts_min, 6 * s.particles.size());
  ASSERT_EQ(t.contacts_max, 6 * s.particles.size());
  // Least-squares line through (x_n, e_n), x_n = n / steps in [0, 1].
  const double count = double(t.E.size());
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  std::vector<double> e(t.E.size());
  for (std::size_t n = 0; n < t.E.size(); ++n) {
    e[n] = double((t.E[n] - t.E[0]) / t.E[0]);
    const double x = double(n) / steps;
    sx += x, sy += e[n], sxx += x * x, sxy += x * e[n];
  }
  const double b = (count * sxy - sx * sy) / (count * sxx - sx * sx), a = (sy - b * sx) / count;
  double amplitude = 0;
  for (std::size_t n = 0; n < e.size(); ++n) amplitude = std::max(amplitude, std::abs(e[n] - a - b * double(n) / steps));
  std::printf("[%s] %zu spheres, 20000 steps at P/20: secular change b = %.3e, amplitude A = %.3e, |b|/A = %.2e\n",
              std::string(precision_name<T>()).c_str(), s.particles.size(), b, amplitude, std::abs(b) / amplitude);
  EXPECT_LE(std::abs(b), amplitude / 20);
}

TEST(Energy, NoDriftOverTwentyThousandStepsInDouble) {
  check_no_drift<double>(FccRecipe{{2, 2, 3}, 20, 2, 1, 200, 1});
  check_no_drift<double>(FccRecipe{{3, 2, 2}, 12, 1, 0, 150, 2});
}
TEST(Energy, NoDriftOverTwentyThousandStepsInLongDouble) {
  check_no_drift<long double>(FccRecipe{{2, 2, 2}, 25, 3, 1, 100, 3});
}

// 4. Dissipation on a persistent network: one of the four dissipative
// models, gamma = 0.1 .. 5 kg/s (paper: 1), gamma_b = 0.1 .. 10 kg/s (paper:
// 0.1).  Asserts: D >= 0 at every sample; the corrected balance residual
// R_c has observed order in [1.8, 2.2] (same derivation as test 1: the
// dissipative terms add gamma h / m <= 0.02 to the relative O(h^2) terms);
// no step raises E by more than A_cons = max |E_n - E_0| of the same system
// and h without dissipation.  Measured: corrected order 1.98 .. 2.04, raw
// order 0.39 .. 3.4 (not asserted: first order plus cancellations).
struct DissipativeCase {
  int model;  // 0 background, 1 dashpot, 2 dashpot with force end, 3 paper (dashpot + background)
  int gamma_tenths, gamma_b_tenths;
};
void showValue(const DissipativeCase& c, std::ostream& os) {
  static const char* names[] = {"background", "dashpot", "dashpot (force end)", "dashpot + background"};
  os << names[c.model] << ", gamma = " << c.gamma_tenths / 10.0 << " kg/s, gamma_b = " << c.gamma_b_tenths / 10.0
     << " kg/s";
}
std::string effects_of(const DissipativeCase& c) {
  std::ostringstream out;
  out << "linear_spring = { k = 1e8 }\n";
  if (c.model != 0) out << "normal_dashpot = { gamma = " << c.gamma_tenths << "e-1 }\n";
  if (c.model == 0 || c.model == 3) out << "background_dissipation = { gamma_b = " << c.gamma_b_tenths << "e-1 }\n";
  if (c.model == 2) out << "contact_end = \"force\"\n";
  return out.str();
}
rc::Gen<DissipativeCase> dissipative_cases() {
  return rc::gen::apply([](int m, int g, int gb) { return DissipativeCase{m, g, gb}; }, rc::gen::inRange(0, 4),
                        rc::gen::inRange(1, 51), rc::gen::inRange(1, 101));
}

template <class M, class T> void check_balance(const System<T>& s, const DissipativeCase& c, int periods) {
  const T period = period_of(s);
  const T gamma = T(c.gamma_tenths) / 10, gamma_b = T(c.gamma_b_tenths) / 10;
  const auto p = params<M>(stiffness<T>(), gamma, gamma_b);
  const int n = 20;
  const T h = period / n;
  const Trace<T> coarse = run<M>(s, p, h, long(periods) * n);
  const Trace<T> fine = run<M>(s, p, h / 2, long(periods) * 2 * n);
  const Trace<T> conservative = run<Spring>(s, params<Spring>(stiffness<T>(), T(0), T(0)), h, long(periods) * n);
  const Balance bc = balance(coarse, h), bf = balance(fine, T(h / 2));
  const double order = std::log2(bc.corrected / bf.corrected);
  const double oscillation = max_energy_error(conservative) * double(conservative.E[0]);
  RC_LOG() << precision_name<T>() << ": E " << double(coarse.E[0]) << " -> " << double(coarse.E.back())
           << " J; corrected residual " << bc.corrected << " (h), " << bf.corrected << " (h/2), order " << order
           << "; raw residual " << bc.raw << ", " << bf.raw << ", order " << std::log2(bc.raw / bf.raw)
           << "; max rise per step " << bc.rise << " J vs conservative oscillation " << oscillation << " J\n";
  RC_LOG() << std::hexfloat << "P = " << double(period) << " s, h = P / N\n" << std::defaultfloat;
  log_system(s, effects_of(c));
  for (const Trace<T>* t : {&coarse, &fine}) {
    assert_network_persists(*t, s);
    RC_ASSERT(t->dissipation_min >= 0.0);
  }
  const std::string tag = std::string(precision_name<T>());
  Measurements::record("balance order, corrected, persistent, " + tag, order);
  Measurements::record("balance order, raw, persistent, " + tag, std::log2(bc.raw / bf.raw));
  Measurements::record("max rise per step / conservative oscillation, " + tag, std::max(bc.rise, bf.rise) / oscillation);
  RC_ASSERT(bf.corrected > 1000 * floor_of(fine, long(periods) * 2 * n));
  RC_ASSERT(order >= order_low);
  RC_ASSERT(order <= order_high);
  RC_ASSERT(bc.rise <= oscillation);
  RC_ASSERT(bf.rise <= oscillation);
}

template <class T> void check_balance_any(const FccRecipe& recipe, const DissipativeCase& c, int periods) {
  const System<T> s = build_fcc<T>(recipe);
  switch (c.model) {
    case 0: check_balance<SpringBackground>(s, c, periods); break;
    case 1: check_balance<SpringDashpot>(s, c, periods); break;
    case 2: check_balance<SpringDashpotForceEnd>(s, c, periods); break;
    default: check_balance<Paper>(s, c, periods); break;
  }
}

RC_GTEST_PROP(Energy, DissipatedWorkBalancesToSecondOrderInDouble, ()) {
  check_balance_any<double>(*persistent_fcc_recipes(2), *dissipative_cases(), 10);
}
RC_GTEST_PROP(Energy, DissipatedWorkBalancesToSecondOrderInLongDouble, ()) {
  check_balance_any<long double>(*persistent_fcc_recipes(2), *dissipative_cases(), 4);
}

// 5. Dissipation with contacts opening and closing, over an 8-fold
// refinement of h (64-fold for a dashpot ending at zero overlap), on the corrected residual R_c or on what each model's
// error model leaves of it (the raw residual mixes the smooth first-order
// term (h/4) dD with O(h^2) terms that can cancel at one N and not at
// another: N |R| went 17.5, 17.5, 9.5, 9.8 at N = 20, 23, 27, 31 and 18.7
// at N = 80 in one case).
//  * background dissipation only: the background force is continuous (only
//    the spring's derivative jumps, as in test 2), so R_c is O(h^2), but
//    with test 2's phase-dependent constant: its observed order over N = 20
//    -> 160 measured 1.78 .. 2.11 (an order window [1.8, 2.2] on it failed
//    for a random seed).  So test 2's error model is removed first: R_s =
//    R_c + h^2 (H2_n - H2_0) - (the crossing jumps), ShadowEnergy with the
//    drag in the forces.  The drag changes each step map by O(gamma_b h /
//    m), so the jump formulas hold to O(h^3), and the drag's own O(h^2)
//    terms (of the kind gamma_b h^2 v.a) are continuous at a crossing, with
//    no jump.  What is left is R_s = c_d gamma_b h^2 + c_3 h^3 (units of h:
//    P / N), c_d gamma_b smooth (the drag's error, accumulated over the
//    run) and c_3 test 2's phase-dependent O(h^3).  Measured: N^2 R_s / E_0
//    = 0.012 .. 0.73 at N = 160, i.e. c_d = 0.05 .. 0.16 s/kg, smallest at
//    gamma_b = 0.1 kg/s (0.012); test 2's c_3 = 0.09 .. 0.45.  So at N the
//    phase-dependent part is at most x = 0.45 / (0.012 N) of the smooth
//    one, and the observed order lies in 2 + log8((1 - x) / (1 + x / 8))
//    .. 2 + log8((1 + x) / (1 - x / 8)).  At N = 160, x <= 0.23: [1.87,
//    2.12], inside test 1's window [1.8, 2.2], which is asserted (N = 20
//    would allow x = 1.9: no window).  Measured at N = 160 -> 1280: 1.973
//    .. 2.045 over 846 cases (six seeds); at N = 20 -> 160, 1.90 .. 2.24.
//    Without the jumps, ctest's seed fails at 1.77 (checked); an O(h)
//    error in the drag (a force at the wrong velocity) gives order 1.
//  * with a dashpot (contacts ending at zero overlap, the paper's law): the
//    force gamma delta' jumps at contact start and end (delta' != 0 there).
//    R_c is then first order (measured: N R_c falls steadily, 0.086 ->
//    0.042 from N = 20 to 160), with two O(h) terms left:
//    - the events.  (h/4)(D_n - D_0) stands for the integral of (gamma h /
//      2) delta'' delta' = d/dt [(gamma h / 4) delta'^2] over each contact
//      while it lasts, so a contact that starts after t_0 or ends before t_n
//      adds (h/4)(d_end - d_start), d = gamma delta'^2 its dissipation rate
//      at its ends, which D_n - D_0 leaves out: the event dissipation
//      (DashpotErrorTerms, d read at the first and last whole step in
//      contact: an O(h^2) error).  The event step's other O(h) errors
//      cancel: for a force that jumps from 0 to gamma delta' at phase theta
//      of the step, the kicks' trapezoid applies an impulse (theta - 1/2) h
//      gamma delta' too large against the motion, an energy error -(theta -
//      1/2) h gamma delta'^2, and W's trapezoid over the step errs by
//      +(theta - 1/2) h gamma delta'^2 (1D, first order).
//    - the turning of the normal.  The dashpot reads the half-step velocity
//      w(t - h/2) along the normal n(t) of the current positions, -n(t) .
//      w(t - h/2) = delta' + (h/2) n . w', whereas the overlap rate half a
//      step back, the lag that (h/4) D accounts for, is delta' - (h/2)
//      delta'' = delta' + (h/2) (n . w' + n' . w), and n' . w = |w_t|^2 /
//      |l| (w_t = w - (n.w) n, perpendicular to n).  So the dashpot force
//      is smaller by gamma (h/2) |w_t|^2 / |l|, the pair loses less energy
//      by that times delta', and E_n - E_0 + W_n gains the turning work
//      (h/2) int sum_c (f_n - f_elastic) |w_t|^2 / |l| dt (DashpotErrorTerms,
//      by the trapezoid over the whole steps).  It is not a total derivative; over
//      a contact that starts and ends at zero overlap with a steady w_t it
//      nearly cancels (int delta' dt = 0), so isolated collisions hardly
//      show it (one pair, head-on or oblique: R_c plus the event terms is
//      O(h^2) alone), but a packing's contacts that open from an initial
//      overlap do not: in the packings here N (R_c + the event terms)
//      tends to 0.002 .. 0.005 as N -> 5120, against 0.04 .. 0.09 for N R_c.
//    R_e = R_c + (h/4)(sum over started contacts of d_start - sum over
//    ended ones of d_end) - (turning work) is then O(h^2) with a
//    phase-dependent constant (test 2's kind), and the constant moves
//    little: N^2 R_e at N = 20, 40, .., 1280 varies within one case by a
//    factor rho <= 1.56 (425 cases, 2026-12-24), so the observed order
//    over N = 20 -> 1280 lies within ln(rho) / ln(64) <= 0.11 of 2:
//    asserted, test 1's window [1.8, 2.2] (it allows rho < 64^0.2 = 2.3).
//    Measured (two seeds, 2026-12-24): 1.942 .. 2.047 over 372 cases with
//    the dashpot, 1.970 .. 2.040 over 53 of the paper's law (dashpot and
//    background).  Without the turning work the order over N = 20 -> 1280
//    was 1.53 .. 2.02 (median 1.90), and ctest's seed fails; without the
//    event terms as well, R_c is first order.
//  * with a dashpot and contact_end = "force": the contact's force reaches
//    zero continuously, but the clamped contact keeps dissipating -k delta
//    delta' with no dashpot lag, which neither (h/4) D nor the event terms
//    describe (with them the order measured 0.14 .. 2.04).  Asserted, on
//    R_c: at least first order, observed order >= 0.8 (the 0.2 margin
//    tolerates the O(h) constant growing by a factor 1.52 from N = 20 to
//    160; measured, it falls in every case: N R_c at N = 160 is below its
//    value at N = 20 in all 188 cases of two seeds, order 1.22 .. 1.96, as
//    R_c approaches its first-order limit from above; six seeds earlier:
//    1.12 .. 1.99).
// D >= 0 at every sample in both runs.
template <class M> void check_colliding_balance(const System<double>& s, const DissipativeCase& c) {
  constexpr bool background_only = std::is_same_v<M, SpringBackground>;
  constexpr bool force_end = std::is_same_v<M, SpringDashpotForceEnd>;
  const double period = period_of(s);
  const auto p = params<M>(stiffness<double>(), c.gamma_tenths / 10.0, c.gamma_b_tenths / 10.0);
  const int periods = 5, n = background_only ? 160 : 20, refinement = background_only || force_end ? 8 : 64;
  const Trace<double> coarse = run<M>(s, p, period / n, long(periods) * n);
  const Trace<double> fine = run<M>(s, p, period / (refinement * n), long(periods) * refinement * n);
  const Balance bc = balance(coarse, period / n), bf = balance(fine, period / (refinement * n));
  // The residual the error model leaves: R_s for the background alone, R_c
  // for the force end, R_e for a dashpot ending at zero overlap.
  const auto residual = [&](const Balance& b) {
    return background_only ? b.shadowed : force_end ? b.corrected : b.with_events;
  };
  const double order = observed_order(residual(bc), residual(bf), refinement);
  const char* name = background_only ? "R_s" : force_end ? "R_c" : "R_e";
  RC_LOG() << name << " = " << residual(bc) << " (N = " << n << "), " << residual(bf) << " (N = " << refinement * n
           << "), observed order " << order << "; R_c " << bc.corrected << ", " << bf.corrected << "; raw " << bc.raw
           << ", " << bf.raw << "; contacts " << fine.contacts_min << ".." << fine.contacts_max << "\n";
  RC_LOG() << std::hexfloat << "P = " << period << " s, h = P / N\n" << std::defaultfloat;
  log_system(s, effects_of(c));
  Measurements::record(std::string("balance order of ") + name + ", colliding, " +
                           (background_only ? "background only" : force_end ? "dashpot, force end" : "dashpot") + ", N " +
                           std::to_string(n) + " -> " + std::to_string(refinement * n),
                       order);
  RC_ASSERT(coarse.dissipation_min >= 0.0);
  RC_ASSERT(fine.dissipation_min >= 0.0);
  RC_ASSERT(fine.contacts_max > fine.contacts_min);
  // 100 floors for R_s at N = 1280 (as for the O(h^3) and O(h^4) residuals:
  // 1 % noise moves the order over 8-fold refinement by < 0.005), 1000 for the others.
  RC_ASSERT(residual(bf) > (background_only ? 100 : 1000) * floor_of(fine, long(periods) * refinement * n));
  if (force_end) {
    RC_ASSERT(order >= 0.8);
  } else {
    RC_ASSERT(order >= order_low);
    RC_ASSERT(order <= order_high);
  }
}

RC_GTEST_PROP(Energy, CollidingDissipativePackingBalancesInDouble, ()) {
  const System<double> s = build_fcc<double>(*colliding_fcc_recipes(2));
  const DissipativeCase c = *dissipative_cases();
  switch (c.model) {
    case 0: check_colliding_balance<SpringBackground>(s, c); break;
    case 1: check_colliding_balance<SpringDashpot>(s, c); break;
    case 2: check_colliding_balance<SpringDashpotForceEnd>(s, c); break;
    default: check_colliding_balance<Paper>(s, c); break;
  }
}

}  // namespace test_energy
}  // namespace veridem::physics
