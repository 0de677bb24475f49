// An open cluster (no contact reaches across the periodic boundary) rotated
// by an arbitrary rotation R about the box centre: sigma -> R sigma R^T and
// F -> R F R^T, so the tensors are objective, not only invariant under the
// box's own symmetries (test_invariance.cpp).
//
// Bound: rotating a position of size X rounds each component by ~4 u X
// (u = eps/2; R itself is a rotation to ~10 u, and the product adds 3
// roundings), so each branch vector l moves by at most c u X with c = 32
// (|l| and each component of n then move by c u X and c u X / |l|).  A
// contact's stress term f |l| n n moves by at most
// c u X (k |l| + 3 f), its fabric term (V_i + V_j) n n by
// 2 c u X (V_i + V_j) / |l|; summed over contacts and divided by V.
// Pairs within c u X of touching could change contact state: the cluster is
// built so no pair is that close (RC_PRE, rarely discarding).
#include "physics/physics_support.hpp"
#include "veridem/observables/contact_sums.hpp"

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <Eigen/Geometry>

namespace veridem::physics {
namespace test_cluster_rotation {

RC_GTEST_PROP(Invariance, OpenClusterRotationTransformsStressAndFabricAsTensors, ()) {
  const int n = *rc::gen::inRange(2, 40);
  const std::uint64_t seed = *rc::gen::arbitrary<std::uint64_t>();
  const auto q = *rc::gen::container<std::vector<int>>(4, rc::gen::inRange(-1000, 1001));
  RC_PRE(q[0] != 0 || q[1] != 0 || q[2] != 0 || q[3] != 0);
  std::mt19937_64 random(seed);
  auto uniform = [&] { return double(random() >> 11) * 0x1.0p-53; };
  System<double> s;
  const double edge = 0.03, centre = edge / 2, cluster = 0.004;  // cluster + largest radius < edge / 4
  s.box.reference_edges = Vec3<double>(edge, edge, edge);
  for (int i = 0; i < n; ++i) {
    Vec3<double> offset;
    do offset = Vec3<double>(uniform() - 0.5, uniform() - 0.5, uniform() - 0.5) * 2 * cluster;
    while (offset.norm() > cluster);
    s.particles.position.push_back(Vec3<double>::Constant(centre) + offset);
    s.particles.velocity.push_back(Vec3<double>::Zero());
    s.particles.radius.push_back(0.5e-3 + uniform() * 1e-3);
    s.particles.mass.push_back(sphere_volume(s.particles.radius.back()) * 2000);
  }
  const Mat3<double> r = Eigen::Quaterniond(q[0], q[1], q[2], q[3]).normalized().toRotationMatrix();
  System<double> turned = s;
  for (auto& x : turned.particles.position) x = Vec3<double>::Constant(centre) + r * (x - Vec3<double>::Constant(centre));

  const double u = eps<double>() / 2, c = 32, k = 1e8, X = edge;
  for (std::size_t i = 0; i < s.particles.size(); ++i)
    for (std::size_t j = i + 1; j < s.particles.size(); ++j) {
      const double gap = (s.particles.position[j] - s.particles.position[i]).norm() - s.particles.radius[i] - s.particles.radius[j];
      RC_PRE(std::abs(gap) > 4 * c * u * X);
    }
  const auto p = params<Spring, double>(k, 0, 0);
  CellList<double> cells, turned_cells;
  cells.build(s, 1.5e-3);
  turned_cells.build(turned, 1.5e-3);
  const ContactSums<double> before = contact_sums<Spring>(s, cells, p);
  const ContactSums<double> after = contact_sums<Spring>(turned, turned_cells, p);
  RC_ASSERT(after.contacts == before.contacts);

  double stress_bound = 0, fabric_bound = 0;
  for_each_contact<Spring>(s, cells, p, [&](std::size_t i, std::size_t j, const Vec3<double>&, const PairGeometry<double>& g, double f) {
    stress_bound += c * u * X * (k * g.distance + 3 * std::abs(f));
    fabric_bound += 2 * c * u * X * (sphere_volume(s.particles.radius[i]) + sphere_volume(s.particles.radius[j])) / g.distance;
  });
  const double volume = s.box.volume();
  const Mat3<double> expected_stress = r * before.stress * r.transpose();
  const Mat3<double> expected_fabric = r * before.fabric * r.transpose();
  // R sigma R^T itself rounds: ~8 u times the largest entry, per entry.
  const double product_stress = 8 * u * 9 * before.stress.cwiseAbs().maxCoeff();
  const double product_fabric = 8 * u * 9 * before.fabric.cwiseAbs().maxCoeff();
  RC_LOG() << "contacts " << before.contacts << ", stress difference "
           << (after.stress - expected_stress).cwiseAbs().maxCoeff() << " (bound " << stress_bound / volume + product_stress << ")\n";
  RC_ASSERT((after.stress - expected_stress).cwiseAbs().maxCoeff() <= stress_bound / volume + product_stress);
  RC_ASSERT((after.fabric - expected_fabric).cwiseAbs().maxCoeff() <= fabric_bound / volume + product_fabric);
}

}  // namespace test_cluster_rotation
}  // namespace veridem::physics
