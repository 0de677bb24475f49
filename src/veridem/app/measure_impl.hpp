// The body of measure_moduli_in<T>; included only by the per-precision
// instantiation files.
#pragma once

#include "veridem/contact/model_parameters.hpp"
#include "veridem/contact/pair_timescales.hpp"
#include "veridem/io/state_reader.hpp"
#include "veridem/moduli/linear_response.hpp"
#include "veridem/app/decimal_option.hpp"
#include "veridem/app/measure.hpp"
#include "veridem/moduli/probe.hpp"
#include "veridem/protocol/compiled_models.hpp"
#include "veridem/lattice/hcp_lattice.hpp"
#include "veridem/lattice/lattice.hpp"
#include "veridem/scene/model_params.hpp"
#include "veridem/scene/probe_settings.hpp"

#include <chrono>
#include <stdexcept>

namespace veridem {

namespace detail {

// The option's text, or the fallback when the option was not given.
inline std::string given_or(const std::string& text, const std::string& fallback) {
  return text.empty() ? fallback : text;
}

inline double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// What a measurement needs, whatever its source.
template <class M, class T> struct ModuliInput {
  System<T> system;
  typename M::template Params<T> params;
  T dt, k_star;
  ProbeSettings<T> probe;
};

template <class M, class T> ModuliReport measure(const ModuliInput<M, T>& in, ModuliRoute route, bool ldlt_only) {
  using std::abs;
  ModuliReport r;
  r.precision = precision_name<T>();
  r.k_star = static_cast<double>(in.k_star);
  r.particles = in.system.particles.size();
  auto set = [&](const Moduli<T>& m) {
    r.B = double(m.B / in.k_star), r.A1 = double(m.A1 / in.k_star), r.A2 = double(m.A2 / in.k_star), r.G = double(m.G / in.k_star);
  };
  auto started = std::chrono::steady_clock::now();
  if (route == ModuliRoute::hessian) {
    r.route = "hessian";
    Simulation<M, T> sim(in.system, in.params, in.dt);
    const LinearResponse<T> lr = linear_response<M>(sim.system(), sim.cells(), sim.params(), ldlt_only);
    r.seconds = seconds_since(started);
    set(moduli_from_responses(lr.d_stress[0], lr.d_stress[1]));
    r.contacts = lr.contacts;
    r.rattlers = lr.rattlers;
    r.unstable_modes = lr.unstable_modes;
    r.residual = double(lr.residual);
    r.solver = solve_route_name(lr.route);
    return r;
  }
  r.route = "probe";
  if (!(in.probe.amplitude != 0) || !(abs(in.probe.amplitude) < T(1) / 10))
    throw std::invalid_argument("--amplitude must be nonzero and below 0.1 in magnitude");
  if (!(in.probe.equilibrium.unbalanced_force > 0)) throw std::invalid_argument("--unbalanced-force must be > 0");
  if (!(in.probe.equilibrium.max_duration > 0)) throw std::invalid_argument("--max-duration must be > 0");
  started = std::chrono::steady_clock::now();
  const ProbeResult<T> p = probe_moduli<M>(in.system, in.params, in.dt, in.probe);
  r.seconds = seconds_since(started);
  r.relaxation = in.probe.equilibrium.method == RelaxationMethod::fire ? "fire" : "damped";
  set(p.moduli);
  r.amplitude = double(in.probe.amplitude);
  r.unbalanced_force = double(in.probe.equilibrium.unbalanced_force);
  r.contacts = p.base_contacts;
  r.relaxed = p.relaxed();
  r.relaxation_steps = {p.base_relaxation.steps, p.modes[0].relaxation.steps, p.modes[1].relaxation.steps};
  for (int k = 0; k < 2; ++k) r.opened[k] = p.modes[k].opened, r.closed[k] = p.modes[k].closed;
  return r;
}

// The settings with the options given on the command line in their place.
template <class T> ProbeSettings<T> with_options(ProbeSettings<T> s, const ModuliRequest& q) {
  if (!q.amplitude.empty()) s.amplitude = decimal_option<T>(q.amplitude, "--amplitude");
  if (!q.unbalanced_force.empty()) s.equilibrium.unbalanced_force = decimal_option<T>(q.unbalanced_force, "--unbalanced-force");
  if (!q.max_duration.empty()) s.equilibrium.max_duration = decimal_option<T>(q.max_duration, "--max-duration");
  if (!q.relaxation.empty()) s.equilibrium.method = relaxation_method(q.relaxation, "--relaxation");
  return s;
}

// An ideal lattice of the paper's spheres and contacts (<r> = 1 mm).
template <class T> ModuliReport measure_lattice(const ModuliRequest& q) {
  using std::abs;
  using Paper = PaperModel;
  LatticeKind kind = LatticeKind::fcc;
  if (q.lattice == "fcc") kind = LatticeKind::fcc;
  else if (q.lattice == "sc") kind = LatticeKind::simple_cubic;
  else if (q.lattice == "bcc") kind = LatticeKind::bcc;
  else if (q.lattice != "hcp") throw std::invalid_argument("--lattice must be fcc, bcc, hcp or sc, not '" + q.lattice + "'");
  const T overlap = decimal_option<T>(q.overlap, "--overlap");
  if (!(overlap > 0) || !(overlap < T(1) / 2)) throw std::invalid_argument("--overlap must lie in (0, 0.5): delta / (2 R)");
  const T radius = T(1) / 1000, k = T(100000000), gamma = T(1), gamma_b = T(1) / 10, density = T(2000);
  const T m = sphere_volume(radius) * density;
  const T shear = decimal_option<T>(given_or(q.prestrain, "0"), "--prestrain");
  if (!(abs(shear) < T(1) / 10)) throw std::invalid_argument("--prestrain must lie in (-0.1, 0.1)");
  System<T> lattice = q.lattice == "hcp" ? hcp_lattice(q.cells, radius, overlap * 2 * radius, density)
                                         : cubic_lattice(kind, q.cells, radius, overlap * 2 * radius, density);
  ModuliInput<Paper, T> in{prestrained_lattice(std::move(lattice), Vec3<T>(-shear, T(0), shear)),
                           make_params<Paper>(k, gamma, gamma_b), contact_duration(reduced_mass(m, m), k, gamma) / 50,
                           k / (2 * radius), with_options(probe_settings<T>(ProbeSpec{}, 0, "the default [probes]"), q)};
  ModuliReport r = measure(in, q.route, q.ldlt_only);
  r.source = q.lattice + " lattice, overlap " + q.overlap + " of the diameter, " + std::to_string(q.cells) +
             (q.lattice == "hcp" ? "^3 orthorhombic cells" : "^3 cubes");
  if (shear != 0) r.source += ", pre-strained by -" + q.prestrain + " (1, 0, -1)";
  return r;
}

// A saved state, with the physics of the scene stored in its file.
template <class T> ModuliReport measure_state(const ModuliRequest& q) {
  const h5::InputFile file = open_run_file(q.state_file);
  const Scene scene = parse_scene(file.read_string("/scene"), q.state_file + ":/scene");
  const T dt = from_decimal<T>(file.read_string_attribute("/", "dt"));
  const T k_star = T(file.read_float64_attribute("/", "k_star"));
  const std::string stage = q.stage.empty() ? stage_names(file).back() : q.stage;
  System<T> system = read_state<T>(file, stage);  // the box at rest
  return with_model(scene.model_index, [&]<class M>() {
    ModuliInput<M, T> in{std::move(system), model_params<M, T>(scene), dt, k_star, with_options(probe_settings<T>(scene), q)};
    ModuliReport r = measure(in, q.route, q.ldlt_only);
    r.source = q.state_file + ", stage " + stage;
    return r;
  });
}

}  // namespace detail

template <class T> ModuliReport measure_moduli_in(const ModuliRequest& request) {
  if (!request.lattice.empty()) return detail::measure_lattice<T>(request);
  if (request.state_file.empty()) throw std::invalid_argument("give a state file or --lattice fcc|bcc|hcp|sc");
  return detail::measure_state<T>(request);
}

}  // namespace veridem
