// Golden family "packings": static configurations — contact detection and
// the contact sums (stress, fabric, coordination with and without rattlers,
// forces, elastic energy) from 2 to 1000 spheres.
//
// Oracle: reference/naive_contact_sums.hpp, a brute-force all-pairs sum in
// 50 digits of exactly the stored double configuration.  Tolerances are the
// round-off a double code must incur (derived below, per quantity); counts
// are exact, and the generator refuses a configuration in which some pair's
// overlap is so close to zero that round-off could decide whether it touches.
#include "reference/naive_contact_sums.hpp"
#include "veridem/golden/families.hpp"
#include "veridem/golden/prepared_state.hpp"
#include "veridem/golden/scene_text.hpp"

#include <cmath>
#include <stdexcept>

namespace veridem::golden {
// Named, not anonymous: the families compile as one unity unit (docs/building.md).
namespace packing_family {

const std::string k_text = "1e8", density_text = "2000";

struct Spec {
  std::string id, comment;
  std::vector<std::string> flags;
  System<double> (*build)();
};

System<double> two_oblique() {
  System<double> s;
  const double L = 8e-3, r1 = 0.5e-3, r2 = 1.5e-3, overlap = 1e-6;
  s.box.reference_edges = Vec3<double>(L, L, L);
  const Vec3<double> n(1.0 / 3, 2.0 / 3, 2.0 / 3), centre(L / 2, L / 2, L / 2);
  const double d = r1 + r2 - overlap;
  s.particles.position = {centre - (d / 2) * n, centre + (d / 2) * n};
  s.particles.radius = {r1, r2};
  return s;
}

// Two contacts, one across the x boundary; every particle is a rattler.
System<double> three_across_boundary() {
  System<double> s;
  s.box.reference_edges = Vec3<double>(6e-3, 6e-3, 6e-3);
  s.particles.position = {Vec3<double>(0.9e-3, 3e-3, 3e-3), Vec3<double>(4.91e-3, 3e-3, 3e-3), Vec3<double>(0.9e-3, 3e-3, 4.999e-3)};
  s.particles.radius = {1e-3, 1e-3, 1e-3};
  return s;
}

// The paper's radii (w = 3), a random gas compressed quickly to nu: a
// jammed, unrelaxed configuration (docs/scenes.md).
template <int N, int Permille> System<double> compressed() {
  const std::string scene = "seed = " + std::to_string(N + Permille) + "\n[particles]\ncount = " + std::to_string(N) +
                            "\ndensity = 2000\nradius = { distribution = \"uniform\", mean = 1e-3, width_ratio = 3 }\n"
                            "[box]\nvolume_fraction = 0.3\n[effects]\nlinear_spring = { k = 1e8 }\nnormal_dashpot = { gamma = 1 }\n"
                            "background_dissipation = { gamma_b = 0.1 }\n[time_step]\ntc_divisor = 50\n"
                            "[[stages]]\ntype = \"randomise\"\nspeed = 1\nduration = 1e-6\n"
                            "[[stages]]\ntype = \"compress\"\nvolume_fraction = 0." + std::to_string(Permille) +
                            "\nstrain_rate = 2000\n[[stages]]\ntype = \"run\"\nduration = 2e-6\n";
  return prepared_state(scene, "golden packing");
}

std::vector<Spec> specs() {
  return {
      {"packing-2-oblique", "two unequal spheres touching along (1, 2, 2)/3, overlap 1e-6 m", {"static", "oblique", "unequal-masses", "rattlers"}, two_oblique},
      {"packing-3-periodic-boundary", "three spheres, two contacts, one across the periodic boundary; all rattlers", {"static", "periodic-boundary", "rattlers"}, three_across_boundary},
      {"packing-128-nu0.660", "128 spheres (w = 3) compressed to nu = 0.66 without relaxation", {"static", "polydisperse-w3", "near-jamming", "rattlers", "periodic-boundary"}, compressed<128, 660>},
      {"packing-128-nu0.800", "128 spheres (w = 3) compressed to nu = 0.80 without relaxation", {"static", "polydisperse-w3", "dense", "periodic-boundary"}, compressed<128, 800>},
      {"packing-1000-nu0.700", "1000 spheres (w = 3) compressed to nu = 0.70 without relaxation", {"static", "polydisperse-w3", "rattlers", "periodic-boundary"}, compressed<1000, 700>},
  };
}

using reference::Real;

std::vector<bin50> tensor(const reference::Tensor3& t) {
  std::vector<bin50> v;
  for (const auto& row : t)
    for (const Real& x : row) v.push_back(x);
  return v;
}

Case make_case(const Spec& spec) {
  System<double> s = spec.build();
  s.particles.velocity.assign(s.particles.size(), Vec3<double>::Zero());
  s.particles.mass.clear();
  for (const double r : s.particles.radius) s.particles.mass.push_back(sphere_volume(r) * std::stod(density_text));
  const double k = std::stod(k_text);
  reference::StaticPacking p;
  for (const auto& x : s.particles.position) p.position.push_back({x.x(), x.y(), x.z()});
  p.radius.assign(s.particles.radius.begin(), s.particles.radius.end());
  const Vec3<double> L = s.box.edges();
  p.edges = {L.x(), L.y(), L.z()};
  p.k = k;
  const reference::NaiveSums x = reference::naive_contact_sums(p);

  // Round-off of a double code (u = 2^-53): an overlap is a difference of
  // positions of size <= L plus radii, so it carries ~4 u (L + 2 r_max) of
  // absolute error; each force k delta inherits it, each sum adds u per term.
  const double u = eps<double>() / 2;
  const double r_max = s.particles.largest_radius();
  const double overlap_error = 4 * u * (L.maxCoeff() + 2 * r_max);
  const std::size_t n = s.particles.size(), contacts = x.contacts.size();
  std::vector<std::size_t> z(n, 0);
  double stiffness_lengths = 0, force_lengths = 0, volume_weights = 0, volume_over_length = 0, overlaps = 0, f_max = 0;
  using std::abs;
  for (const auto& c : x.contacts) {
    ++z[c.i], ++z[c.j];
    const double l = double(c.distance), f = k * double(c.overlap);
    const double v = double(4 * pi<Real>() * (p.radius[c.i] * p.radius[c.i] * p.radius[c.i] + p.radius[c.j] * p.radius[c.j] * p.radius[c.j]) / 3);
    stiffness_lengths += k * l, force_lengths += f * l, volume_weights += v, volume_over_length += v / l;
    overlaps += double(c.overlap), f_max = std::max(f_max, f);
  }
  // No pair may sit within round-off of touching: then "in contact" would be a matter of rounding.
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j) {
      Real d2 = 0;
      for (int a = 0; a < 3; ++a) {
        Real l = p.position[j][a] - p.position[i][a];
        while (l > p.edges[a] / 2) l -= p.edges[a];
        while (l < -p.edges[a] / 2) l += p.edges[a];
        d2 += l * l;
      }
      if (abs(double(p.radius[i] + p.radius[j] - sqrt(d2))) < 1000 * overlap_error)
        throw std::logic_error("golden packings: in " + spec.id + " particles " + std::to_string(i) + " and " + std::to_string(j) +
                               " are within round-off of touching");
    }
  const std::size_t z_max = n ? *std::max_element(z.begin(), z.end()) : 0;
  const double V = L.x() * L.y() * L.z();
  const double sums = double(contacts + 4) * u;
  const double stress_tol = (stiffness_lengths * overlap_error + 2 * sums * force_lengths) / V;
  const double fabric_tol = (volume_over_length * 8 * u * (L.maxCoeff() + 2 * r_max) + sums * volume_weights) / V;
  const std::string from = "brute force over all pairs, 50 digits, of the stored configuration (reference/naive_contact_sums.hpp)";
  const std::string overlap_reason = "double round-off: each overlap carries 4 u (L + 2 r_max), each sum u per term (u = 2^-53)";

