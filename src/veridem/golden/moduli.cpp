// Golden family "moduli": B, A1, A2, G (paper eq. 3) of relaxed random
// packings of the paper's spheres (w = 3), isotropic and after pure shear.
//
// Oracle: the Hessian route (moduli/linear_response.hpp) in float128 on the
// stored state, the tangent moduli.  The second route, veridem's strain
// probes in double (moduli/probe.hpp, relaxed by FIRE), sets the tolerance
// and must pass it before a case is written:
//   - a one-sided probe of amplitude e is a secant; it differs from the
//     tangent by its first-order term, measured as |M(+e) - M(-e)| / 2,
//     plus an O(e^2) remainder, bounded here by the same amount again (x2);
//   - a probe relaxed to tau is off by at most 2 tau |sigma| / e: a state
//     relaxed to r_F <= tau carries a stress error of about tau |sigma|, in
//     the base and in the strained state (docs/verification.md, "Moduli").
// Both are stress errors divided by e, so one absolute tolerance serves all
// four moduli of a case: the largest over them.  It admits any code that
// takes the tangent, or probes with |e| <= 1e-6 and tau <= 1e-10.
#include "veridem/contact/model_parameters.hpp"
#include "veridem/golden/families.hpp"
#include "veridem/golden/prepared_state.hpp"
#include "veridem/golden/scene_text.hpp"
#include "veridem/golden/widen.hpp"
#include "veridem/moduli/linear_response.hpp"
#include "veridem/moduli/probe.hpp"
#include "veridem/protocol/compiled_models.hpp"

#include <array>
#include <cstdio>
#include <stdexcept>

