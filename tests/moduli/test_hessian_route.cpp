// The Hessian route on relaxed random packings (tests/support/packing.hpp):
//   b. its affine part equals the reference tensor (A2) of
//      reference/affine_stiffness.hpp contracted with the probe direction;
//   c. its non-affine solve is the linearised equilibrium: displacing the
//      particles by h (affine + u) with the simulator's own force code leaves
//      every net force unchanged to O(h^2), and changes the stress by
//      h d_stress + O(h^2);
//   d. relaxation never stiffens the probed mode, (LR9) of linear_response.hpp:
//      B <= B_aff and G <= G_aff.
// Packings: 128 spheres at volume fraction 0.75 (b, c, d) and 0.70 (d).
#include "support/packing.hpp"
#include "veridem/contact/effect_list.hpp"
#include "veridem/moduli/linear_response.hpp"
#include "veridem/protocol/compiled_models.hpp"

#include "reference/affine_stiffness.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <map>
#include <string>
#include <vector>

namespace test_hessian_route {

using namespace veridem;
using Spring = SpringModel;

// The paper's particles, 128 of them, jammed and relaxed; each made once per
// process (about 15-25 s) and cast exactly to wider types where needed.
struct PackingSpec {
  const char* volume_fraction;
  std::uint64_t seed;
};
constexpr PackingSpec dense_packing{"0.75", 7}, looser_packing{"0.70", 11};

const System<double>& packing(const PackingSpec& spec = dense_packing) {
  static std::map<std::string, System<double>> made;
  const std::string key = std::string(spec.volume_fraction) + "/" + std::to_string(spec.seed);
  if (!made.count(key)) {
    const auto start = std::chrono::steady_clock::now();
    made[key] = veridem::testing::jammed_packing(128, spec.volume_fraction, spec.seed);
    std::printf("[measured] packing of 128 spheres at %s (seed %llu) prepared in %.1f s\n", spec.volume_fraction,
                static_cast<unsigned long long>(spec.seed),
                std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  }
  return made.at(key);
}

template <class T> T stiffness() { return T(100000000); }

template <class T> typename Spring::template Params<T> spring_params() {
  typename Spring::template Params<T> p;
  std::get<0>(p.contact.of_effect).k = stiffness<T>();
  return p;
}

template <class T> CellList<T> cells_of(const System<T>& s) {
  CellList<T> cells;
  cells.build(s, s.particles.largest_radius());
  return cells;
}

template <class T> double unit_roundoff() { return double(std::numeric_limits<T>::epsilon()) / 2; }

template <class T> double max_abs(const Mat3<T>& m) { return double(m.cwiseAbs().maxCoeff()); }

template <class Run> double seconds(Run&& run) {
  const auto start = std::chrono::steady_clock::now();
  run();
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// b.  Both sides sum the same network contacts (same l, n, f = k delta):
// every d_stress entry is a sum over the N_c contacts of terms bounded by
// (k l^2 + 6 f l)/V (|n_a|, |d_a| <= 1; the stress terms contribute
// 2 sigma and 3 sigma, sigma <= sum f l / V), formed with at most
// 3 N_c + 20 roundings on any path (the reference contracts three diagonal
// strain entries), so each side is off by <= (3 N_c + 20) u S,
// S = sum_c (k l^2 + 6 f l)/V, u the unit round-off; twice that for the difference.
template <class T> void check_affine_part() {
  const System<T> s = widen<T>(packing());
  const CellList<T> cells = cells_of(s);
  const auto p = veridem::testing::paper_params<T>();
  LinearResponse<T> r;
  const double time = seconds([&] { r = linear_response<PaperModel>(s, cells, p); });

  const std::vector<bool> rattler = rattler_flags<PaperModel>(s, cells, p);
  const T k = stiffness<T>(), V = s.box.volume();
  std::vector<reference::ContactData<T>> contacts;
  T S = 0;
  for_each_contact<PaperModel>(s, cells, p, [&](std::size_t i, std::size_t j, const Vec3<T>&, const PairGeometry<T>& g,
                                               const T&) {
    if (rattler[i] || rattler[j]) return;
    const T f = k * g.overlap;
    contacts.push_back({g.distance, {g.normal.x(), g.normal.y(), g.normal.z()}, f, k});
    S += (k * g.distance * g.distance + 6 * f * g.distance) / V;
  });
  ASSERT_EQ(contacts.size(), r.contacts) << precision_name<T>();
  const reference::Tensor4<T> C = reference::affine_stiffness(contacts, V);
  const double nc = double(contacts.size());
  const double tolerance = 2 * (3 * nc + 20) * unit_roundoff<T>() * double(S);
  double worst = 0;
  for (ProbeMode mode : probe_modes) {
    const Vec3<T> d = probe_direction<T>(mode);
    const reference::Tensor2<T> eps{{{d[0], 0, 0}, {0, d[1], 0}, {0, 0, d[2]}}};
    const reference::Tensor2<T> expected = reference::double_contraction(C, eps);
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) {
        const double error = std::abs(double(r.d_stress_affine[static_cast<int>(mode)](a, b) - expected[a][b]));
        EXPECT_LE(error, tolerance) << precision_name<T>() << " " << probe_mode_name(mode) << " (" << a << "," << b << ")";
        worst = std::max(worst, error);
      }
  }
  std::printf("[measured] %s: affine part vs reference (A2): max error / S = %.3g (%.3g u, %.2g of the bound); "
              "%zu particles, %zu rattlers, %zu contacts; linear_response took %.3g s, residual %.3g\n",
              std::string(precision_name<T>()).c_str(), worst / double(S), worst / double(S) / unit_roundoff<T>(),
              worst / tolerance, r.particles, r.rattlers, r.contacts, time, double(r.residual));
}

// One test for the three precisions: one packing per process under ctest.
TEST(HessianRoute, AffinePartEqualsTheReferenceTensor) {
  check_affine_part<double>();
  check_affine_part<float128>();
  check_affine_part<bin50>();
}

// The packing without its rattlers (and so without their contacts), at rest:
// every remaining particle belongs to the network, so the simulator's force
// code sees exactly the contacts the route linearises.
template <class T> System<T> rigid_part(const System<T>& s) {
  const std::vector<bool> rattler = rattler_flags<Spring>(s, cells_of(s), spring_params<T>());
  System<T> out;
  out.box = s.box;
  for (std::size_t i = 0; i < s.particles.size(); ++i)
    if (!rattler[i]) {
      out.particles.position.push_back(s.particles.position[i]);
      out.particles.velocity.push_back(Vec3<T>::Zero());
      out.particles.radius.push_back(s.particles.radius[i]);
      out.particles.mass.push_back(s.particles.mass[i]);
    }
  return out;
}

// The state after a probe of amplitude h: the box strains by -h d, positions
// scale with it (as Simulation::apply_strain does) and move by h u.
template <class T>
System<T> probed(const System<T>& s, const Vec3<T>& direction, const std::vector<Vec3<T>>& u, const T& h) {
  System<T> out = s;
  const Vec3<T> before = s.box.edges();
  out.box.strain -= h * direction;
  const Vec3<T> L = out.box.edges(), factor = L.cwiseQuotient(before);
  for (std::size_t i = 0; i < s.particles.size(); ++i)
    out.particles.position[i] = wrap(Vec3<T>(s.particles.position[i].cwiseProduct(factor) + h * u[i]), L);
  return out;
}

template <class T> struct ProbeChange {
  std::vector<Vec3<T>> force;  // F(h) - F(0) per particle
  Mat3<T> stress;              // sigma(h) - sigma(0)
  std::vector<std::pair<std::size_t, std::size_t>> pairs;  // the contacts at h, sorted
};

template <class T>
ProbeChange<T> change(const System<T>& s, const Vec3<T>& direction, const std::vector<Vec3<T>>& u, const T& h) {
  const auto p = spring_params<T>();
  const System<T> moved = probed(s, direction, u, h);
  const CellList<T> cells0 = cells_of(s), cells = cells_of(moved);
  std::vector<Vec3<T>> f0, f;
  compute_forces<Spring>(s, cells0, p, f0);
  compute_forces<Spring>(moved, cells, p, f);
  ProbeChange<T> out;
  for (std::size_t i = 0; i < f.size(); ++i) out.force.push_back(f[i] - f0[i]);
  out.stress = contact_sums<Spring>(moved, cells, p).stress - contact_sums<Spring>(s, cells0, p).stress;
  out.pairs = contact_pairs<Spring>(moved, cells, p);
  std::sort(out.pairs.begin(), out.pairs.end());
  return out;
}

// c.  In bin50 (round-off 1e-50, thirty orders below h^2 here).  The branch
// vectors move by Delta = (e^{-hD} - I) l + h w = h dl + (h^2/2) D^2 l + O(h^3),
// dl = w - D l (LR2); A_c = |dl_c| / |l_c|.
//   force   The pair force k R n(l) - k l (R = r_i + r_j) is linear but for
//           k R n, and |n''[Delta, Delta]| <= (2/sqrt3) |Delta|^2 / |l|^2.  The linear
//           term h (b - H u) vanishes by the solve, so per particle
//           |F_p(h) - F_p(0)| <= h^2 sum_{c at p} k (R_c A_c^2 / sqrt3 + l_c / 2)
//           (the second term: ||K|| = k times |D^2 l| / 2 <= l / 2), times
//           1 + 3 A h for the cubic terms, A = max A_c.
//   stress  With g(l) = k R l l^T / |l| - k l l^T, |g''[Delta, Delta]| <=
//           (8 k R / |l| + 2 k) |Delta|^2 entrywise, |g'(w)| <= (k l + 3 f) |w|, and
//           V / V' = e^{h tr D}, expanding sigma(h) = (V/V') (1/V) sum_c g(l_c + Delta_c):
//           sigma(h) - sigma - h d sigma = h^2 [t d sigma - t^2 sigma / 2 + (1/2V) sum_c g'(D^2 l_c)]
//                                         + (1/V) sum_c R2_c + O(h^3),  t = tr D,
//           |R2_c| <= k (4 R_c + l_c) A_c^2 l_c h^2, which bounds every entry.
//   order   Both errors are c2 h^2 (1 + O(A h)), so log2 of the ratio of the
//           errors at h and h/2 is 2 within 10 A h.
TEST(HessianRouteSolve, NonAffineSolveIsTheLinearisedEquilibrium) {
  using T = bin50;
  using std::sqrt;
  const System<T> s = rigid_part(widen<T>(packing()));
  const CellList<T> cells = cells_of(s);
  const auto p = spring_params<T>();
  const LinearResponse<T> r = linear_response<Spring>(s, cells, p);
  ASSERT_EQ(r.rattlers, 0u);
  ASSERT_EQ(r.particles, s.particles.size());
  const ContactNetwork<T> net = contact_network<Spring>(s, cells, p);  // blocks = particle indices here
  const auto pairs0 = [&] {
    auto pairs = contact_pairs<Spring>(s, cells, p);
    std::sort(pairs.begin(), pairs.end());
    return pairs;
  }();
  const T h = T(1) / (T(1u << 20) * T(1u << 20));  // 2^-40, so h/2 is exact
  const double k = double(stiffness<T>()), V = double(s.box.volume());

  for (ProbeMode mode : probe_modes) {
    const int m = static_cast<int>(mode);
    const Vec3<T> d = probe_direction<T>(mode);
    const std::vector<Vec3<T>>& u = r.non_affine[m];
    std::vector<double> force_bound(s.particles.size(), 0.0);
    double A = 0, stress_sum = 0;
    for (const NetworkContact<T>& c : net.contacts) {
      const double l = double(c.distance), R = double(s.particles.radius[c.i] + s.particles.radius[c.j]);
      const Vec3<T> dl = u[c.j] - u[c.i] - c.distance * d.cwiseProduct(c.normal);
      const double a = double(dl.norm()) / l;
      A = std::max(A, a);
      const double per_contact = k * (R * a * a / sqrt(3.0) + l / 2);
      force_bound[c.i] += per_contact;
      force_bound[c.j] += per_contact;
      stress_sum += (k * l + 3 * double(c.force)) * l / 2 + k * (4 * R + l) * a * a * l;
    }
    const double tr = double(d.sum()), hd = double(h);
    const double stress_bound = hd * hd *
                                (std::abs(tr) * max_abs(r.d_stress[m]) + tr * tr * max_abs(net.stress) / 2 + stress_sum / V) *
                                (1 + 3 * A * hd);

    const ProbeChange<T> full = change(s, d, u, h), half = change(s, d, u, T(h / 2));
    const ProbeChange<T> affine_only = change(s, d, std::vector<Vec3<T>>(s.particles.size(), Vec3<T>::Zero()), h);
    EXPECT_EQ(full.pairs, pairs0) << "a contact opened or closed: h too large";
    EXPECT_EQ(half.pairs, pairs0);
    double force_h = 0, force_half = 0, force_affine = 0, worst_ratio = 0;
    for (std::size_t i = 0; i < s.particles.size(); ++i) {
      const double bound = force_bound[i] * hd * hd * (1 + 3 * A * hd);
      const double f = double(full.force[i].norm());
      EXPECT_LE(f, bound) << "particle " << i;
      worst_ratio = std::max(worst_ratio, f / bound);
      force_h = std::max(force_h, f);
      force_half = std::max(force_half, double(half.force[i].norm()));
      force_affine = std::max(force_affine, double(affine_only.force[i].norm()));
    }
    const double stress_h = max_abs(Mat3<T>(full.stress - h * r.d_stress[m]));
    const double stress_half = max_abs(Mat3<T>(half.stress - (h / 2) * r.d_stress[m]));
    EXPECT_LE(stress_h, stress_bound);
    const double force_order = std::log2(force_h / force_half), stress_order = std::log2(stress_h / stress_half);
    EXPECT_NEAR(force_order, 2, 10 * A * hd);
    EXPECT_NEAR(stress_order, 2, 10 * A * hd);
    std::printf("[measured] %s probe, h = 2^-40, A = %.3g: max|dF| = %.3g N (affine step alone %.3g N), "
                "%.2g of its bound; order %.12f; stress error %.3g Pa = %.3g of h|d sigma|, %.2g of its bound; order %.12f\n",
                std::string(probe_mode_name(mode)).c_str(), A, force_h, force_affine, worst_ratio, force_order, stress_h,
                stress_h / (hd * max_abs(r.d_stress[m])), stress_h / stress_bound, stress_order);
  }
}

// d.  (LR9): V D : (d sigma - d sigma_aff) = -b^T u + sum_p u_p . D F_p holds
// for any u (algebra of (LR3), (LR5), (LR7)); the solve makes b^T u = u^T H u
// >= 0 for a stable network (no unstable modes).  F_p, the net force of the
// network's contacts, is not exactly zero: the relaxation stopped at
// E_kin <= 1e-10 E_el, and the rattlers' contacts were dropped.  So
//   B - B_aff <= (sum_p u_p . D F_p) / (9V),   G - G_aff <= (sum_p u_p . D F_p) / (2V)
// up to round-off.  Round-off: each side of the identity sums N_c + N terms,
// bounded in total by M = sum_c 3 (k l + 3 f) |w_c| + sum_p (|b_p| + |D F_p|) |u_p|,
// each from <= 30 roundings: error <= (N_c + N + 30) u M, u the unit round-off.
void check_relaxation_bound(const PackingSpec& spec) {
  using T = double;
  const System<T> s = packing(spec);
  const CellList<T> cells = cells_of(s);
  const auto p = veridem::testing::paper_params<T>();
  LinearResponse<T> r;
  const double time = seconds([&] { r = linear_response<PaperModel>(s, cells, p); });
  EXPECT_EQ(r.unstable_modes, 0u) << spec.volume_fraction << ": the packing is not stable";
  const ContactNetwork<T> net = contact_network<PaperModel>(s, cells, p);
  const double k = stiffness<T>(), V = s.box.volume();

  // Net force of the network's contacts on each particle (+k delta n on j, the simulator's convention).
  const std::vector<bool> rattler = rattler_flags<PaperModel>(s, cells, p);
  std::vector<Vec3<T>> net_force(s.particles.size(), Vec3<T>::Zero());
  for_each_contact<PaperModel>(s, cells, p, [&](std::size_t i, std::size_t j, const Vec3<T>&, const PairGeometry<T>& g,
                                               const T&) {
    if (rattler[i] || rattler[j]) return;
    net_force[j] += k * g.overlap * g.normal;
    net_force[i] -= k * g.overlap * g.normal;
  });

  std::vector<std::size_t> particle_of(net.particles);
  for (std::size_t q = 0; q < s.particles.size(); ++q)
    if (net.block_of[q] >= 0) particle_of[net.block_of[q]] = q;

  for (ProbeMode mode : probe_modes) {
    const int m = static_cast<int>(mode);
    const Vec3<T> d = probe_direction<T>(mode);
    const std::vector<Vec3<T>>& u = r.non_affine[m];
    const VectorOf<T> b = affine_force_change(net, d);
    double btu = 0, uDF = 0, M = 0;
    for (std::size_t q = 0; q < s.particles.size(); ++q) {
      if (net.block_of[q] < 0) continue;
      const Vec3<T> bq = b.segment<3>(3 * net.block_of[q]);
      btu += bq.dot(u[q]);
      uDF += u[q].dot(d.cwiseProduct(net_force[q]));
      M += (bq.norm() + d.cwiseProduct(net_force[q]).norm()) * u[q].norm();
    }
    for (const NetworkContact<T>& c : net.contacts)
      M += 3 * (k * c.distance + 3 * c.force) * (u[particle_of[c.j]] - u[particle_of[c.i]]).norm();
    const Mat3<T> D = d.asDiagonal();
    const double lhs = V * (D.cwiseProduct(r.d_stress[m] - r.d_stress_affine[m])).sum();
    const double tolerance = (net.contacts.size() + net.particles + 30) * unit_roundoff<T>() * M;
    const std::string where = std::string(spec.volume_fraction) + " " + std::string(probe_mode_name(mode));
    EXPECT_NEAR(lhs, -btu + uDF, tolerance) << where;
    EXPECT_GT(btu, 0) << where;
    // B - B_aff = lhs / (9V), G - G_aff = lhs / (2V) (moduli.hpp)
    EXPECT_LE(lhs, std::max(0.0, uDF) + tolerance) << where << ": relaxation stiffened the probed mode";
    std::printf("[measured] %s, %s probe: b^T u = %.6g J, sum u.D F = %.3g J (force imbalance term), identity error %.3g of %.3g\n",
                spec.volume_fraction, std::string(probe_mode_name(mode)).c_str(), btu, uDF, std::abs(lhs + btu - uDF), tolerance);
  }
  const Moduli<T> relaxed = moduli_from_responses(r.d_stress[0], r.d_stress[1]);
  const Moduli<T> affine = moduli_from_responses(r.d_stress_affine[0], r.d_stress_affine[1]);
  const double k_star = k / (2 * 1e-3);
  std::printf("[measured] 128 spheres at %s (%zu in the network, %zu rattlers, C* = %.3f): B/B_aff = %.4f, "
              "G/G_aff = %.4f; B = %.4g k*, G = %.4g k*, A1 = %.3g k*, A2 = %.3g k*, B_aff = %.4g k*, G_aff = %.4g k*; "
              "linear_response (double) %.3g s\n",
              spec.volume_fraction, r.particles, r.rattlers, 2.0 * double(r.contacts) / double(r.particles), relaxed.B / affine.B,
              relaxed.G / affine.G, relaxed.B / k_star, relaxed.G / k_star, relaxed.A1 / k_star, relaxed.A2 / k_star,
              affine.B / k_star, affine.G / k_star, time);
}

TEST(HessianRouteBound, RelaxationNeverStiffensTheProbedMode) {
  check_relaxation_bound(dense_packing);
  check_relaxation_bound(looser_packing);
}

}  // namespace test_hessian_route