  Case c;
  c.id = spec.id, c.kind = "packing", c.comment = spec.comment, c.flags = spec.flags;
  c.state = s;
  c.parameters = {{"k", k, k_text, "kg/s^2"}, {"density", std::stod(density_text), density_text, "kg/m^3"}};
  c.scene = "# golden case " + c.id + ": " + c.comment + "\nprecision = \"double\"\n\n" + toml_start("packings", c.id) + "\n" +
            "[effects]\nlinear_spring = { k = " + k_text + " }\n\n[time_step]\nseconds = 1e-9\n\n[[stages]]\ntype = \"run\"\n"
            "duration = 1e-9\n\n[output]\nsample_every = 1\n";
  std::vector<bin50> pairs, force;
  for (const auto& ct : x.contacts) pairs.insert(pairs.end(), {bin50(ct.i), bin50(ct.j)});
  for (const auto& f : x.force) force.insert(force.end(), f.begin(), f.end());
  Expected contact_pairs = expected("contact_pairs", {contacts, 2}, pairs, "1", from, 0, 0, "exact: no pair is within 1000x round-off of touching");
  contact_pairs.comparison = "rows-unordered";
  contact_pairs.convention = "rows (i, j), i < j, particle ids of input/particles/all";
  const double C = 2.0 * double(contacts) / double(n);
  const double C_star = x.nonrattlers ? 2.0 * double(x.nonrattler_contacts) / double(x.nonrattlers) : 0.0;
  const Real trace_s = (x.stress[0][0] + x.stress[1][1] + x.stress[2][2]), trace_f = x.fabric[0][0] + x.fabric[1][1] + x.fabric[2][2];
  auto deviatoric = [](const reference::Tensor3& t) {
    const Real m = (t[0][0] + t[1][1] + t[2][2]) / 3;
    Real ss = 0;
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) ss += (t[a][b] - (a == b ? m : Real(0))) * (t[a][b] - (a == b ? m : Real(0)));
    return Real(sqrt(Real(3) / 2 * ss));
  };
  c.expected = {
      expected("contacts", {}, {bin50(contacts)}, "1", from, 0, 0, "exact: no pair is within 1000x round-off of touching"),
      contact_pairs,
      expected("force", {n, 3}, force, "N", from, double(z_max) * (k * overlap_error + 2 * u * f_max), 0,
               "double round-off: Z_max contacts, each k * 4 u (L + 2 r_max) plus u per term"),
      expected("stress", {3, 3}, tensor(x.stress), "Pa", from, stress_tol, 0, overlap_reason),
      expected("pressure", {}, {bin50(trace_s / 3)}, "Pa", from, stress_tol, 0, overlap_reason),
      expected("stress_dev", {}, {bin50(deviatoric(x.stress))}, "Pa", from, 3 * stress_tol, 0, overlap_reason + "; eq. (1) is 3-Lipschitz in the components"),
      expected("fabric", {3, 3}, tensor(x.fabric), "1", from, fabric_tol, 0, "double round-off: n carries 8 u (L + 2 r_max)/|l|, each sum u per term"),
      expected("fabric_v", {}, {bin50(trace_f)}, "1", from, 3 * fabric_tol, 0, "three fabric components"),
      expected("fabric_dev", {}, {bin50(deviatoric(x.fabric))}, "1", from, 3 * fabric_tol, 0, "eq. (1) is 3-Lipschitz in the components"),
      expected("coordination", {}, {bin50(C)}, "1", "2 N_c / N of the brute-force contact count", 0, 2 * u, "a ratio of exact counts, rounded once"),
      expected("coordination_nonrattler", {}, {bin50(C_star)}, "1", "2 N_c*/N* after removing particles with < 4 contacts, repeatedly (0 if none is left)", 0, 2 * u, "a ratio of exact counts, rounded once"),
      expected("rattler_fraction", {}, {bin50(double(n - x.nonrattlers) / double(n))}, "1", "(N - N*)/N", 2 * u, 0, "a ratio of exact counts, rounded once"),
      expected("volume_fraction", {}, {bin50(x.volume_fraction)}, "1", from, 0, double(n + 10) * u, "N sphere volumes, each rounded a few times, summed"),
      expected("elastic_energy", {}, {bin50(x.elastic_energy)}, "J", from, k * overlaps * overlap_error + sums * double(x.elastic_energy), 0,
               "double round-off: k delta err per contact, u per term"),
  };
  for (Expected& q : c.expected) q.precision = "bin50";
  return c;
}

}  // namespace packing_family

std::vector<std::string> packing_ids() {
  std::vector<std::string> ids;
  for (const packing_family::Spec& s : packing_family::specs()) ids.push_back(s.id);
  return ids;
}

std::vector<Case> packing_cases(const Selection& selection) {
  std::vector<Case> cases;
  for (const packing_family::Spec& s : packing_family::specs())
    if (selection.wants(s.id)) cases.push_back(packing_family::make_case(s));
  return cases;
}

}  // namespace veridem::golden
