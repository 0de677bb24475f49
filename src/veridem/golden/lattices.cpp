// Golden family "lattices": the four moduli and the pressure of ideal FCC
// and simple cubic lattices of equal spheres at several overlaps.
//
// Oracle: the closed forms of reference/lattice_elastic_constants.hpp (every
// particle of a Bravais lattice is a centre of inversion, so the affine
// response is exact): B = K, G = C11 - C12, A1 = A2 = 0 along the cubic axes
// (docs/model.md, "Moduli"), evaluated in 50 digits.
#include "reference/lattice_elastic_constants.hpp"
#include "reference/real.hpp"
#include "veridem/golden/families.hpp"
#include "veridem/golden/scene_text.hpp"
#include "veridem/lattice/lattice.hpp"

namespace veridem::golden {
// Named, not anonymous: the families compile as one unity unit (docs/building.md).
namespace lattice_family {

const std::string k_text = "1e8", density_text = "2000", radius_text = "1e-3";

struct Spec {
  LatticeKind kind;
  std::string overlap;  // per diameter
  std::string id() const { return std::string("lattice-") + (kind == LatticeKind::fcc ? "fcc" : "sc") + "-overlap" + overlap; }
};

std::vector<Spec> specs() {
  std::vector<Spec> all;
  for (LatticeKind kind : {LatticeKind::fcc, LatticeKind::simple_cubic})
    for (const char* x : {"1e-4", "1e-3", "1e-2"}) all.push_back({kind, x});
  return all;
}

Case make_case(const Spec& spec) {
  using R = reference::Real;
  const bool fcc = spec.kind == LatticeKind::fcc;
  const R radius(radius_text), k(k_text), overlap = R(spec.overlap) * 2 * R(radius_text);
  const auto c = fcc ? reference::fcc_elastic_constants(radius, k, overlap) : reference::simple_cubic_elastic_constants(radius, k, overlap);
  const double overlap_double = double(overlap);
  Case g;
  g.id = spec.id(), g.kind = "lattice_moduli";
  g.comment = std::string(fcc ? "FCC" : "simple cubic") + " lattice of 3^3 cubes of spheres of radius 1 mm, every contact overlapping by " +
              spec.overlap + " of the diameter";
  g.flags = {fcc ? "lattice-fcc" : "lattice-sc", "moduli", "closed-form", "static"};
  g.state = cubic_lattice<double>(spec.kind, 3, std::stod(radius_text), overlap_double, std::stod(density_text));
  g.parameters = {{"k", std::stod(k_text), k_text, "kg/s^2"},
                  {"density", std::stod(density_text), density_text, "kg/m^3"},
                  {"radius", std::stod(radius_text), radius_text, "m"},
                  {"overlap", overlap_double, to_decimal(overlap_double), "m"}};
  g.scene = "# golden case " + g.id + ": " + g.comment + "\n# Its moduli: veridem moduli --lattice " + (fcc ? "fcc" : "sc") +
            " --overlap " + spec.overlap + "\nprecision = \"double\"\n\n" + toml_start("lattices", g.id) +
            "\n[effects]\nlinear_spring = { k = " + k_text + " }\n\n[time_step]\nseconds = 1e-9\n\n[[stages]]\ntype = \"run\"\n"
            "duration = 1e-9\n";
  const std::string oracle = std::string("closed form of the ideal lattice, 50 digits (reference/lattice_elastic_constants.hpp): ") +
                             (fcc ? "B = K, G = C11 - C12" : "B = K, G = C11 - C12 (affine; the lattice is unstable to relaxation)");
  const std::string secant = "a secant probe of amplitude e <= 1e-6 differs from the tangent by O(e): 1.5e-6 relative measured at e = 1e-6 (docs/verification.md); double round-off is far below";
  const double K = double(c.K), u = eps<double>() / 2;
  const double L = g.state.box.edges().maxCoeff();
  g.expected = {
      expected("B", {}, {bin50(c.K)}, "Pa", oracle, 0, 1e-5, secant),
      expected("A1", {}, {bin50(0)}, "Pa", oracle, 1e-5 * K, 0, "zero by cubic symmetry; 1e-5 B: " + secant),
      expected("A2", {}, {bin50(0)}, "Pa", oracle, 1e-5 * K, 0, "zero by cubic symmetry; 1e-5 B: " + secant),
      expected("G", {}, {bin50(c.C11 - c.C12)}, "Pa", oracle, 0, 1e-5, secant),
      expected("pressure", {}, {bin50(c.p0)}, "Pa", std::string("closed form p0 of the ideal lattice, 50 digits (reference/lattice_elastic_constants.hpp)"), 0,
               8 * u * (L + 2 * std::stod(radius_text)) / overlap_double + 4 * u,
               "the stored positions are rounded: each overlap carries 8 u (L + 2 r) of absolute error (u = 2^-53)"),
  };
  for (Expected& q : g.expected) q.precision = "bin50";
  return g;
}

}  // namespace lattice_family

std::vector<std::string> lattice_ids() {
  std::vector<std::string> ids;
  for (const lattice_family::Spec& s : lattice_family::specs()) ids.push_back(s.id());
  return ids;
}

std::vector<Case> lattice_cases(const Selection& selection) {
  std::vector<Case> cases;
  for (const lattice_family::Spec& s : lattice_family::specs())
    if (selection.wants(s.id())) cases.push_back(lattice_family::make_case(s));
  return cases;
}

}  // namespace veridem::golden
