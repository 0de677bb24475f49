// Closed forms of docs/model.md "Binary collision" (collision_closed_form.hpp) against the
// audited values of that section and against their own limits.
#include "reference/collision_closed_form.hpp"

#include "test_support.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace veridem::reference::testing {
namespace test_collision_closed_form {

const Real kRho(2000), kK(100000000), kGamma(1);

Real pair_reduced_mass(const char* radius) {
  const Real m = mass_of_sphere(Real(radius), kRho);
  return m / 2;
}

// docs/model.md "Binary collision": equal pairs, k = 1e8, gamma = 1, rho = 2000, no gamma_b.
// The table has six significant digits; tolerance is half a unit of the last digit.
TEST(CollisionClosedForm, ReproducesTableOfPhysicsFacts) {
  struct Row {
    const char* radius;
    double m_red, tc_overlap_us, e_overlap, tc_force_us, e_force;
  };
  const Row rows[] = {{"0.5e-3", 5.23599e-7, 0.227871, 0.804447, 0.217839, 0.812190},
                      {"1.0e-3", 4.18879e-6, 0.643167, 0.926101, 0.633163, 0.927207},
                      {"1.5e-3", 1.41372e-5, 1.181325, 0.959080, 1.171324, 0.959419}};
  const Real micro("1e-6");
  for (const auto& row : rows) {
    const Real m_red = pair_reduced_mass(row.radius);
    const double half_unit = 0.5e-5 * std::pow(10.0, std::floor(std::log10(row.m_red)));  // of the 6th digit
    EXPECT_TRUE(near(m_red, Real(row.m_red), Real(half_unit)));
    EXPECT_TRUE(near(underdamped_contact_time_overlap(m_red, kK, kGamma) / micro, Real(row.tc_overlap_us),
                     Real("0.5e-6")));
    EXPECT_TRUE(near(restitution(m_red, kK, kGamma, ContactEnd::overlap), Real(row.e_overlap), Real("0.5e-6")));
    EXPECT_TRUE(near(contact_time_force(m_red, kK, kGamma) / micro, Real(row.tc_force_us), Real("0.5e-6")));
    EXPECT_TRUE(near(restitution(m_red, kK, kGamma, ContactEnd::force), Real(row.e_force), Real("0.5e-6")));
  }
}

// The three Schwager-Poschel branches meet continuously. Moving eta by a
// relative 1e-25 off a regime boundary changes t_c by (d ln t_c/d ln eta) 1e-25,
// and |d ln t_c/d ln eta| <= 2 for these formulas, so 1e-24 bounds the jump.
TEST(CollisionClosedForm, ForceEndBranchesAreContinuous) {
  using std::sqrt;
  const Real m_red(1), k(1);  // w0 = 1
  const Real tiny("1e-25");
  const Real eta_split = 1 / sqrt(Real(2));
  const Real at_split = boost::math::constants::pi<Real>() / (2 * sqrt(1 - eta_split * eta_split));
  for (const Real& side : {Real(-1), Real(1)}) {
    const Real eta = eta_split * (1 + side * tiny);
    EXPECT_TRUE(near_rel(contact_time_force(m_red, k, 2 * m_red * eta), at_split, Real("1e-24")));
    const Real eta_c = 1 + side * tiny;  // critical damping, limit 2/eta
    EXPECT_TRUE(near_rel(contact_time_force(m_red, k, 2 * m_red * eta_c), Real(2), Real("1e-24")));
  }
  EXPECT_EQ(contact_time_force(m_red, k, Real(2)), Real(2));  // exactly critical
}

TEST(CollisionClosedForm, ElasticLimitAndOverdampedOverlap) {
  using std::sqrt;
  const Real m_red(3), k(7);
  const Real half_period = boost::math::constants::pi<Real>() * sqrt(m_red / k);
  EXPECT_TRUE(near_rel(underdamped_contact_time_overlap(m_red, k, Real(0)), half_period, 4 * kEps));
  EXPECT_TRUE(near_rel(contact_time_force(m_red, k, Real(0)), half_period, 4 * kEps));
  EXPECT_EQ(restitution(m_red, k, Real(0), ContactEnd::force), Real(1));
  // eta >= w0: the overlap never returns to zero.
  const Real critical = 2 * sqrt(k * m_red);
  EXPECT_EQ(underdamped_contact_time_overlap(m_red, k, 2 * critical), std::numeric_limits<Real>::infinity());
  EXPECT_EQ(restitution(m_red, k, 2 * critical, ContactEnd::overlap), Real(0));
  // ...while the force end exists and restitution decreases monotonically.
  EXPECT_GT(restitution(m_red, k, critical, ContactEnd::force), restitution(m_red, k, 2 * critical, ContactEnd::force));
}

// With gamma_b = 0 the equal-mass background formulas reduce to the ones
// above (for the force end (E1) becomes the Schwager-Poschel result because
// k - gamma eta = m_red (w^2 - eta^2) and gamma w = 2 m_red eta w).
TEST(CollisionClosedForm, EqualMassBackgroundFormulaReducesWithoutBackground) {
  const Real m(2), k(5);
  for (const Real& gamma : {Real("0.3"), Real(2), Real(4), Real(9)}) {  // eta/w0 = 0.05 .. 1.42
    for (const auto end : {ContactEnd::overlap, ContactEnd::force}) {
      const auto p = equal_mass_collision_with_background(m, k, gamma, Real(0), end);
      const Real t_c = end == ContactEnd::overlap ? underdamped_contact_time_overlap(m / 2, k, gamma)
                                                  : contact_time_force(m / 2, k, gamma);
      if (t_c == std::numeric_limits<Real>::infinity()) {
        EXPECT_EQ(p.t_c, t_c);
        continue;
      }
      // Two evaluations of the same root by different formulas: ~10 eps each.
      EXPECT_TRUE(near_rel(p.t_c, t_c, 100 * kEps));
      EXPECT_TRUE(near_rel(p.e, restitution(m / 2, k, gamma, end), 100 * kEps));
    }
  }
}

// t_c(force) = 2 t_max in all regimes (identity in collision_closed_form.hpp):
// two different formulas for the same number, ~10 eps each.
TEST(CollisionClosedForm, ForceEndIsTwiceTimeOfMaximumOverlap) {
  const Real m_red(2), k(3);
  for (const Real& eta_over_w0 : {Real(0), Real("0.2"), Real("0.7"), Real("0.8"), Real(1), Real("1.5"), Real(30)}) {
    using std::sqrt;
    const Real gamma = 2 * m_red * eta_over_w0 * sqrt(k / m_red);
    EXPECT_TRUE(near_rel(contact_time_force(m_red, k, gamma), 2 * max_overlap_time(m_red, k, gamma), 100 * kEps));
  }
}

// The templates work in double and agree with the 50-digit values.
TEST(CollisionClosedForm, DoubleInstantiationAgrees) {
  const double m_red = 5.23599e-7, k = 1e8, gamma = 1;
  const double eps = std::numeric_limits<double>::epsilon();
  EXPECT_NEAR(contact_time_force(m_red, k, gamma),
              static_cast<double>(contact_time_force(Real(m_red), Real(k), Real(gamma))), 16 * eps * 2.2e-7);
  EXPECT_NEAR(restitution(m_red, k, gamma, ContactEnd::overlap),
              static_cast<double>(restitution(Real(m_red), Real(k), Real(gamma), ContactEnd::overlap)), 16 * eps);
}

}  // namespace test_collision_closed_form
}  // namespace veridem::reference::testing
