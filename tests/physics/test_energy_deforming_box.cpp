// Energy balance in a deforming box (docs/model.md "Box deformation",
// "Observables"): the work done by the box closes the balance
//   E_n - E_0 + W_diss,n - W_box,n = 0,   W_box = int -V sigma : Edot dt,
// during isotropic compression and during pure shear, at the order the
// scheme allows.  sigma is the contact stress (compression positive, the
// dashpot part included), Edot = diag(strain rate) (tension positive), so a
// compressing box (Edot < 0) does positive work on a repulsive packing.
//
// Continuous identity.  With peculiar velocities v (m dv/dt = F) and
// dx/dt = v + Edot x, the overlap rate is delta' = -n.(v_j - v_i + Edot l), so
//   dE_el/dt = sum_c k delta delta' = -sum_p F_el,p . v_p - sum_c f_el |l| n.Edot n,
//   dE_kin/dt = sum_p F_p . v_p = -sum_c f (delta' + |l| n.Edot n) - gamma_b sum |v|^2,
// and the sum is dE/dt = -D - V sigma : Edot (D the dissipation rate of the
// snapshot, sigma = (1/V) sum_c f |l| n n).
//
// What the scheme adds (integrate/velocity_verlet.hpp).  The drift
// x + h v(n+1/2) is followed by the box scaling exp(Edot h): a Lie splitting,
// x_{n+1} = x + h (v + Edot x) + (h^2/2)(a + Edot v + Edot^2 x) + (h^2/2) Edot v + O(h^3),
// i.e. each step displaces every sphere by (h^2/2) Edot v more than the exact
// flow, and so changes E_el by -(h^2/2) sum_p F_p . Edot v_p.  With F = m a
// that is a total derivative, -(h^2/4) d/dt sum_p m v.Edot v: over the run the
// balance acquires the bounded first-order term -(h/4)(K_n - K_0),
// K = sum_p m_p v_p . Edot v_p.  The dissipative forces see the half-step
// velocity, which adds -(h/4)(D_n - D_0) (tests/physics/test_energy.cpp,
// test 4).  The box work is integrated by the trapezoid rule over the whole
// steps (O(h^2)).  So the corrected residual
//   R_c = E_n - E_0 + W_diss,n - W_box,n - (h/4)(D_n - D_0) + (h/4)(K_n - K_0)
// is O(h^2) for the spring alone, and its observed order under halving h
// lies in [1.8, 2.2] (test_energy.cpp's window for N = 20: the same
// oscillation-sampling argument).  The raw residual (without the two h/4
// terms) is only first order when those terms are not negligible: printed.
// With the dashpot in a deforming box the half-step dashpot force also does
// work through the box, (gamma h/2) delta'' |l| n.Edot n per contact, not in
// R_c: relative to the dashpot's (h/4) dD term (corrected) it carries an
// extra factor of about |Edot| / omega ~ 1e-5 here (the run's strain over
// its 10 periods, times 2 pi), far below the O(h^2) residual, so the damped
// balances are held to the same order window [1.8, 2.2].  Likewise the
// splitting term (h/4)(K_n - K_0) is ~Edot h ~ 1e-5 of the kinetic energy:
// it is included for the derivation's sake and printed; at these rates it is
// below the residual's resolution (raw and corrected orders agree).  Checked
// by hand at 10-25 times the compression rate (0.02 and 0.05 over the run,
// 2026-12-16): with the derived sign the order is 2.000-2.010 against raw
// 2.014-2.036, with the opposite sign 2.029-2.070.
//
// Settings: a persistent jittered FCC packing (physics_support.hpp; the
// test asserts the contact count stays 6N), a box strain of 2e-3 over the
// run for compression (every overlap grows by about 2e-3 d, 10-20 % of the
// 1.2-2 % overlaps), and for shear a step of 4e-3 then 4e-3 more over the
// run (bond lengths change by at most 4e-3 d in all).
#include "physics/physics_support.hpp"
#include "veridem/protocol/compiled_models.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

