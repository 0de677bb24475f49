// veridem collide --r1 R1 --r2 R2 [...]: one head-on collision, measured,
// next to the exact solution from reference/.
#include "reference/two_body_collision.hpp"
#include "veridem/cli/commands.hpp"
#include "veridem/app/collide.hpp"

#include <cstdio>
#include <memory>

namespace veridem::cli {
namespace {

struct CollideArgs {
  CollideInput input;
  bool json = false;
};

reference::CollisionResult exact_solution(const CollideResult& r, const std::string& end) {
  reference::CollisionSetup s;
  s.r1 = r.r1, s.r2 = r.r2, s.m1 = r.m1, s.m2 = r.m2;
  s.k = r.k, s.gamma = r.gamma, s.gamma_b = r.gamma_b;
  s.gap = r.gap, s.v1 = r.v1, s.v2 = r.v2;
  s.end = (end == "force" && r.gamma > 0) ? reference::ContactEnd::force : reference::ContactEnd::overlap;
  return reference::collide(s);
}

}  // namespace

Command add_collide_command(CLI::App& app) {
  auto a = std::make_shared<CollideArgs>();
  CollideInput& in = a->input;
  CLI::App* c = app.add_subcommand("collide", "Simulate one head-on collision of two free spheres; print the measured "
                                              "restitution coefficient and contact time next to the exact values.");
  c->footer("Example (the paper's smallest pair: e = 0.804, t_c = 0.2279 us):\n"
            "  veridem collide --r1 0.5e-3 --r2 0.5e-3\n"
            "  veridem collide --r1 0.5e-3 --r2 1.5e-3 --gamma-b 0.1 --end force --precision float128 --json");
  c->add_option("--r1", in.r1, "Radius of sphere 1 [m]")->required();
  c->add_option("--r2", in.r2, "Radius of sphere 2 [m]")->required();
  c->add_option("--k", in.k, "Spring stiffness [kg/s^2]")->capture_default_str();
  c->add_option("--gamma", in.gamma, "Normal dashpot [kg/s] (0: no dashpot)")->capture_default_str();
  c->add_option("--gamma-b", in.gamma_b, "Background dissipation [kg/s] (0: none)")->capture_default_str();
  c->add_option("--rho", in.rho, "Density [kg/m^3]")->capture_default_str();
  c->add_option("--v0", in.v0, "Initial approach speed [m/s]")->capture_default_str();
  c->add_option("--dt-frac", in.dt_divisor, "Time step dt = t_c / N, t_c of this pair with the zero-overlap end")->capture_default_str();
  c->add_option("--end", in.end, "Contact end: overlap (paper) or force (never tensile)")
      ->check(CLI::IsMember({"overlap", "force"}))
      ->capture_default_str();
  c->add_option("--scheme", in.scheme, "Integrator: velocity_verlet (LAMMPS's) or rk4_events (docs/accuracy-cost.md)")
      ->check(CLI::IsMember({"velocity_verlet", "rk4_events"}))
      ->capture_default_str();
  add_precision_option(*c, in.precision, "Precision of the simulation");
  c->add_flag("--json", a->json, "Print one JSON object (keys e, t_c, e_exact, t_c_exact, ...)");
  return [a]() {
    const std::string precision(precision_names[static_cast<int>(a->input.precision)]);
    CollideResult r;
    try {
      r = collide(a->input);
    } catch (const std::invalid_argument& e) {
      std::fprintf(stderr, "veridem collide: %s\n", e.what());
      return 2;
    }
    const reference::CollisionResult x = exact_solution(r, a->input.end);
    const double e_exact = double(x.e), t_c_exact = double(x.t_c), overlap_exact = double(x.max_overlap);
    if (a->json) {
      std::printf("{\"precision\": \"%s\", \"end\": \"%s\", \"dt\": %.17g, \"steps\": %zu, \"e\": %.17g, \"t_c\": %.17g, "
                  "\"max_overlap\": %.17g, \"e_separation\": %.17g, \"e_exact\": %.17g, \"t_c_exact\": %.17g, "
                  "\"max_overlap_exact\": %.17g}\n",
                  precision.c_str(), a->input.end.c_str(), r.dt, r.steps, r.e, r.t_c, r.max_overlap, r.e_separation, e_exact,
                  t_c_exact, overlap_exact);
      return 0;
    }
    std::printf("head-on collision, %s precision, contact end at zero %s, dt = %.6g s (t_c at zero-overlap end / %s)\n", precision.c_str(),
                a->input.end.c_str(), r.dt, a->input.dt_divisor.c_str());
    std::printf("  %-22s %-16s %-16s %s\n", "", "measured", "exact", "relative error");
    std::printf("  %-22s %-16.7g %-16.7g %.2e\n", "restitution e", r.e, e_exact, r.e / e_exact - 1);
    std::printf("  %-22s %-16.7g %-16.7g %.2e\n", "contact time t_c [us]", r.t_c * 1e6, t_c_exact * 1e6, r.t_c / t_c_exact - 1);
    std::printf("  %-22s %-16.7g %-16.7g %.2e\n", "max overlap [m]", r.max_overlap, overlap_exact, r.max_overlap / overlap_exact - 1);
    return 0;
  };
}

}  // namespace veridem::cli
