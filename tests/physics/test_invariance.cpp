// Invariances of the observables: translation and periodic shifts,
// relabelling, the symmetries of the periodic cuboid (axis permutations,
// reflections), and the rotation invariance of Q_dev.
//
// Systems: tests/support/random_system.hpp (random centres, any overlaps,
// strained boxes of 1 to 6 cells per edge), the paper's visco-elastic law
// with background dissipation (k = 1e8, gamma = 1, gamma_b = 0.1).
//
// Round-off model (u = eps / 2).  A transformed system has the same contacts
// with branch vectors l' that differ from the transformed l by at most D (a
// Euclidean bound derived per transformation below).  Per contact, with rho
// = |l|, R = r_i + r_j, v = |v_j - v_i|:
//   |dn| <= 2 D / rho + 4 u,   |d rho| <= D + 4 u rho (|l| is a rounded sqrt
//   of a rounded sum of squares, in either system), |d delta| <= |d rho| +
//   2 u max(R, rho), |df| <= k |d delta| + gamma v |dn| + 3 u |f|;
//   sigma term f rho n n^T: |dt| <= |df| rho + |f| |d rho| + 2 |f| rho |dn| +
//   6 u |f| rho;  fabric term (V_i + V_j) n n^T: (V_i + V_j)(2 |dn| + 4 u);
//   energy k delta^2 / 2: k |delta| |d delta| + 3 u k delta^2 / 2.
// The cell list visits the contacts in another order, so each sum also
// differs by up to 2 (N_c - 1) u sum |terms|; the final / V adds 2 u |sum|.
// These bounds are per tensor component.
#include "physics/physics_support.hpp"

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <cmath>
#include <numeric>

#include <Eigen/Geometry>

