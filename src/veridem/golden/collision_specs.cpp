#include "veridem/golden/collision_specs.hpp"

#include "veridem/contact/pair_timescales.hpp"
#include "veridem/golden/scene_text.hpp"

#include <cmath>
#include <cstdio>

namespace veridem::golden::collision {

std::string millimetres(const std::string& r) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", std::stod(r) * 1000);
  return text;
}

std::string id_of(const Spec& s) {
  return "collision-" + millimetres(s.r1) + "+" + millimetres(s.r2) + "mm-gamma" + s.gamma + "-gammab" + s.gamma_b + "-" +
         s.end + "-dt" + std::to_string(s.divisor) + (s.oblique ? "-oblique" : "");
}

namespace {
// The damping of a pair that has the damping ratio zeta = eta/omega0, to
// three significant digits (a short decimal that every code reads exactly).
std::string damping_for_ratio(const std::string& r1, const std::string& r2, double zeta) {
  const double rho = std::stod(density_text), k = std::stod(k_text);
  const double m1 = sphere_volume(std::stod(r1)) * rho, m2 = sphere_volume(std::stod(r2)) * rho;
  char text[32];
  std::snprintf(text, sizeof text, "%.3g", 2 * zeta * std::sqrt(k * reduced_mass(m1, m2)));
  return text;
}
}  // namespace

std::vector<Spec> specs() {
  std::vector<Spec> all;
  const std::vector<std::pair<std::string, std::string>> pairs{{"0.5e-3", "0.5e-3"}, {"0.5e-3", "1.5e-3"}, {"1e-3", "1e-3"}};
  for (int divisor : {50, 200})
    for (const auto& [r1, r2] : pairs) {
      const std::string strong = damping_for_ratio(r1, r2, 0.85), over = damping_for_ratio(r1, r2, 1.5);
      all.push_back({r1, r2, "0", "0", "overlap", divisor, false});
      for (const std::string end : {"overlap", "force"}) {
        all.push_back({r1, r2, "1", "0", end, divisor, false});
        all.push_back({r1, r2, "1", "0.1", end, divisor, false});
        all.push_back({r1, r2, strong, "0", end, divisor, false});
      }
      all.push_back({r1, r2, over, "0", "force", divisor, false});
    }
  all.push_back({"0.5e-3", "0.5e-3", "1", "0.1", "overlap", 50, true});
  all.push_back({"0.5e-3", "1.5e-3", "1", "0.1", "force", 50, true});
  return all;
}

// The starting state: the spheres a surface gap of 3/10 of the undamped
// contact time (the half period of a linear spring) plus a third of a step of
// approach apart, so that contact starts
// inside a step whatever dt divides (an onset on a step would make the step
// of first contact a matter of round-off); centred in a periodic cube of
// edge 4 (r1 + r2), zero total momentum.
System<double> initial_state(const Spec& s, double undamped_t_c, double dt) {
  const double r1 = std::stod(s.r1), r2 = std::stod(s.r2), rho = std::stod(density_text), v0 = std::stod(v0_text);
  System<double> sys;
  const double edge = 4 * (r1 + r2), middle = edge / 2;
  sys.box.reference_edges = Vec3<double>(edge, edge, edge);
  const Vec3<double> n = s.oblique ? Vec3<double>(1.0 / 3, 2.0 / 3, 2.0 / 3) : Vec3<double>(1, 0, 0);
  const double distance = r1 + r2 + v0 * (undamped_t_c * 3 / 10 + dt / 3);
  const double m1 = sphere_volume(r1) * rho, m2 = sphere_volume(r2) * rho;
  const Vec3<double> centre(middle, middle, middle);
  sys.particles.position = {centre - (distance / 2) * n, centre + (distance / 2) * n};
  sys.particles.velocity = {(v0 * m2 / (m1 + m2)) * n, (-v0 * m1 / (m1 + m2)) * n};
  sys.particles.radius = {r1, r2};
  sys.particles.mass = {m1, m2};
  return sys;
}


Measured measure(const std::vector<std::array<Vec3<double>, 4>>& t, const System<double>& s, double dt, double k, double gamma, bool force_end) {
  const double contact = s.particles.radius[0] + s.particles.radius[1];
  struct Sample {
    double time, overlap, rate, force;
  };
  std::vector<Sample> samples;
  for (std::size_t i = 0; i < t.size(); ++i) {
    const Vec3<double> l = minimum_image(t[i][0], t[i][1], s.box.edges());
    const double rate = (t[i][2] - t[i][3]).dot(l / l.norm());
    const double overlap = contact - l.norm();
    samples.push_back({double(i) * dt, overlap, rate, k * overlap + gamma * rate});
  }
  auto crossing = [](const Sample& a, const Sample& b, double Sample::*of) {
    const double w = (a.*of) / ((a.*of) - (b.*of));
    return std::pair{a.time + w * (b.time - a.time), a.rate + w * (b.rate - a.rate)};
  };
  Measured m{0, 0, 0};
  std::size_t i = 1;
  while (i < samples.size() && !(samples[i - 1].overlap <= 0 && samples[i].overlap > 0)) ++i;
  const auto [t_start, u_start] = crossing(samples[i - 1], samples[i], &Sample::overlap);
  for (; i < samples.size(); ++i) {
    m.max_overlap = std::max(m.max_overlap, samples[i].overlap);
    if (force_end ? samples[i].force <= 0 : samples[i].overlap <= 0) break;
  }
  if (i == samples.size()) throw std::runtime_error("golden collisions: the contact did not end in the trajectory");
  const auto [t_end, u_end] = crossing(samples[i - 1], samples[i], force_end ? &Sample::force : &Sample::overlap);
  m.t_c = t_end - t_start;
  m.e = -u_end / u_start;
  return m;
}