namespace veridem::golden {
// Named, not anonymous: the families compile as one unity unit (docs/building.md).
namespace moduli_family {

const std::string& dt_text = packing_dt_text;  // families.hpp
const std::string amplitude_text = "1e-6", tau_text = "1e-10";

struct Spec {
  std::string id, comment;
  std::vector<std::string> flags;
  std::string volume_fraction;
  std::string shear;  // deviatoric strain of a pure shear before the final relaxation; empty: none
};

std::vector<Spec> specs() {
  return {
      {"moduli-128-nu0.70", "128 spheres (w = 3), compressed to nu = 0.70 and relaxed", {"moduli", "relaxed", "polydisperse-w3", "isotropic", "rattlers"}, "0.70", ""},
      {"moduli-128-nu0.75", "128 spheres (w = 3), compressed to nu = 0.75 and relaxed", {"moduli", "relaxed", "polydisperse-w3", "isotropic"}, "0.75", ""},
      {"moduli-128-nu0.80", "128 spheres (w = 3), compressed to nu = 0.80 and relaxed", {"moduli", "relaxed", "polydisperse-w3", "isotropic", "dense"}, "0.80", ""},
      {"moduli-128-nu0.75-sheared", "128 spheres (w = 3) at nu = 0.75, pure shear to eps_dev = 0.1, then relaxed: anisotropic by the shear, not only by finite size",
       {"moduli", "relaxed", "polydisperse-w3", "anisotropic"}, "0.75", "0.1"},
  };
}

// The state: a gas compressed to nu, sheared if asked, relaxed to an
// unbalanced force ratio of 1e-11 (below the probes' 1e-10) and set at rest.
System<double> relaxed_state(const Spec& spec) {
  std::string scene =
      "seed = 11\n[particles]\ncount = 128\ndensity = 2000\nradius = { distribution = \"uniform\", mean = 1e-3, width_ratio = 3 }\n"
      "[box]\nvolume_fraction = 0.3\n[effects]\nlinear_spring = { k = 1e8 }\nnormal_dashpot = { gamma = 1 }\n"
      "background_dissipation = { gamma_b = 0.1 }\n[time_step]\nseconds = " + dt_text + "\n"
      "[[stages]]\ntype = \"randomise\"\nspeed = 1\nduration = 1e-5\n"
      "[[stages]]\ntype = \"compress\"\nvolume_fraction = 0.6\nstrain_rate = 2000\n"
      "[[stages]]\ntype = \"compress\"\nvolume_fraction = " + spec.volume_fraction + "\nstrain_rate = 200\n";
  if (!spec.shear.empty())
    scene += "[[stages]]\ntype = \"relax\"\nunbalanced_force = 1e-3\nmax_duration = 1e-3\n"
             "[[stages]]\ntype = \"shear\"\nstrain_rate = -200\ndeviatoric_strain = " + spec.shear + "\n";
  scene += "[[stages]]\ntype = \"relax\"\nunbalanced_force = 1e-11\nmax_duration = 0.02\n";
  System<double> s = prepared_state(scene, "golden moduli " + spec.id);
  s.particles.velocity.assign(s.particles.size(), Vec3<double>::Zero());
  return s;
}

std::array<double, 4> in_pascal(const Moduli<double>& m) { return {m.B, m.A1, m.A2, m.G}; }

template <class M> Case make_case(const Spec& spec) {
  const System<double> s = relaxed_state(spec);
  const auto params = make_params<M>(1e8, 1.0, 0.1);
  const double dt = std::stod(dt_text), e = std::stod(amplitude_text), tau = std::stod(tau_text);
  double stress_norm = 0;
  auto probe = [&](double amplitude) {
    const ProbeResult<double> r = probe_moduli<M>(s, params, dt, {amplitude, {tau, 0.02, RelaxationMethod::fire}});
    if (!r.relaxed()) throw std::logic_error("golden moduli: a probe of " + spec.id + " did not relax");
    stress_norm = r.base_stress.norm();
    return in_pascal(r.moduli);
  };
  const std::array<double, 4> plus = probe(e), minus = probe(-e);

  Simulation<M, float128> wide(widen<float128>(s), make_params<M>(float128(100000000), float128(1), float128(1) / 10), float128(dt));
  const Moduli<float128> tangent = hessian_moduli<M>(wide.system(), wide.cells(), wide.params());
  const std::array<bin50, 4> value{bin50(tangent.B), bin50(tangent.A1), bin50(tangent.A2), bin50(tangent.G)};

  double first_order = 0;
  for (int q = 0; q < 4; ++q) first_order = std::max(first_order, std::abs(plus[q] - minus[q]) / 2);
  const double relaxation = 2 * tau * stress_norm / e;
  const double tolerance = 2 * first_order + relaxation;
  const char* names[4] = {"B", "A1", "A2", "G"};
  for (int q = 0; q < 4; ++q)
    for (double probed : {plus[q], minus[q]})
      if (!(std::abs(probed - double(value[q])) <= tolerance))
        throw std::logic_error("golden moduli: in " + spec.id + " veridem's probe " + names[q] + " = " + to_decimal(probed) +
                               " Pa misses the Hessian route's " + to_decimal(double(value[q])) + " Pa by more than " + to_decimal(tolerance));

  Case c;
  c.id = spec.id, c.kind = "packing_moduli", c.comment = spec.comment, c.flags = spec.flags;
  c.state = s;
  const double k_star = 1e8 / (2 * 1e-3);
  c.parameters = {{"k", 1e8, "1e8", "kg/s^2"},
                  {"gamma", 1, "1", "kg/s"},
                  {"gamma_b", 0.1, "0.1", "kg/s"},
                  {"density", 2000, "2000", "kg/m^3"},
                  {"dt", dt, dt_text, "s"},
                  {"k_star", k_star, "5e10", "Pa"},
                  {"amplitude", e, amplitude_text, "1"},
                  {"unbalanced_force", tau, tau_text, "1"}};
  c.text_parameters = {{"contact_end", "overlap"}};
  c.scene = "# golden case " + c.id + ": " + c.comment + "\n# Its moduli: veridem run this scene -o out.h5, then veridem moduli out.h5 "
            "[--route hessian]\nprecision = \"double\"\n\n" + toml_start("moduli", c.id) + "\n" + toml_model("1e8", "1", "0.1", "overlap", dt) +
            "\n[probes]\namplitude = " + amplitude_text + "\nunbalanced_force = " + tau_text + "\nmax_duration = 0.02\nrelaxation = \"fire\"\n\n"
            "[[stages]]\ntype = \"relax\"\nunbalanced_force = 1e-11\nmax_duration = 1e-4\n";
  const std::string oracle = "Hessian route (tangent moduli: affine response plus the non-affine relaxation from the stiffness "
                             "matrix, rattlers removed; moduli/linear_response.hpp) in float128 of the stored state";
  char reason[400];
  std::snprintf(reason, sizeof reason,
                "admits the tangent or a probe with |e| <= 1e-6, tau <= 1e-10: 2 x first-order term |M(+e) - M(-e)|/2 = %.3g Pa "
                "plus the relaxation bound 2 tau |sigma| / e = %.3g Pa, from veridem's probes (which pass it)", 2 * first_order, relaxation);
  for (int q = 0; q < 4; ++q) {
    Expected x = expected(names[q], {}, {value[q]}, "Pa", oracle, tolerance, 0, reason);
    x.convention = "eq. (3) with compression-positive strain steps e (1,1,1) and e (1,0,-1) along the box's x, y, z and signed deviators "
                  "Q_dev = (sqrt3/2)(Q_xx - Q_zz) (docs/model.md, \"Moduli\")";
    x.precision = "bin50";
    c.expected.push_back(x);
  }
  return c;
}

}  // namespace moduli_family

std::vector<std::string> moduli_ids() {
  std::vector<std::string> ids;
  for (const moduli_family::Spec& s : moduli_family::specs()) ids.push_back(s.id);
  return ids;
}

std::vector<Case> moduli_cases(const Selection& selection) {
  std::vector<Case> cases;
  for (const moduli_family::Spec& s : moduli_family::specs())
    if (selection.wants(s.id))
      cases.push_back(moduli_family::make_case<PaperModel>(s));
  return cases;
}

}  // namespace veridem::golden
