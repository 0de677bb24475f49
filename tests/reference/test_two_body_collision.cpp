// The general two-body solver (two_body_collision.hpp) against the closed
// forms, the energy balance, the equations of motion, symmetries and limits.
//
// Tolerance for event times and restitution: an event is the zero of a modal
// response whose largest term exceeds |slope x t_c| at the zero by about 1/e.
// Underdamped, the response has decayed by e over the contact; overdamped with
// the force end, the terms cosh(W t) and (eta/W) sinh(W t) of delta' cancel to
// a fraction ~ w0^2/(4 eta^2), which is also ~e. Evaluating the response costs
// ~50 roundings (<= 100 eps relative to its largest term), TOMS 748 stops at
// 8 eps and the closed forms carry ~10 eps, so the error is <~ (100/e + 20) eps;
// event_tol(e) = 1000 eps / e keeps a margin of about ten.
#include "reference/collision_closed_form.hpp"
#include "reference/two_body_collision.hpp"

#include "test_support.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

namespace veridem::reference::testing {
namespace test_two_body_collision {

const Real kK(100000000), kRho(2000);
const Real kSmall("0.5e-3"), kLarge("1.5e-3");
const Real kInf = std::numeric_limits<Real>::infinity();

Real event_tol(const Real& e) { return 1000 * kEps / e; }

// Pair with masses m1, m2 and damping set by eta/w0 of the relative motion.
CollisionSetup damped_pair(const Real& m1, const Real& m2, const Real& eta_over_w0, const Real& gamma_b,
                           ContactEnd end) {
  using std::sqrt;
  const Real m_red = m1 * m2 / (m1 + m2);
  const Real gamma = 2 * m_red * eta_over_w0 * sqrt(kK / m_red);
  return {kSmall, kSmall, m1, m2, kK, gamma, gamma_b, Real(0), Real(2), Real("0.3"), end};
}

Real kinetic_energy(const CollisionSetup& s, const TwoBodyState& st) {
  return (s.m1 * st.v1 * st.v1 + s.m2 * st.v2 * st.v2) / 2;
}

// docs/model.md "Binary collision": equal pairs, k = 1e8, gamma = 1, rho = 2000, no gamma_b, by
// the general solver (the table has six significant digits: half a unit of the last).
TEST(TwoBodyCollision, ReproducesTableOfPhysicsFacts) {
  struct Row {
    const char* radius;
    double tc_overlap_us, e_overlap, tc_force_us, e_force;
  };
  const Row rows[] = {{"0.5e-3", 0.227871, 0.804447, 0.217839, 0.812190},
                      {"1.0e-3", 0.643167, 0.926101, 0.633163, 0.927207},
                      {"1.5e-3", 1.181325, 0.959080, 1.171324, 0.959419}};
  const Real micro("1e-6"), half_unit("0.5e-6");
  for (const auto& row : rows) {
    const Real r(row.radius);
    const auto overlap = TwoBodyCollision(sphere_pair(r, r, kRho, kK, Real(1), Real(0), ContactEnd::overlap))
                             .result(TwoBodyCollision::Work::skip);
    const auto force = TwoBodyCollision(sphere_pair(r, r, kRho, kK, Real(1), Real(0), ContactEnd::force))
                           .result(TwoBodyCollision::Work::skip);
    EXPECT_TRUE(near(overlap.t_c / micro, Real(row.tc_overlap_us), half_unit));
    EXPECT_TRUE(near(overlap.e, Real(row.e_overlap), half_unit));
    EXPECT_TRUE(near(force.t_c / micro, Real(row.tc_force_us), half_unit));
    EXPECT_TRUE(near(force.e, Real(row.e_force), half_unit));
  }
}

// gamma_b = 0, any mass ratio: the general solver reproduces t_c, e, t_max and
// delta_max of the closed forms in all damping regimes.
TEST(TwoBodyCollision, MatchesClosedFormsWithoutBackgroundDamping) {
  using std::sqrt;
  const Real m = mass_of_sphere(kSmall, kRho);
  const std::vector<Real> ratios{Real(0),      Real("0.05"),  Real("0.3"), Real("0.7"), 1 / sqrt(Real(2)), Real("0.72"),
                                 Real("0.95"), Real("0.999"), Real(1),     Real("1.3"), Real(4),           Real(20)};
  for (const Real& mass_ratio : {Real(1), Real("3.7")}) {
    for (const Real& ratio : ratios) {
      for (const auto end : {ContactEnd::overlap, ContactEnd::force}) {
        const CollisionSetup s = damped_pair(m, mass_ratio * m, ratio, Real(0), end);
        SCOPED_TRACE("eta/w0 = " + str(ratio) + ", m2/m1 = " + str(mass_ratio) +
                     (end == ContactEnd::overlap ? ", overlap end" : ", force end"));
        const Real m_red = reduced_mass(s);
        const Real v0 = s.v1 - s.v2;
        const CollisionResult r = TwoBodyCollision(s).result(TwoBodyCollision::Work::skip);
        const Real t_c = end == ContactEnd::overlap ? underdamped_contact_time_overlap(m_red, s.k, s.gamma)
                                                    : contact_time_force(m_red, s.k, s.gamma);
        const Real e = restitution(m_red, s.k, s.gamma, end);
        if (t_c == kInf) {
          EXPECT_EQ(r.t_c, kInf);
          EXPECT_EQ(r.e, Real(0));
        } else {
          EXPECT_TRUE(near_rel(r.t_c, t_c, event_tol(e)));
          EXPECT_TRUE(near_rel(r.e, e, event_tol(e)));
        }
        EXPECT_EQ(r.t_start, Real(0));
        // The maximum is a simple zero of delta' with slope ~ v0 w0, but when
        // overdamped delta' = v0 e^{-eta t}[cosh(W t) - (eta/W) sinh(W t)] cancels
        // to ~ w0^2/(4 eta^2) of its terms: 1000 eps (1 + 4 eta^2/w0^2).
        const Real max_tol = 1000 * kEps * (1 + 4 * ratio * ratio);
        EXPECT_TRUE(near_rel(r.t_max_overlap, max_overlap_time(m_red, s.k, s.gamma), max_tol));
        EXPECT_TRUE(near_rel(r.max_overlap, max_overlap(m_red, s.k, s.gamma, v0), max_tol));
        // Without background damping the force end is at twice the time of maximum overlap.
        if (end == ContactEnd::force) {
          EXPECT_TRUE(near_rel(r.t_c, 2 * r.t_max_overlap, event_tol(e) + max_tol));
        }
      }
    }
  }
}

// Equal masses with background damping: the relative motion sees
// gamma + gamma_b/2 while the force criterion keeps gamma
// (equal_mass_collision_with_background).
TEST(TwoBodyCollision, EqualMassesWithBackgroundMatchDerivedClosedForm) {
  using std::sqrt;
  const Real m = mass_of_sphere(kSmall, kRho);
  struct Case {
    Real eta_over_w0, gamma_b_over_gamma;
  };
  const Case cases[] = {{Real("0.069"), Real("0.1")}, {Real("0.069"), Real(1)}, {Real("0.5"), Real(3)},
                        {Real(2), Real("0.5")},       {Real(3), Real("0.05")}};
  for (const auto& c : cases) {
    for (const auto end : {ContactEnd::overlap, ContactEnd::force}) {
      CollisionSetup s = damped_pair(m, m, c.eta_over_w0, Real(0), end);
      s.gamma_b = c.gamma_b_over_gamma * s.gamma;
      SCOPED_TRACE("eta/w0 = " + str(c.eta_over_w0) + ", gamma_b/gamma = " + str(c.gamma_b_over_gamma));
      const CollisionResult r = TwoBodyCollision(s).result(TwoBodyCollision::Work::skip);
      const auto p = equal_mass_collision_with_background(m, s.k, s.gamma, s.gamma_b, end);
      if (p.t_c == kInf) {
        EXPECT_EQ(r.t_c, kInf);
        continue;
      }
      EXPECT_TRUE(near_rel(r.t_c, p.t_c, event_tol(p.e)));
      EXPECT_TRUE(near_rel(r.e, p.e, event_tol(p.e)));
    }
  }
}

// Substituting gamma -> gamma + gamma_b/2 into the Schwager-Poschel force-end
// formula is wrong: with gamma_b = gamma it misses t_c by about 2 %.
TEST(TwoBodyCollision, NaiveBackgroundSubstitutionFailsForForceEnd) {
  const Real m = mass_of_sphere(kSmall, kRho);
  CollisionSetup s = damped_pair(m, m, Real("0.069"), Real(0), ContactEnd::force);
  s.gamma_b = s.gamma;
  const CollisionResult r = collide(s);
  const Real naive = contact_time_force(m / 2, s.k, s.gamma + s.gamma_b / 2);
  using std::abs;
  EXPECT_GT(abs(naive - r.t_c) / r.t_c, Real("0.01"));
  // The overlap end, where only the dynamics matter, is fine with the substitution.
  s.end = ContactEnd::overlap;
  const CollisionResult ro = collide(s);
  const Real t_overlap = underdamped_contact_time_overlap(m / 2, s.k, s.gamma + s.gamma_b / 2);
  EXPECT_TRUE(near_rel(ro.t_c, t_overlap, event_tol(ro.e)));
}

// KE(0) = KE(end) + k delta_end^2/2 + W_dashpot + W_background, where the works
// are quadratures of the trajectory (to ~1e-46 of their totals, <= KE(0)) and
// KE(end) comes from the end state, shifted by the error of t_c (<~ event_tol
// relative) and carrying ~100 eps rounding. Covers unequal masses, background
// damping, a gap, both ends, overdamping and never-ending contacts (then KE(end)
// is the t -> inf limit: the centre-of-mass energy P^2/(2M) if gamma_b = 0,
// else 0, exactly).
TEST(TwoBodyCollision, EnergyBalanceHolds) {
  const Real m1 = mass_of_sphere(kSmall, kRho), m2 = mass_of_sphere(kLarge, kRho);
  std::vector<CollisionSetup> setups;
  for (const auto end : {ContactEnd::overlap, ContactEnd::force}) {
    setups.push_back({kSmall, kLarge, m1, m2, kK, Real(1), Real("0.1"), Real("1e-5"), Real("0.7"), Real("-0.2"), end});
    CollisionSetup over = damped_pair(m1, m2, Real(3), Real(0), end);
    over.gamma_b = over.gamma * Real("0.3");
    setups.push_back(over);
    setups.push_back(damped_pair(m1, m2, Real(2), Real(0), end));
  }
  // Heavy sphere behind, overdamped, weak background: never ends (overlap end).
  CollisionSetup creep = damped_pair(m2, m1, Real("1.5"), Real(0), ContactEnd::overlap);
  creep.r1 = kLarge;
  creep.gamma_b = creep.gamma / 100;
  setups.push_back(creep);
  for (const auto& s : setups) {
    SCOPED_TRACE("gamma = " + str(s.gamma) + ", gamma_b = " + str(s.gamma_b) +
                 (s.end == ContactEnd::overlap ? ", overlap end" : ", force end"));
    const TwoBodyCollision c(s);
    const CollisionResult r = c.result();
    const Real ke0 = kinetic_energy(s, {Real(0), Real(0), s.v1, s.v2});
    Real ke_end;
    if (r.t_c == kInf) {
      const Real P = s.m1 * s.v1 + s.m2 * s.v2;
      ke_end = (s.gamma_b == 0) ? Real(P * P / (2 * (s.m1 + s.m2))) : Real(0);
    } else {
      ke_end = kinetic_energy(s, r.at_end);
    }
    if (&s == &setups.back()) {
      EXPECT_EQ(r.t_c, kInf);
    }
    const Real balance = ke0 - ke_end - r.elastic_energy_at_end - r.dissipated_dashpot - r.dissipated_background;
    const Real end_state_tol = (r.t_c == kInf) ? Real(0) : Real(2 * event_tol(r.e));
    EXPECT_TRUE(near(balance, Real(0), ke0 * (Real("1e-45") + 1000 * kEps + end_state_tol)));
    EXPECT_GT(r.dissipated_dashpot, Real(0));
  }
}

// The closed-form trajectory satisfies the equations of motion in every phase:
// 4th-order central differences of state_at (step h) against
//   x_i' = v_i,   m1 v1' = -f - gamma_b v1,   m2 v2' = f - gamma_b v2.
// Error bound: truncation h^4 rho^5 |y|/30 with rho ~ w0 the fastest rate, plus
// rounding (18/12) eps |y| / h; tolerance 10x the sum.
TEST(TwoBodyCollision, TrajectorySatisfiesEquationsOfMotion) {
  using std::abs;
  using std::sqrt;
  const Real m1 = mass_of_sphere(kSmall, kRho), m2 = mass_of_sphere(kLarge, kRho);
  for (const auto end : {ContactEnd::overlap, ContactEnd::force}) {
    const CollisionSetup s{kSmall, kLarge, m1, m2, kK, Real(2), Real("0.5"), Real("2e-6"), Real("0.9"), Real("-0.4"), end};
    const TwoBodyCollision c(s);
    const CollisionResult r = c.result();
    const Real rho = sqrt(s.k / reduced_mass(s)) + s.gamma / reduced_mass(s);
    const Real h = r.t_c * Real("1e-11");
    const Real x_scale = s.r1 + s.r2 + s.gap, v_scale = abs(s.v1) + abs(s.v2);
    const Real trunc = h * h * h * h * rho * rho * rho * rho * rho / 30;
    const Real tol_v = 10 * (trunc * x_scale + Real(3) / 2 * kEps * x_scale / h);
    const Real tol_a = 10 * (trunc * v_scale + Real(3) / 2 * kEps * v_scale / h);
    const std::vector<Real> times{r.t_start / 2, r.t_start + r.t_c / 10, r.t_start + r.t_c / 2,
                                  r.t_start + r.t_c * 9 / 10, r.t_start + r.t_c * 3 / 2};
    for (const Real& t : times) {
      ASSERT_LT(t, r.t_recontact);
      const bool in_contact = t > r.t_start && t < r.t_start + r.t_c;
      SCOPED_TRACE("t = " + str(t) + (in_contact ? " (contact)" : " (free flight)"));
      std::array<TwoBodyState, 5> st;
      for (int j = 0; j < 5; ++j) st[j] = c.state_at(t + (j - 2) * h);
      const auto d4 = [&](auto get) { return (-get(st[4]) + 8 * get(st[3]) - 8 * get(st[1]) + get(st[0])) / (12 * h); };
      const TwoBodyState& y = st[2];
      EXPECT_TRUE(near(d4([](const TwoBodyState& q) { return q.x1; }), y.v1, tol_v));
      EXPECT_TRUE(near(d4([](const TwoBodyState& q) { return q.x2; }), y.v2, tol_v));
      const Real delta = s.r1 + s.r2 - (y.x2 - y.x1);
      const Real f = in_contact ? Real(s.k * delta + s.gamma * (y.v1 - y.v2)) : Real(0);
      EXPECT_TRUE(near(d4([](const TwoBodyState& q) { return q.v1; }), (-f - s.gamma_b * y.v1) / s.m1, tol_a));
      EXPECT_TRUE(near(d4([](const TwoBodyState& q) { return q.v2; }), (f - s.gamma_b * y.v2) / s.m2, tol_a));
    }
  }
}

// state_at is continuous at touch and release, the touch happens at delta = 0,
// and at_start/at_end agree with state_at.
TEST(TwoBodyCollision, StateIsContinuousAtPhaseBoundaries) {
  const Real m1 = mass_of_sphere(kSmall, kRho), m2 = mass_of_sphere(kLarge, kRho);
  const CollisionSetup s{kSmall, kLarge, m1, m2, kK, Real(1), Real("0.1"), Real("1e-5"), Real("0.7"), Real("-0.2"),
                         ContactEnd::overlap};
  const TwoBodyCollision c(s);
  const CollisionResult r = c.result();
  const Real x_tol = 16 * kEps * (s.r1 + s.r2 + s.gap);  // a few roundings of positions ~ 2 mm
  const Real v_tol = event_tol(r.e);
  for (const auto& [t, expected] : {std::pair{r.t_start, r.at_start}, std::pair{r.t_start + r.t_c, r.at_end}}) {
    const TwoBodyState a = c.state_at(t);
    EXPECT_TRUE(near(a.x1, expected.x1, x_tol));
    EXPECT_TRUE(near(a.x2, expected.x2, x_tol));
    EXPECT_TRUE(near(a.v1, expected.v1, v_tol));
    EXPECT_TRUE(near(a.v2, expected.v2, v_tol));
    EXPECT_TRUE(near(a.x2 - a.x1, s.r1 + s.r2, x_tol));  // delta = 0 at touch and at release
  }
  // Just before the touch the particles are apart.
  const TwoBodyState before = c.state_at(r.t_start * (1 - Real("1e-10")));
  EXPECT_GT(before.x2 - before.x1, s.r1 + s.r2);
}

// Without background damping the total momentum is conserved exactly.
TEST(TwoBodyCollision, MomentumConservedWithoutBackground) {
  using std::abs;
  const Real m1 = mass_of_sphere(kSmall, kRho), m2 = mass_of_sphere(kLarge, kRho);
  const CollisionSetup s{kSmall, kLarge, m1, m2, kK, Real(3), Real(0), Real(0), Real("1.1"), Real("-0.6"),
                         ContactEnd::force};
  const TwoBodyCollision c(s);
  const CollisionResult r = c.result();
  const Real P0 = m1 * s.v1 + m2 * s.v2;
  for (int j = 0; j <= 10; ++j) {
    const TwoBodyState st = c.state_at(r.t_c * j / 8);
    // Each velocity carries <~ 100 eps of its scale; momentum sums two of them.
    EXPECT_TRUE(near(m1 * st.v1 + m2 * st.v2, P0, 200 * kEps * (m1 * abs(s.v1) + m2 * abs(s.v2))));
  }
}

// Without background damping only the relative velocity matters.
TEST(TwoBodyCollision, GalileanInvarianceWithoutBackground) {
  const Real m1 = mass_of_sphere(kSmall, kRho), m2 = mass_of_sphere(kLarge, kRho);
  CollisionSetup s{kSmall, kLarge, m1, m2, kK, Real(1), Real(0), Real(0), Real(1), Real(-1), ContactEnd::force};
  const CollisionResult a = collide(s);
  s.v1 += Real("3.3");
  s.v2 += Real("3.3");
  const CollisionResult b = collide(s);
  EXPECT_TRUE(near_rel(b.t_c, a.t_c, event_tol(a.e)));
  EXPECT_TRUE(near_rel(b.e, a.e, event_tol(a.e)));
}

// Mirroring x -> -x swaps the particles' roles: (r2, m2, -v2) hits (r1, m1, -v1).
// Exercises the unequal-mass coupling through gamma_b with the opposite sign.
TEST(TwoBodyCollision, MirrorSymmetry) {
  const Real m1 = mass_of_sphere(kSmall, kRho), m2 = mass_of_sphere(kLarge, kRho);
  for (const auto end : {ContactEnd::overlap, ContactEnd::force}) {
    const CollisionSetup s{kSmall, kLarge, m1, m2, kK, Real(1), Real("0.4"), Real("1e-6"), Real("0.5"), Real(-1), end};
    const CollisionSetup mirror{s.r2, s.r1, s.m2, s.m1, s.k, s.gamma, s.gamma_b, s.gap, -s.v2, -s.v1, end};
    const CollisionResult a = collide(s), b = collide(mirror);
    const Real tol = event_tol(a.e);
    EXPECT_TRUE(near_rel(b.t_start, a.t_start, tol));
    EXPECT_TRUE(near_rel(b.t_c, a.t_c, tol));
    EXPECT_TRUE(near_rel(b.e, a.e, tol));
    EXPECT_TRUE(near_rel(b.max_overlap, a.max_overlap, tol));
    EXPECT_TRUE(near_rel(b.dissipated_dashpot, a.dissipated_dashpot, tol + Real("1e-45")));
    EXPECT_TRUE(near_rel(b.dissipated_background, a.dissipated_background, tol + Real("1e-45")));
  }
}

// gamma = gamma_b = 0: elastic, e = 1, t_c = pi sqrt(m_red/k), delta_max = v0 sqrt(m_red/k).
TEST(TwoBodyCollision, ElasticLimit) {
  using std::sqrt;
  const Real m1 = mass_of_sphere(kSmall, kRho), m2 = mass_of_sphere(kLarge, kRho);
  for (const auto end : {ContactEnd::overlap, ContactEnd::force}) {
    const CollisionSetup s{kSmall, kLarge, m1, m2, kK, Real(0), Real(0), Real(0), Real(1), Real(-1), end};
    const CollisionResult r = collide(s);
    const Real t = sqrt(reduced_mass(s) / s.k);
    EXPECT_TRUE(near_rel(r.t_c, boost::math::constants::pi<Real>() * t, event_tol(Real(1))));
    EXPECT_TRUE(near(r.e, Real(1), event_tol(Real(1))));
    EXPECT_TRUE(near_rel(r.max_overlap, 2 * t, event_tol(Real(1))));
    EXPECT_EQ(r.dissipated_dashpot, Real(0));
    EXPECT_EQ(r.dissipated_background, Real(0));
  }
}

// A vanishing background damping with unequal masses (the coupled cubic with
// a0 -> 0) joins continuously onto gamma_b = 0: the background changes t_c at
// first order by at most ~gamma_b t_c / min(m).
TEST(TwoBodyCollision, VanishingBackgroundJoinsClosedForm) {
  const Real m1 = mass_of_sphere(kSmall, kRho), m2 = mass_of_sphere(kLarge, kRho);
  for (const auto end : {ContactEnd::overlap, ContactEnd::force}) {
    const CollisionSetup s{kSmall, kLarge, m1, m2, kK, Real(1), Real("1e-30"), Real(0), Real(1), Real(-1), end};
    const CollisionResult r = collide(s);
    const Real m_red = reduced_mass(s);
    const Real t_c = end == ContactEnd::overlap ? underdamped_contact_time_overlap(m_red, s.k, s.gamma)
                                                : contact_time_force(m_red, s.k, s.gamma);
    const Real e = restitution(m_red, s.k, s.gamma, end);
    const Real tol = 10 * s.gamma_b * t_c / m1 + event_tol(e);
    EXPECT_TRUE(near_rel(r.t_c, t_c, tol));
    EXPECT_TRUE(near_rel(r.e, e, tol));
  }
}

// Overdamped, overlap end: the overlap decays without returning to zero.
TEST(TwoBodyCollision, OverdampedOverlapContactNeverEnds) {
  const Real m = mass_of_sphere(kSmall, kRho);
  const CollisionSetup s = damped_pair(m, m, Real(2), Real(0), ContactEnd::overlap);
  const TwoBodyCollision c(s);
  const CollisionResult r = c.result();
  EXPECT_EQ(r.t_c, kInf);
  EXPECT_EQ(r.e, Real(0));
  EXPECT_EQ(r.t_recontact, kInf);
  Real previous = r.max_overlap;
  // delta decays like e^{-(eta - W) t}: after 100 t_max it is ~1e-9 delta_max,
  // still far above the rounding of the positions (~1e-53 m).
  for (const Real& factor : {Real(2), Real(10), Real(100)}) {
    const TwoBodyState st = c.state_at(r.t_max_overlap * factor);
    const Real delta = s.r1 + s.r2 - (st.x2 - st.x1);
    EXPECT_GT(delta, Real(0));
    EXPECT_LT(delta, previous);
    previous = delta;
  }
}

// Background damping stops each particle after a distance m v/gamma_b, so after
// the contact the pair comes back together iff the rear particle's stopping
// point lies beyond the front one's: delta(inf) = delta_end + (m1 v1 - m2 v2)/gamma_b > 0
// (delta has at most one zero in free flight). A heavy sphere hitting a light
// one at rest does this; equal spheres do not.
TEST(TwoBodyCollision, RecontactAfterBackgroundDampedSeparation) {
  using std::abs;
  const Real m_light = mass_of_sphere(kSmall, kRho), m_heavy = mass_of_sphere(kLarge, kRho);
  struct Case {
    Real r1, r2, m1, m2;
  };
  const Case cases[] = {{kLarge, kSmall, m_heavy, m_light}, {kSmall, kSmall, m_light, m_light}};
  for (const auto& cs : cases) {
    const CollisionSetup s{cs.r1, cs.r2, cs.m1, cs.m2, kK, Real(1), Real("0.1"), Real(0), Real(1), Real(0),
                           ContactEnd::overlap};
    const TwoBodyCollision c(s);
    const CollisionResult r = c.result();
    const Real delta_inf = (s.m1 * r.at_end.v1 - s.m2 * r.at_end.v2) / s.gamma_b;
    EXPECT_EQ(delta_inf > 0, r.t_recontact < kInf);
    if (r.t_recontact < kInf) {
      const TwoBodyState st = c.state_at(r.t_recontact * (1 - Real("1e-40")));
      const Real delta = s.r1 + s.r2 - (st.x2 - st.x1);
      EXPECT_TRUE(near(delta, Real(0), abs(st.v1 - st.v2) * r.t_recontact * Real("1e-39") + 16 * kEps * s.r1));
      EXPECT_THROW(c.state_at(r.t_recontact * (1 + Real("1e-30"))), std::domain_error);
    }
  }
  // The force end also re-engages for the heavy-on-light pair.
  const CollisionSetup s{kLarge, kSmall, m_heavy, m_light, kK, Real(1), Real("0.1"), Real(0), Real(1), Real(0),
                         ContactEnd::force};
  EXPECT_LT(collide(s).t_recontact, kInf);
}

TEST(TwoBodyCollision, RejectsInvalidAndUnreachableSetups) {
  const Real m = mass_of_sphere(kSmall, kRho);
  CollisionSetup s = damped_pair(m, m, Real("0.1"), Real(0), ContactEnd::overlap);
  s.v2 = s.v1;  // not approaching
  EXPECT_THROW(collide(s), std::invalid_argument);
  s = damped_pair(m, m, Real("0.1"), Real(0), ContactEnd::overlap);
  EXPECT_THROW(state_at(s, Real(-1)), std::invalid_argument);
  s.gap = Real(1);
  s.gamma_b = Real("0.01");  // stopping distances m v/gamma_b ~ 0.2 mm < 1 m gap
  EXPECT_THROW(collide(s), std::domain_error);
}

}  // namespace test_two_body_collision
}  // namespace veridem::reference::testing
