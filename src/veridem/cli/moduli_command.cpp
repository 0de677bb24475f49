// veridem moduli STATE.h5 | --lattice fcc|bcc|hcp|sc: the four moduli of eq. (3),
// normalised by the law's stress unit k* (k / (2 <r>) for the linear spring;
// docs/model.md, "Observables").
#include "veridem/cli/commands.hpp"
#include "veridem/app/measure.hpp"

#include <cstdio>
#include <memory>
#include <stdexcept>

namespace veridem::cli {
namespace {

struct ModuliArgs {
  ModuliRequest request;
  std::string route = "probe";
  bool json = false;
};

void print_json(const ModuliReport& r) {
  std::printf("{\"source\": \"%s\", \"precision\": \"%s\", \"route\": \"%s\", \"k_star\": %.17g, \"B\": %.17g, "
              "\"A1\": %.17g, \"A2\": %.17g, \"G\": %.17g, \"particles\": %zu, \"contacts\": %zu, \"seconds\": %.3f",
              r.source.c_str(), r.precision.c_str(), r.route.c_str(), r.k_star, r.B, r.A1, r.A2, r.G, r.particles,
              r.contacts, r.seconds);
  if (r.route == "probe")
    std::printf(", \"amplitude\": %.17g, \"unbalanced_force\": %.17g, \"relaxation\": \"%s\", \"relaxed\": %s, "
                "\"contacts_opened\": [%zu, %zu], \"contacts_closed\": [%zu, %zu], \"relaxation_steps\": [%zu, %zu, %zu]",
                r.amplitude, r.unbalanced_force, r.relaxation.c_str(), r.relaxed ? "true" : "false", r.opened[0], r.opened[1], r.closed[0],
                r.closed[1], r.relaxation_steps[0], r.relaxation_steps[1], r.relaxation_steps[2]);
  else
    std::printf(", \"rattlers\": %zu, \"unstable_modes\": %zu, \"residual\": %.17g, \"solver\": \"%s\"", r.rattlers,
                r.unstable_modes, r.residual, r.solver.c_str());
  std::printf("}\n");
}

void print_text(const ModuliReport& r) {
  std::printf("%s, %s precision, %s route\n", r.source.c_str(), r.precision.c_str(), r.route.c_str());
  std::printf("  B/k* = %.10g   A1/k* = %.10g   A2/k* = %.10g   G/k* = %.10g   (k* = %.6g Pa)\n", r.B, r.A1, r.A2, r.G,
              r.k_star);
  if (r.route == "probe") {
    std::printf("  amplitude %g, relaxed (%s) to unbalanced force <= %g: %s (steps: base %zu, volumetric %zu, deviatoric %zu; %.2f s)\n",
                r.amplitude, r.relaxation.c_str(), r.unbalanced_force, r.relaxed ? "yes" : "NO", r.relaxation_steps[0],
                r.relaxation_steps[1], r.relaxation_steps[2], r.seconds);
    std::printf("  %zu contacts; opened (lost) / closed (new) by the volumetric probe %zu/%zu, by the deviatoric probe %zu/%zu\n",
                r.contacts, r.opened[0], r.closed[0], r.opened[1], r.closed[1]);
  } else {
    std::printf("  %zu contacts among %zu particles, %zu rattlers left out, solve residual %.2e (%s; %.2f s)\n", r.contacts,
                r.particles - r.rattlers, r.rattlers, r.residual, r.solver.c_str(), r.seconds);
    if (r.unstable_modes)
      std::printf("  WARNING: the stiffness matrix has %zu negative eigenvalues: the state is not a stable equilibrium\n",
                  r.unstable_modes);
  }
}

}  // namespace

Command add_moduli_command(CLI::App& app) {
  auto a = std::make_shared<ModuliArgs>();
  ModuliRequest& q = a->request;
  CLI::App* c = app.add_subcommand("moduli", "Measure the moduli B, A1, A2, G (paper eq. 3, normalised by k*) of a saved "
                                             "state or of an ideal lattice, by strain probes or by the Hessian.");
  c->footer("Examples:\n"
            "  veridem moduli default.h5                       the last state of a run, probe route\n"
            "  veridem moduli default.h5 --stage 4_relax --route hessian --json\n"
            "  veridem moduli --lattice fcc --overlap 0.01 --precision float128 --json\n"
            "  veridem moduli --lattice fcc --overlap 0.05 --prestrain 0.02 --route hessian");
  c->add_option("state", q.state_file, "A veridem run file (HDF5)")->check(CLI::ExistingFile);
  c->add_option("--stage", q.stage, "Which stage's final state (default: the last)");
  c->add_option("--lattice", q.lattice, "Build an ideal lattice of spheres of radius 1 mm instead: fcc, bcc, hcp (ideal c/a, "
                                        "c along z; --cells >= 3) or sc (bcc and sc are unstable with these contacts: the "
                                        "Hessian route counts the modes)")
      ->check(CLI::IsMember({"fcc", "bcc", "hcp", "sc"}));
  c->add_option("--prestrain", q.prestrain, "Lattice: a pure-shear box strain -s (1, 0, -1) (x compressed for s > 0) before "
                                            "measuring, an anisotropic state with A1 != A2 != 0")
      ->capture_default_str();
  c->add_option("--overlap", q.overlap, "Lattice contact overlap / diameter")->capture_default_str();
  c->add_option("--cells", q.cells, "Lattice cubes per edge")->capture_default_str()->check(CLI::Range(1, 50));
  add_precision_option(*c, q.precision, "Precision of a lattice (a state is measured in its file's precision)");
  c->add_option("--route", a->route, "probe (strain steps, relaxed) or hessian (linear response)")
      ->check(CLI::IsMember({"probe", "hessian"}))
      ->capture_default_str();
  c->add_option("--amplitude", q.amplitude, "Probe strain amplitude, compression positive (default: the scene's [probes], 1e-6)");
  c->add_option("--unbalanced-force", q.unbalanced_force, "Relaxation criterion tau (default: the scene's, 1e-9)");
  c->add_option("--max-duration", q.max_duration, "Longest relaxation [s] (default: the scene's, 0.01)");
  c->add_option("--relaxation", q.relaxation, "How probes relax: damped (the scene's dynamics) or fire (FIRE) (default: the scene's, damped)");
  c->add_flag("--ldlt", q.ldlt_only, "Hessian route: solve by Eigen's LDL^T in the run's precision alone (the independent fallback; default: CHOLMOD, refined in wide precisions)");
  c->add_flag("--json", a->json, "Print one JSON object (keys B, A1, A2, G, ...)");
  return [a, c]() {
    if (a->request.state_file.empty() == a->request.lattice.empty()) {
      std::fprintf(stderr, "veridem moduli: give either a state file or --lattice fcc|bcc|hcp|sc\n");
      return 2;
    }
    a->request.route = a->route == "hessian" ? ModuliRoute::hessian : ModuliRoute::probe;
    ModuliReport r;
    try {
      r = measure_moduli(a->request);
    } catch (const std::invalid_argument& e) {
      std::fprintf(stderr, "veridem moduli: %s\n", e.what());
      return 2;
    }
    if (a->json) print_json(r);
    else print_text(r);
    if (!r.relaxed) {
      std::fprintf(stderr, "veridem moduli: a relaxation did not reach equilibrium (no contact left, or --max-duration too short); the moduli are not reliable\n");
      return 3;
    }
    return 0;
  };
}

}  // namespace veridem::cli
