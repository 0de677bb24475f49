// Fixed-number head-on collisions that the random pairs of
// test_restitution.cpp do not reach: unequal pairs up to w = 10, damping up
// to and beyond critical (eta >= omega0) with either contact end, and
// approach speeds over three decades.  Each is compared with the exact
// two-body solution for the problem as documented
// (reference/collision_inputs.hpp), within the a-priori bounds of
// restitution_bound.hpp, at N = 1600 and 12800 steps per contact time (two
// spheres: a few ms each).
//
// The speeds: the model is linear, so e and t_c do not depend on v0; the
// round-off floor F_T does (delta_max is proportional to v0), and so does
// whether the position resolution allows the step at all.
#include "property/restitution_bound.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

namespace veridem {
namespace test_collision_cases {

using testing::CollisionCase;

// The paper's smallest pair has 2 sqrt(k m_red) = 14.5 kg/s (critical
// damping, eta = omega0); gamma = 10 is below omega0/sqrt2 (0.69 omega0),
// 12 between omega0/sqrt2 and omega0 (the second branch of the force-end
// formula), 20 and 50 over-damped (1.38 and 3.45 omega0).
const CollisionCase kCases[] = {
    // unequal pairs (w = 3, w = 10), light and heavier damping, both ends
    {"0.5e-3", "1.5e-3", "1", "0", "overlap"},
    {"0.5e-3", "1.5e-3", "1", "0", "force"},
    {"0.5e-3", "1.5e-3", "1", "0.1", "overlap"},
    {"0.5e-3", "1.5e-3", "1", "0.1", "force"},
    {"0.2e-3", "2e-3", "1", "0.1", "overlap"},
    {"0.2e-3", "2e-3", "3", "0", "force"},
    {"1.5e-3", "0.5e-3", "2", "0.5", "force"},  // the heavy sphere first: the frame is not symmetric
    // strong damping, equal and unequal pairs
    {"0.5e-3", "0.5e-3", "10", "0", "overlap"},
    {"0.5e-3", "0.5e-3", "10", "0", "force"},
    {"0.5e-3", "0.5e-3", "12", "0", "force"},
    {"0.5e-3", "0.5e-3", "20", "0", "force"},
    {"0.5e-3", "0.5e-3", "50", "0", "force"},
    {"0.5e-3", "1.5e-3", "40", "0.1", "force"},
    // approach speeds
    {"0.5e-3", "1.5e-3", "1", "0.1", "overlap", "0.01"},
    {"0.5e-3", "1.5e-3", "1", "0.1", "force", "0.1"},
    {"0.5e-3", "0.5e-3", "20", "0", "force", "1"},
    {"0.5e-3", "1.5e-3", "1", "0", "overlap", "100"},
};

template <class T> void check_case(const CollisionCase& c, std::initializer_list<int> divisors = {1600, 12800}) {
  for (int n : divisors) {
    const testing::CollisionErrors m = testing::collision_errors<T>(c, n);
    std::printf("%s %s N=%5d: e %.4f err/bound %.3f, t_c err/bound %.3f, max overlap err/bound %.3f\n",
                testing::describe(c).c_str(), std::string(precision_name<T>()).c_str(), n, double(m.exact.e),
                m.e / m.e_bound, m.t_c / m.t_c_bound, m.max_overlap / m.overlap_bound);
    EXPECT_LE(m.e, m.e_bound) << testing::describe(c) << " N=" << n;
    EXPECT_LE(m.t_c, m.t_c_bound) << testing::describe(c) << " N=" << n;
    EXPECT_LE(m.max_overlap, m.overlap_bound) << testing::describe(c) << " N=" << n;
  }
}

TEST(CollisionCases, MatchTheExactSolutionInDouble) {
  for (const auto& c : kCases) check_case<double>(c);
}

// float128 at N = 1600 only (a float128 step costs ~50 double steps).
TEST(CollisionCases, MatchTheExactSolutionInFloat128) {
  for (const auto& c : kCases) check_case<float128>(c, {1600});
}

// Over-damped (eta >= omega0) with the zero-overlap end and no background:
// delta = (v0/W) e^{-eta t} sinh(W t) > 0 for all t, the contact never ends
// (collision_closed_form.hpp), and the oracle says so; the simulator must
// not report an end either (its measurement gives up with an error after
// 200 undamped half periods; the slow mode decays as e^{-(eta - W) t},
// e^{-0.43 omega0 t} for gamma = 20, so delta stays above 1e-100 delta_max).
TEST(CollisionCases, OverdampedPairWithTheOverlapEndNeverSeparates) {
  for (const std::string gamma : {"20", "50"}) {
    const CollisionCase c{"0.5e-3", "0.5e-3", gamma, "0", "overlap", "1"};
    const CollideInput in = testing::collide_input(c, 200, Precision::double_);
    const reference::IndependentCollision x = reference::independent_collision(testing::documented_parameters<double>(in));
    ASSERT_GT(x.eta, x.omega0) << "gamma = " << gamma << " must be over-damped";
    const reference::CollisionResult exact = reference::TwoBodyCollision(x.setup).result(reference::TwoBodyCollision::Work::skip);
    EXPECT_FALSE(exact.t_c < std::numeric_limits<reference::Real>::infinity()) << "the oracle found an end";
    EXPECT_THROW(collide_in<double>(in), std::runtime_error) << "gamma = " << gamma;
  }
}

}  // namespace test_collision_cases
}  // namespace veridem