LineOfCentres line_of_centres(const System<double>& s) {
  using R = reference::Real;
  using std::sqrt;
  const auto& p = s.particles;
  R d2 = 0, u1 = 0, u2 = 0;
  for (int c = 0; c < 3; ++c) d2 += (R(p.position[1][c]) - R(p.position[0][c])) * (R(p.position[1][c]) - R(p.position[0][c]));
  const R distance = sqrt(d2);
  for (int c = 0; c < 3; ++c) {
    const R n = (R(p.position[1][c]) - R(p.position[0][c])) / distance;
    u1 += R(p.velocity[0][c]) * n;
    u2 += R(p.velocity[1][c]) * n;
  }
  return {distance, u1, u2};
}

reference::CollisionSetup exact_setup(const System<double>& s, double k, double gamma, double gamma_b, bool force_end) {
  const auto& p = s.particles;
  const auto [distance, u1, u2] = line_of_centres(s);
  reference::CollisionSetup x;
  x.r1 = p.radius[0], x.r2 = p.radius[1], x.m1 = p.mass[0], x.m2 = p.mass[1];
  x.k = k, x.gamma = gamma, x.gamma_b = gamma_b;
  x.gap = distance - x.r1 - x.r2, x.v1 = u1, x.v2 = u2;
  x.end = force_end ? reference::ContactEnd::force : reference::ContactEnd::overlap;
  return x;
}

reference::CollisionResult exact(const System<double>& s, double k, double gamma, double gamma_b, bool force_end) {
  return reference::collide(exact_setup(s, k, gamma, gamma_b, force_end));
}


LinearCase linear_case(const Spec& spec) {
  LinearCase l;
  l.force_end = spec.end == "force";
  l.k = std::stod(k_text), l.gamma = std::stod(spec.gamma), l.gamma_b = std::stod(spec.gamma_b);
  l.rho = std::stod(density_text);
  l.m1 = sphere_volume(std::stod(spec.r1)) * l.rho, l.m2 = sphere_volume(std::stod(spec.r2)) * l.rho;
  l.m_red = reduced_mass(l.m1, l.m2), l.m_light = std::min(l.m1, l.m2);
  l.half_period = pi<double>() / std::sqrt(l.k / l.m_red);
  double t_c = contact_duration(l.m_red, l.k, l.gamma);
  if (std::isnan(t_c)) t_c = l.half_period;  // over-damped: no oscillation; the undamped half period sets dt
  l.dt = t_c / spec.divisor;
  l.start = initial_state(spec, l.half_period, l.dt);
  return l;
}

ModelChoice linear_model(const Spec& spec) {
  std::vector<std::string> effects{std::string(LinearSpring::name)};
  if (spec.gamma != "0") effects.emplace_back(NormalDashpot::name);
  if (spec.gamma_b != "0") effects.emplace_back(BackgroundDissipation::name);
  const ModelChoice choice = select_model(effects, spec.end);
  if (!choice.error.empty()) throw std::logic_error("golden collisions: " + choice.error);
  return choice;
}

void describe_linear_case(Case& c, const Spec& spec, const LinearCase& l, std::size_t steps, const std::string& comment_suffix,
                          const std::string& trajectory_flag, const std::vector<std::string>& extra_flags,
                          const std::string& scene_extra) {
  c.kind = "collision";
  c.comment = "head-on collision of spheres of radius " + millimetres(spec.r1) + " and " + millimetres(spec.r2) +
              " mm at 1 m/s, gamma = " + spec.gamma + ", gamma_b = " + spec.gamma_b + " kg/s, contact end " + spec.end +
              ", dt = t_c/" + std::to_string(spec.divisor) + (spec.oblique ? ", line of centres (1, 2, 2)/3" : "") +
              comment_suffix;
  c.flags = {"collision", spec.r1 == spec.r2 ? "equal-masses" : "unequal-masses", spec.end + "-end",
             spec.divisor == 50 ? "coarse-dt" : "fine-dt", trajectory_flag};
  if (spec.oblique) c.flags.push_back("oblique");
  if (l.gamma == 0 && l.gamma_b == 0) c.flags.push_back("undamped");
  if (l.gamma > 0) c.flags.push_back("dashpot");
  if (l.gamma_b > 0) c.flags.push_back("background");
  const double zeta = l.gamma / (2 * l.m_red) / std::sqrt(l.k / l.m_red);
  if (zeta > 1) c.flags.push_back("overdamped");
  else if (zeta > 0.5) c.flags.push_back("strong-damping");
  for (const std::string& f : extra_flags) c.flags.push_back(f);
  c.state = l.start;
  c.parameters = {{"k", l.k, k_text, "kg/s^2"},      {"gamma", l.gamma, spec.gamma, "kg/s"},
                  {"gamma_b", l.gamma_b, spec.gamma_b, "kg/s"}, {"density", l.rho, density_text, "kg/m^3"},
                  {"approach_speed", std::stod(v0_text), v0_text, "m/s"}, {"dt", l.dt, to_decimal(l.dt), "s"},
                  {"steps", double(steps), std::to_string(steps), "1"}};
  c.text_parameters = {{"contact_end", spec.end}};
  c.scene = "# golden case " + c.id + ": " + c.comment + "\nprecision = \"double\"\n\n" + toml_particles(l.start, density_text) + "\n" +
            toml_model(k_text, spec.gamma, spec.gamma_b, spec.end, l.dt) + "\n" + scene_extra + "[[stages]]\ntype = \"run\"\nduration = " +
            to_decimal((double(steps) - 0.5) * l.dt) + "\n\n[output]\nsample_every = 1\n";
}

}  // namespace veridem::golden::collision