namespace veridem::physics {
namespace test_invariance {

using M = Paper;

template <class T> T paper_gamma() { return T(1); }

template <class T> ContactSums<T> sums_of(const System<T>& s) {
  CellList<T> cells;
  cells.build(s, s.particles.largest_radius());
  return contact_sums<M>(s, cells, testing::paper_params<T>());
}

template <class T> struct Tolerance {
  double stress = 0, fabric = 0, energy = 0;  // per component [Pa], [1], [J]
};

// The bounds of the header comment for branch vectors perturbed by D.
template <class T> Tolerance<T> tolerance_for(const System<T>& s, const T& D) {
  using std::abs;
  using std::max;
  CellList<T> cells;
  cells.build(s, s.particles.largest_radius());
  const T u = eps<T>() / 2, k = stiffness<T>(), gamma = paper_gamma<T>();
  T stress = 0, stress_abs = 0, fabric = 0, fabric_abs = 0, energy = 0, energy_abs = 0;
  std::size_t contacts = 0;
  const auto& q = s.particles;
  for_each_contact<M>(s, cells, testing::paper_params<T>(), [&](std::size_t i, std::size_t j, const Vec3<T>&, const PairGeometry<T>& g,
                                               const T& f) {
    using std::sqrt;
    const T rho = g.distance, radius_sum = q.radius[i] + q.radius[j];
    const T v = sqrt((q.velocity[j] - q.velocity[i] + s.box.strain_rate.cwiseProduct(g.normal * rho)).squaredNorm());
    const T dn = 2 * D / rho + 4 * u;
    const T drho = D + 4 * u * rho;
    const T ddelta = drho + 2 * u * max(radius_sum, rho);
    const T df = k * ddelta + gamma * v * dn + 3 * u * abs(f);
    stress += df * rho + abs(f) * drho + 2 * abs(f) * rho * dn + 6 * u * abs(f) * rho;
    stress_abs += abs(f) * rho;
    const T volumes = sphere_volume(q.radius[i]) + sphere_volume(q.radius[j]);
    fabric += volumes * (2 * dn + 4 * u);
    fabric_abs += volumes;
    energy += k * abs(g.overlap) * ddelta + 3 * u * k * g.overlap * g.overlap / 2;
    energy_abs += k * g.overlap * g.overlap / 2;
    ++contacts;
  });
  const T order = 2 * T(contacts ? contacts - 1 : 0) * u;
  const T V = s.box.volume();
  const ContactSums<T> sums = sums_of(s);
  Tolerance<T> t;
  t.stress = double((stress + order * stress_abs) / V + 2 * u * sums.stress.cwiseAbs().maxCoeff());
  t.fabric = double((fabric + order * fabric_abs) / V + 2 * u * sums.fabric.cwiseAbs().maxCoeff());
  t.energy = double(energy + order * energy_abs);
  return t;
}

template <class T> void log_scene(const char* what, const System<T>& s) {
  RC_LOG() << what << " in " << precision_name<T>() << "\n" << testing::as_scene_toml(s, paper_effects);
}

// Compares observables of b with those of a transformed by the axis map
// (b's axis a is a's axis perm[a], with sign[a]), within the tolerance.
template <class T> void check_transformed(const ContactSums<T>& a, const ContactSums<T>& b, const Tolerance<T>& tol,
                                          const std::array<int, 3>& perm, const std::array<int, 3>& sign,
                                          const std::string& what) {
  RC_ASSERT(a.contacts == b.contacts);
  double stress = 0, fabric = 0;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      const T si = T(sign[i] * sign[j]);
      stress = std::max(stress, std::abs(double(b.stress(i, j) - si * a.stress(perm[i], perm[j]))));
      fabric = std::max(fabric, std::abs(double(b.fabric(i, j) - si * a.fabric(perm[i], perm[j]))));
    }
  const double energy = std::abs(double(b.elastic_energy - a.elastic_energy));
  RC_LOG() << what << ": stress difference " << stress << " Pa (tolerance " << tol.stress << "), fabric " << fabric
           << " (" << tol.fabric << "), energy " << energy << " J (" << tol.energy << ")\n";
  if (a.contacts) {
    Measurements::record(what + ": stress difference / tolerance", stress / tol.stress);
    Measurements::record(what + ": fabric difference / tolerance", fabric / tol.fabric);
    if (tol.energy > 0) Measurements::record(what + ": energy difference / tolerance", energy / tol.energy);
  }
  RC_ASSERT(stress <= tol.stress);
  RC_ASSERT(fabric <= tol.fabric);
  RC_ASSERT(energy <= tol.energy);
}
constexpr std::array<int, 3> identity{0, 1, 2}, no_flip{1, 1, 1};

// 1. Translation by t (each component in (-L, L), from integers), then wrap.
// D: the original l is within 2 u L of the exact minimum image per component
// (the difference rounds, the +-L correction rounds); fl(x + t) is off by
// u |x + t| <= 2 u L, the wrap subtracts an exact multiple of L and rounds
// once more (<= u L), and l' again rounds twice (2 u L): |l' - l| <= (2 + 3 +
// 3 + 2) u L_max per component, D = 10 sqrt(3) u L_max < 18 u L_max.
template <class T> void check_translation(const testing::SystemRecipe& recipe, const std::array<int, 3>& shift) {
  const System<T> s = testing::build_system<T>(recipe);
  testing::classify_contacts(s);
  System<T> moved = s;
  const Vec3<T> L = s.box.edges();
  Vec3<T> t;
  for (int k = 0; k < 3; ++k) t[k] = T(shift[k]) / (1 << 20) * L[k];  // shift in (-L, L)
  for (auto& x : moved.particles.position) x = wrap(Vec3<T>(x + t), L);
  log_scene("translation", s);
  const T D = 18 * (eps<T>() / 2) * L.maxCoeff();
  check_transformed(sums_of(s), sums_of(moved), tolerance_for(s, D), identity, no_flip,
                    "translation " + std::string(precision_name<T>()));
}
rc::Gen<std::array<int, 3>> shifts() {
  return rc::gen::container<std::array<int, 3>>(rc::gen::inRange(-(1 << 20) + 1, 1 << 20));
}
RC_GTEST_PROP(Invariance, TranslationInDouble, ()) { check_translation<double>(*testing::system_recipes(), *shifts()); }
RC_GTEST_PROP(Invariance, TranslationInFloat128, ()) {
  check_translation<float128>(*testing::system_recipes(60), *shifts());
}

// 2. Shifts by whole box edges, x -> wrap(x + n L), n in -2..2 per axis.
// Generic positions: NOT bit-exact, since fl(x + n L) rounds x to the
// spacing of numbers near |n| L; the translation bound covers it.  Bit-exact
// when x + n L is representable: edges multiples of 2^-30 m and positions
// multiples of 2^-40 m (then x + nL, the floor and n L are exact), which is
// what this asserts: the same state bit for bit, so identical observables.
// The generic case is measured: how often sigma still comes out bit-equal.
RC_GTEST_PROP(Invariance, WholeEdgeShiftIsExactOnARepresentableGrid, ()) {
  using T = double;
  testing::SystemRecipe recipe = *testing::system_recipes();
  recipe.strain_permille = {0, 0, 0};  // edges() = reference * exp(0), exact
  System<T> s = testing::build_system<T>(recipe);
  testing::classify_contacts(s);
  const std::array<int, 3> n = *rc::gen::container<std::array<int, 3>>(rc::gen::inRange(-2, 3));
  const T grid = std::ldexp(1.0, -40), edge_grid = std::ldexp(1.0, -30);
  // Generic positions first (measurement only).
  {
    System<T> shifted = s;
    const Vec3<T> L = s.box.edges();
    for (auto& x : shifted.particles.position) x = wrap(Vec3<T>(x + Vec3<T>(n[0] * L.x(), n[1] * L.y(), n[2] * L.z())), L);
    const bool same = sums_of(s).stress == sums_of(shifted).stress;
    Measurements::record("whole-edge shift, generic positions: sigma bit-equal (1) or not (0)", same ? 1 : 0);
  }
  for (int k = 0; k < 3; ++k) s.box.reference_edges[k] = std::ceil(s.box.reference_edges[k] / edge_grid) * edge_grid;
  const Vec3<T> L = s.box.edges();
  for (auto& x : s.particles.position) {
    for (int k = 0; k < 3; ++k) x[k] = std::floor(x[k] / grid) * grid;
    x = wrap(x, L);
  }
  System<T> shifted = s;
  for (auto& x : shifted.particles.position) x = wrap(Vec3<T>(x + Vec3<T>(n[0] * L.x(), n[1] * L.y(), n[2] * L.z())), L);
  log_scene("whole-edge shift", s);
  RC_ASSERT(shifted.particles.position == s.particles.position);
  const ContactSums<T> a = sums_of(s), b = sums_of(shifted);
  RC_ASSERT(a.stress == b.stress);
  RC_ASSERT(a.fabric == b.fabric);
  RC_ASSERT(a.elastic_energy == b.elastic_energy);
  RC_ASSERT(a.contacts_of == b.contacts_of);
}

// 3. Relabelling by a random permutation.  Every contact term is the same
// bit for bit: a pair whose order flips sees l' = -l exactly (fl(b - a) =
// -fl(a - b), and the minimum-image comparisons and corrections are
// symmetric), the same |l|, n' = -n, the same overlap rate (dl/dt flips
// with n), so the same f_n and n n^T.  Only the summation order changes:
// two recursive sums of the same N_c terms differ by <= 2 (N_c - 1) u sum
// |terms| per component, plus 2 u |sum| from the two divisions by V.  The
// per-particle contact counts are permuted exactly, the count is equal.
template <class T> void check_relabelling(const testing::SystemRecipe& recipe, std::uint64_t seed) {
  const System<T> s = testing::build_system<T>(recipe);
  testing::classify_contacts(s);
  std::vector<std::size_t> order(s.particles.size());
  std::iota(order.begin(), order.end(), 0);
  std::mt19937_64 random(seed);
  std::shuffle(order.begin(), order.end(), random);
  System<T> relabelled = s;
  auto& q = relabelled.particles;
  for (std::size_t i = 0; i < order.size(); ++i) {
    q.position[i] = s.particles.position[order[i]];
    q.velocity[i] = s.particles.velocity[order[i]];
    q.radius[i] = s.particles.radius[order[i]];
    q.mass[i] = s.particles.mass[order[i]];
  }
  log_scene("relabelling", s);
  const ContactSums<T> a = sums_of(s), b = sums_of(relabelled);
  RC_ASSERT(a.contacts == b.contacts);
  for (std::size_t i = 0; i < order.size(); ++i) RC_ASSERT(b.contacts_of[i] == a.contacts_of[order[i]]);
  // Tolerance: D = 0 and no rounding differences per term, only the order.
  using std::abs;
  const T u = eps<T>() / 2, V = s.box.volume();
  T stress_abs = 0, fabric_abs = 0;
  CellList<T> cells;
  cells.build(s, s.particles.largest_radius());
  for_each_contact<M>(s, cells, testing::paper_params<T>(), [&](std::size_t i, std::size_t j, const Vec3<T>&, const PairGeometry<T>& g,
                                               const T& f) {
    stress_abs += abs(f) * g.distance;
    fabric_abs += sphere_volume(s.particles.radius[i]) + sphere_volume(s.particles.radius[j]);
  });
  const T order_factor = 2 * T(a.contacts ? a.contacts - 1 : 0) * u;
  Tolerance<T> tol;
  tol.stress = double(order_factor * stress_abs / V + 2 * u * a.stress.cwiseAbs().maxCoeff());
  tol.fabric = double(order_factor * fabric_abs / V + 2 * u * a.fabric.cwiseAbs().maxCoeff());
  tol.energy = double(order_factor * a.elastic_energy);
  check_transformed(a, b, tol, identity, no_flip, "relabelling " + std::string(precision_name<T>()));
}
RC_GTEST_PROP(Invariance, RelabellingInDouble, ()) {
  check_relabelling<double>(*testing::system_recipes(), *rc::gen::arbitrary<std::uint64_t>());
}
RC_GTEST_PROP(Invariance, RelabellingInFloat128, ()) {
  check_relabelling<float128>(*testing::system_recipes(60), *rc::gen::arbitrary<std::uint64_t>());
}

// 4. Symmetries of the periodic cuboid: a permutation of the axes (positions,
// velocities, reference edges and strains together) and a reflection
// x_a -> L_a - x_a (with v_a -> -v_a) of any subset of axes.  Then
// sigma'_ij = s_i s_j sigma_{p(i) p(j)}, the same for F, E unchanged.
// D: a permutation moves components exactly (only |l|'s sum of squares is
// rounded in another order, covered by the 4 u rho term); a reflection
// rounds L - x once (u L) and the wrap maps L to 0 exactly, so with the two
// roundings of each l (2 u L each), per component 6 u L, D = 6 sqrt(3) u L
// < 11 u L_max.
template <class T> void check_cuboid_symmetry(const testing::SystemRecipe& recipe, int permutation, int reflections) {
  const System<T> s = testing::build_system<T>(recipe);
  testing::classify_contacts(s);
  std::array<int, 3> perm{0, 1, 2};
  for (int i = 0; i < permutation; ++i) std::next_permutation(perm.begin(), perm.end());
  std::array<int, 3> sign;
  for (int a = 0; a < 3; ++a) sign[a] = (reflections >> a) & 1 ? -1 : 1;
  System<T> t = s;
  for (int a = 0; a < 3; ++a) {
    t.box.reference_edges[a] = s.box.reference_edges[perm[a]];
    t.box.strain[a] = s.box.strain[perm[a]];
  }
  const Vec3<T> L = t.box.edges();
  for (std::size_t i = 0; i < s.particles.size(); ++i)
    for (int a = 0; a < 3; ++a) {
      const T x = s.particles.position[i][perm[a]], v = s.particles.velocity[i][perm[a]];
      t.particles.position[i][a] = sign[a] > 0 ? x : L[a] - x;
      t.particles.velocity[i][a] = sign[a] > 0 ? v : -v;
    }
  for (auto& x : t.particles.position) x = wrap(x, L);
  log_scene("cuboid symmetry", s);
  RC_LOG() << "axes (" << perm[0] << perm[1] << perm[2] << "), signs (" << sign[0] << sign[1] << sign[2] << ")\n";
  const T D = (reflections ? 11 : 0) * (eps<T>() / 2) * L.maxCoeff();
  check_transformed(sums_of(s), sums_of(t), tolerance_for(s, D), perm, sign,
                    "cuboid symmetry " + std::string(precision_name<T>()));
}
RC_GTEST_PROP(Invariance, CuboidSymmetriesInDouble, ()) {
  check_cuboid_symmetry<double>(*testing::system_recipes(), *rc::gen::inRange(0, 6), *rc::gen::inRange(0, 8));
}
RC_GTEST_PROP(Invariance, CuboidSymmetriesInFloat128, ()) {
  check_cuboid_symmetry<float128>(*testing::system_recipes(60), *rc::gen::inRange(0, 6), *rc::gen::inRange(0, 8));
}

// 5. Q_dev = sqrt(3/2 s:s) is invariant under rotations Q -> R Q R^T.
// R from a random quaternion (integer components, normalised in double).
// Bound: each entry of the rounded R is within ~10 u of an exact rotation
// R0, so R Q R^T (exact arithmetic) is within 2 * 3 * 10 u |Q|_F = 60 u
// |Q|_F of R0 Q R0^T in Frobenius norm; forming the product in floating
// point adds two 3-term dot products per entry, <= 6 u (|R||Q||R^T|)_ij <=
// 54 u max|Q|, Frobenius <= 162 u |Q|_F.  Q_dev is sqrt(3/2)-Lipschitz in
// the Frobenius norm (the deviator is a projection), so |dQ_dev| <=
// sqrt(3/2) 222 u |Q|_F < 272 u |Q|_F; evaluating Q_dev (trace, deviator,
// 9 squares, sqrt) adds < 8 u |Q|_F per evaluation.  Tolerance 290 u |Q|_F.
// Also: for Q = R diag(q1, q2, q3) R^T, Q_dev equals eq. (1) of the paper,
// sqrt(((q1-q2)^2 + (q2-q3)^2 + (q3-q1)^2) / 2), to the same tolerance.
Mat3<double> rotation(const std::array<int, 4>& q) {
  Eigen::Quaterniond quaternion(q[0], q[1], q[2], q[3]);
  quaternion.normalize();
  return quaternion.toRotationMatrix();
}
rc::Gen<std::array<int, 4>> quaternions() {
  return rc::gen::map(rc::gen::container<std::array<int, 4>>(rc::gen::inRange(-1000, 1001)), [](std::array<int, 4> q) {
    if (q == std::array<int, 4>{0, 0, 0, 0}) q[0] = 1;
    return q;
  });
}

RC_GTEST_PROP(Invariance, DeviatoricMagnitudeIsRotationInvariant, ()) {
  const auto entries = *rc::gen::container<std::array<int, 6>>(rc::gen::inRange(-1000000, 1000001));
  const int exponent = *rc::gen::inRange(-30, 31);
  Mat3<double> q;
  q << entries[0], entries[3], entries[4], entries[3], entries[1], entries[5], entries[4], entries[5], entries[2];
  q *= std::ldexp(1.0, exponent);
  const Mat3<double> r = rotation(*quaternions());
  const Mat3<double> rotated = r * q * r.transpose();
  const double u = eps<double>() / 2, tolerance = 290 * u * q.norm();
  const double before = deviatoric_magnitude(q), after = deviatoric_magnitude(rotated);
  RC_LOG() << std::hexfloat << "Q = " << q << "\nR = " << r << "\nQ_dev " << before << " -> " << after << "\n";
  Measurements::record("Q_dev rotation difference / tolerance", std::abs(after - before) / tolerance);
  RC_ASSERT(std::abs(after - before) <= tolerance);
  RC_ASSERT(r.determinant() > 0);  // a rotation, not a reflection
}

RC_GTEST_PROP(Invariance, DeviatoricMagnitudeEqualsTheEigenvalueFormula, ()) {
  const auto e = *rc::gen::container<std::array<int, 3>>(rc::gen::inRange(-1000000, 1000001));
  const Mat3<double> r = rotation(*quaternions());
  const Mat3<double> q = r * Vec3<double>(e[0], e[1], e[2]).asDiagonal() * r.transpose();
  const double d01 = e[0] - e[1], d12 = e[1] - e[2], d20 = e[2] - e[0];  // exact: integers
  const double paper = std::sqrt((d01 * d01 + d12 * d12 + d20 * d20) / 2);
  const double tolerance = 290 * eps<double>() / 2 * Vec3<double>(e[0], e[1], e[2]).norm();
  RC_LOG() << "eigenvalues " << e[0] << " " << e[1] << " " << e[2] << ": Q_dev " << deviatoric_magnitude(q)
           << ", eq. (1) " << paper << "\n";
  RC_ASSERT(std::abs(deviatoric_magnitude(q) - paper) <= tolerance);
}

// 6. Q_dev of an isotropic tensor a I.  fl(a + a + a) = fl(3a) and
// fl(fl(3a) / 3) is within 2 u |a| of a, and a - that is exact (Sterbenz),
// so |s_ii| <= 2 u |a| and Q_dev <= sqrt(3/2 * 3) 2 u |a| = 4.25 u |a|
// (rounding of the squares and sqrt: < 5 u |a|).  It is exactly 0 when 3a
// and 3a/3 are exact, e.g. for integer a below 2^51.  Rotated: R (a I) R^T
// is isotropic up to the rotation bound of test 5 (290 u |aI|_F).
RC_GTEST_PROP(Invariance, DeviatoricMagnitudeOfIsotropicTensorsIsZero, ()) {
  // a with a generic 53-bit significand (two integers), any sign and scale.
  const int high = *rc::gen::inRange(1 << 26, 1 << 27), low = *rc::gen::inRange(0, 1 << 26);
  const int exponent = *rc::gen::inRange(-60, 61);
  const bool negative = *rc::gen::arbitrary<bool>();
  const double integer = negative ? -high : high;
  const double a = std::ldexp((negative ? -1.0 : 1.0) * (std::ldexp(double(high), 26) + low), exponent - 52);
  const double u = eps<double>() / 2;
  RC_ASSERT(deviatoric_magnitude(Mat3<double>(integer * Mat3<double>::Identity())) == 0.0);
  const double q_dev = deviatoric_magnitude(Mat3<double>(a * Mat3<double>::Identity()));
  RC_LOG() << std::hexfloat << "a = " << a << ", Q_dev(a I) = " << q_dev << "\n";
  Measurements::record("Q_dev(a I) / (u |a|), generic a", q_dev / (u * std::abs(a)));
  Measurements::record("Q_dev(a I) == 0 (1) or not (0), generic a", q_dev == 0 ? 1 : 0);
  RC_ASSERT(q_dev <= 5 * u * std::abs(a));
  const Mat3<double> r = rotation(*quaternions());
  const Mat3<double> rotated = r * (a * Mat3<double>::Identity()) * r.transpose();
  RC_ASSERT(deviatoric_magnitude(rotated) <= 290 * u * std::abs(a) * std::sqrt(3.0));
}

}  // namespace test_invariance
}  // namespace veridem::physics