namespace veridem::physics {
namespace test_energy_deforming_box {

struct BoxBalance {
  double raw = 0, corrected = 0;  // max_n |residual| / E_0
  double splitting_term = 0;      // max_n (h/4)|K_n - K_0| / E_0
  double box_work = 0;            // W_box at the end / E_0
  std::size_t contacts_min = SIZE_MAX, contacts_max = 0;
  double virial_max = 0;
};

template <class M, class T>
BoxBalance run_deforming(const System<T>& s0, const typename M::template Params<T>& p, const T& h, long steps, const Vec3<T>& rate,
                         const Vec3<T>& initial_step) {
  Simulation<M, T> sim(s0, p, h);
  sim.apply_strain(initial_step);
  sim.set_strain_rate(rate);
  BoxBalance b;
  T E0 = 0, D0 = 0, K0 = 0, P_prev = 0, D_prev = 0, W_box = 0, W_diss = 0;
  for (long n = 0; n <= steps; ++n) {
    if (n) sim.step();
    const Snapshot<T> snap = snapshot(sim);
    const T E = snap.kinetic_energy + snap.elastic_energy, D = snap.dissipation_rate;
    const T V = sim.system().box.volume();
    T power = 0;  // -V sigma : Edot, the box's power on the spheres
    for (int a = 0; a < 3; ++a) power -= V * snap.stress(a, a) * rate[a];
    T K = 0;  // sum_p m v . Edot v
    for (std::size_t i = 0; i < sim.system().particles.size(); ++i)
      for (int a = 0; a < 3; ++a)
        K += sim.system().particles.mass[i] * rate[a] * sim.system().particles.velocity[i][a] * sim.system().particles.velocity[i][a];
    if (n == 0) {
      E0 = E, D0 = D, K0 = K;
    } else {
      W_box += h * (P_prev + power) / 2;  // trapezoid over the step
      W_diss += h * (D_prev + D) / 2;
      const T raw = E - E0 + W_diss - W_box;
      const T corrected = raw - h / 4 * (D - D0) + h / 4 * (K - K0);
      b.raw = std::max(b.raw, std::abs(double(raw / E0)));
      b.corrected = std::max(b.corrected, std::abs(double(corrected / E0)));
      b.splitting_term = std::max(b.splitting_term, std::abs(double(h / 4 * (K - K0) / E0)));
    }
    P_prev = power, D_prev = D;
    b.contacts_min = std::min(b.contacts_min, snap.contacts);
    b.contacts_max = std::max(b.contacts_max, snap.contacts);
    b.virial_max = std::max(b.virial_max, std::abs(double(snap.stress.trace() * V)));
  }
  b.box_work = double(W_box / E0);
  return b;
}

// The round-off floor of test_energy.cpp: 4 sqrt(n) eps V tr(sigma) / E_0.
template <class T> double floor_of(const BoxBalance& b, long steps, double E0) {
  return 4 * std::sqrt(double(steps)) * double(eps<T>()) * b.virial_max / E0;
}

enum class Deformation { compression, pure_shear };
const char* name(Deformation d) { return d == Deformation::compression ? "compression" : "pure shear"; }

template <class T> Vec3<T> strain_rate(Deformation d, const T& magnitude) {
  return d == Deformation::compression ? Vec3<T>(-magnitude, -magnitude, -magnitude) : Vec3<T>(-magnitude, T(0), magnitude);
}

struct Result {
  BoxBalance coarse, fine;
  double order_corrected, order_raw, floor;
};

template <class M> Result check(const FccRecipe& recipe, Deformation deformation, double gamma, double gamma_b) {
  const System<double> s = build_fcc<double>(recipe);
  const double period = 2 * pi<double>() / omega_bound(s, stiffness<double>());
  const int periods = 10, n = 20;
  const bool shear = deformation == Deformation::pure_shear;
  const double t_end = periods * period, total_strain = shear ? 4e-3 : 2e-3;
  const Vec3<double> rate = strain_rate(deformation, total_strain / t_end);
  // shear starts from a pre-sheared state (a step of the same strain): an
  // isotropic stress does no work in a volume-conserving shear, the
  // deviatoric one it carries then does
  const Vec3<double> initial_step = shear ? Vec3<double>(rate * t_end) : Vec3<double>::Zero();
  const auto p = params<M>(stiffness<double>(), gamma, gamma_b);
  Result r;
  r.coarse = run_deforming<M>(s, p, period / n, long(periods) * n, rate, initial_step);
  r.fine = run_deforming<M>(s, p, period / (2 * n), long(periods) * 2 * n, rate, initial_step);
  r.order_corrected = std::log2(r.coarse.corrected / r.fine.corrected);
  r.order_raw = std::log2(r.coarse.raw / r.fine.raw);
  Simulation<M, double> probe(s, p, period / n);
  const Snapshot<double> snap0 = snapshot(probe);
  r.floor = floor_of<double>(r.fine, long(periods) * 2 * n, snap0.kinetic_energy + snap0.elastic_energy);
  std::printf("[measured] %s, gamma %g, gamma_b %g, %zu spheres: W_box = %.4f E_0; corrected residual %.3g (h), %.3g (h/2), "
              "order %.3f; raw %.3g, %.3g, order %.3f; splitting term (h/4)|dK| %.2g; floor %.2g\n",
              name(deformation), gamma, gamma_b, s.particles.size(), r.fine.box_work, r.coarse.corrected, r.fine.corrected,
              r.order_corrected, r.coarse.raw, r.fine.raw, r.order_raw, r.coarse.splitting_term, r.floor);
  for (const BoxBalance* b : {&r.coarse, &r.fine}) {
    EXPECT_EQ(b->contacts_min, 6 * s.particles.size()) << "the contact network must persist";
    EXPECT_EQ(b->contacts_max, 6 * s.particles.size());
  }
  // A relative error q in W_box (a wrong sign: q = 2) leaves q |W_box| in the
  // residual at every h, order ~ 0: with |W_box| >= 1000 times the residual,
  // any q >= 1 % breaks the order window.
  EXPECT_GT(std::abs(r.fine.box_work), 1000 * r.coarse.corrected) << "the box work must matter in the balance";
  EXPECT_GT(r.fine.corrected, 1000 * r.floor) << "the time-step error must be measurable above round-off";
  return r;
}

constexpr FccRecipe recipes[] = {{{2, 2, 3}, 20, 2, 1, 200, 1}, {{3, 2, 2}, 12, 1, 0, 150, 2}};

TEST(EnergyDeformingBox, SpringBalanceClosesToSecondOrderUnderCompressionAndShear) {
  for (const FccRecipe& recipe : recipes)
    for (Deformation d : {Deformation::compression, Deformation::pure_shear}) {
      const Result r = check<Spring>(recipe, d, 0, 0);
      EXPECT_GE(r.order_corrected, 1.8) << name(d);
      EXPECT_LE(r.order_corrected, 2.2) << name(d);
    }
}

TEST(EnergyDeformingBox, DampedBalanceClosesUnderCompressionAndShear) {
  for (const FccRecipe& recipe : recipes)
    for (Deformation d : {Deformation::compression, Deformation::pure_shear}) {
      const Result background = check<SpringBackground>(recipe, d, 0, 0.1);
      const Result paper = check<Paper>(recipe, d, 1, 0.1);
      for (const Result* r : {&background, &paper}) {
        EXPECT_GE(r->order_corrected, 1.8) << name(d);
        EXPECT_LE(r->order_corrected, 2.2) << name(d);
      }
    }
}

}  // namespace test_energy_deforming_box
}  // namespace veridem::physics
