// Golden family "protocol": a reduced run of the paper's protocol — 128
// spheres (w = 3) prepared isotropically (randomise, compress to 0.64,
// relax, compress to 0.82, decompress to v_i = 0.751, relax), then pure
// shear with probes along the path.
//
// A packing's trajectory is chaotic: two codes that round differently drift
// apart exponentially, and after a while agree only in distribution.  So:
//   protocol-shear-short-horizon   the first 2^-8 of deviatoric strain
//       (about 1500 steps) from a stored state, step by step, for codes with
//       veridem's scheme; tolerance 10 x the round-off of the double run
//       (its deviation from the same run in float128), as in energy.cpp.
//   protocol-shear-statistics      the same start sheared to eps_dev = 0.1
//       with probes every 0.025, as means over replicas whose start
//       velocities differ by 1e-9 of the rms speed: past the short horizon
//       the replicas decorrelate like two codes would, and their spread is
//       the spread of the chaos from this start.  A candidate runs the case
//       once.  Tolerance: one run against the mean of K replicas differs by
//       at most z s sqrt(1 + 1/K), z = 4 (a normal tail of 6e-5 per value),
//       s the largest replica standard deviation along the path; the moduli
//       add the largest difference of the probe and Hessian routes' means,
//       so that either route passes.  Sharing the start removes the
//       sample-to-sample spread of the preparation, which is far larger.
#include "veridem/contact/model_parameters.hpp"
#include "veridem/golden/families.hpp"
#include "veridem/golden/prepared_state.hpp"
#include "veridem/golden/scene_text.hpp"
#include "veridem/golden/widen.hpp"
#include "veridem/protocol/compiled_models.hpp"
#include "veridem/protocol/random_stream.hpp"

#include <cmath>
#include <cstdio>
#include <functional>

namespace veridem::golden {
// Named, not anonymous: the families compile as one unity unit (docs/building.md).
namespace protocol_family {

const std::string short_id = "protocol-shear-short-horizon", statistics_id = "protocol-shear-statistics";
const std::string& dt_text = packing_dt_text;  // families.hpp
constexpr std::size_t replicas = 6;
constexpr double z_score = 4;

const std::string model_text =
    "[effects]\nlinear_spring = { k = 1e8 }\nnormal_dashpot = { gamma = 1 }\nbackground_dissipation = { gamma_b = 0.1 }\n"
    "contact_end = \"overlap\"\n\n[time_step]\nseconds = " + dt_text + "\n";

// The preparation, as in scenes/default.toml at 128 spheres.
std::string preparation(int seed) {
  return "seed = " + std::to_string(seed) +
         "\nprecision = \"double\"\n\n[particles]\ncount = 128\ndensity = 2000\n"
         "radius = { distribution = \"uniform\", mean = 1e-3, width_ratio = 3 }\n\n[box]\nvolume_fraction = 0.3\n\n" + model_text +
         "\n[[stages]]\ntype = \"randomise\"\nspeed = 1\nduration = 2e-5\n"
         "\n[[stages]]\ntype = \"compress\"\nvolume_fraction = 0.60\nstrain_rate = 2000\n"
         "\n[[stages]]\ntype = \"compress\"\nvolume_fraction = 0.64\nstrain_rate = 400\n"
         "\n[[stages]]\ntype = \"relax\"\nmax_duration = 2e-5\n"
         "\n[[stages]]\ntype = \"compress\"\nvolume_fraction = 0.82\nstrain_rate = 400\n"
         "\n[[stages]]\ntype = \"compress\"\nvolume_fraction = 0.751\nstrain_rate = 400\n"
         "\n[[stages]]\ntype = \"relax\"\nunbalanced_force = 1e-3\nmax_duration = 5e-4\n";
}

Parameter parameter(const std::string& name, const std::string& text, const std::string& units) {
  return {name, std::stod(text), text, units};
}

std::vector<Parameter> model_parameters() {
  return {parameter("k", "1e8", "kg/s^2"), parameter("gamma", "1", "kg/s"), parameter("gamma_b", "0.1", "kg/s"),
          parameter("density", "2000", "kg/m^3"), parameter("dt", dt_text, "s")};
}

// The observables of the short horizon, by name, from a snapshot.
template <class T> using Reading = std::function<T(const Snapshot<T>&)>;
template <class T> std::vector<std::pair<std::string, Reading<T>>> readings() {
  return {{"pressure", [](const Snapshot<T>& s) { return s.pressure; }},
          {"stress_dev", [](const Snapshot<T>& s) { return s.stress_dev; }},
          {"fabric_v", [](const Snapshot<T>& s) { return s.fabric_v; }},
          {"fabric_dev", [](const Snapshot<T>& s) { return s.fabric_dev; }},
          {"coordination_nonrattler", [](const Snapshot<T>& s) { return s.coordination_nonrattler; }}};
}
const std::vector<std::string> units{"Pa", "Pa", "1", "1", "1"};

const std::string short_stage = "[[stages]]\ntype = \"shear\"\nstrain_rate = -400\ndeviatoric_strain = 0.00390625\n";  // 2^-8
constexpr std::size_t short_sample_every = 20;

Stage short_shear() {
  return {ShearStage{{"-400", -400, {}}, {"0.00390625", 0.00390625, {}}, std::nullopt}, "shear", {}};
}

template <class M, class T> std::vector<std::vector<bin50>> short_run(const System<double>& start) {
  Simulation<M, T> sim(widen<T>(start), make_params<M>(T(100000000), T(1), T(1) / 10), from_decimal<T>(dt_text));
  Progress quiet(false);
  const ProbeSettings<T> unused{T(0), {T(0), T(0)}};
  StageRunner<T> runner(sim, short_sample_every, unused, quiet);
  const StageRecord<T> r = runner.run(short_shear(), 1);
  std::vector<std::vector<bin50>> out;
  for (const auto& [name, read] : readings<T>()) {
    out.emplace_back();
    for (const Snapshot<T>& s : r.series) out.back().push_back(bin50(read(s)));
  }
  return out;
}

// The start of both cases: the preparation's final state (seed 101).
const System<double>& shared_start() {
  static const System<double> s = prepared_state(preparation(101), "golden protocol preparation");
  return s;
}

template <class M> Case short_horizon_case() {
  const System<double>& start = shared_start();
  const auto d = short_run<M, double>(start), q = short_run<M, float128>(start);
  Case c;
  c.id = short_id, c.kind = "protocol";
  c.comment = "pure shear at -400/s of 128 spheres prepared at v_i = 0.751 (seed 101), the first 2^-8 of eps_dev, sampled every 20 steps";
  c.flags = {"protocol", "short-horizon", "deforming-box", "dashpot", "background", "polydisperse-w3", "rattlers"};
  c.state = start;
  c.parameters = model_parameters();
  c.parameters.push_back(parameter("sample_every", std::to_string(short_sample_every), "1"));
  c.text_parameters = {{"contact_end", "overlap"}};
  c.scene = "# golden case " + c.id + ": " + c.comment + "\nprecision = \"double\"\n\n" + toml_start("protocol", c.id) + "\n" + model_text +
            "\n" + short_stage + "\n[output]\nsample_every = " + std::to_string(short_sample_every) + "\n";
  const auto names = readings<double>();
  for (std::size_t k = 0; k < names.size(); ++k) {
    double scale = 0;
    for (const bin50& v : d[k]) scale = std::max(scale, double(abs(v)));
    Expected e = expected(names[k].first, {d[k].size()}, d[k], units[k],
                          "veridem, velocity Verlet (kick-drift-kick), forces from the half-step velocity, in double",
                          std::max(10 * largest_difference(d[k], q[k]), 4 * eps<double>() * scale), 0,
                          "10 x the round-off of this double run (its largest deviation from the same run in float128 from the "
                          "same inputs), at least 4 ulp of the largest value");
    e.scheme = "velocity-verlet-halfstep";
    e.convention = "row s is the state after s * sample_every steps (the last row: the stage's last step); eq. (1) magnitudes";
    c.expected.push_back(e);
  }
  return c;
}

const std::string statistics_probes = "[probes]\namplitude = 1e-5\nunbalanced_force = 1e-6\nmax_duration = 0.01\nrelaxation = \"fire\"\n";
const std::string statistics_stage =
    "[[stages]]\ntype = \"shear\"\nstrain_rate = -400\ndeviatoric_strain = 0.1\nprobe_every = 0.025\n";

Stage statistics_shear() {
  return {ShearStage{{"-400", -400, {}}, {"0.1", 0.1, {}}, Number{"0.025", 0.025, {}}}, "shear", {}};
}

const std::vector<std::string> statistic_names{"strain_dev", "pressure", "stress_dev", "fabric_v", "fabric_dev", "coordination_nonrattler",
                                               "B", "A1", "A2", "G", "B_hessian", "A1_hessian", "A2_hessian", "G_hessian"};

// One replica: the start with every velocity component moved by up to
// 1e-9 of the rms speed (replica 0: unmoved), sheared with probes; its values
// at each probe [quantity][probe].
template <class M> std::vector<std::vector<double>> replica(const System<double>& start, std::size_t k) {
  System<double> s = start;
  if (k > 0) {
    double v2 = 0;
    for (const auto& v : s.particles.velocity) v2 += v.squaredNorm() / double(s.particles.size());
    RandomStream random(1000 + k);
    for (auto& v : s.particles.velocity)
      for (int c = 0; c < 3; ++c) v[c] += (2 * random.uniform() - 1) * 1e-9 * std::sqrt(v2);
  }
  Simulation<M, double> sim(s, make_params<M>(1e8, 1.0, 0.1), std::stod(dt_text));
  Progress quiet(false);
  StageRunner<double> runner(sim, 1000, ProbeSettings<double>{1e-5, {1e-6, 0.01, RelaxationMethod::fire}}, quiet);
  const StageRecord<double> r = runner.run(statistics_shear(), 1);
  std::vector<std::vector<double>> at(statistic_names.size());
  for (const ProbeRecord<double>& p : r.probes) {
    const Snapshot<double>& b = p.base;
    const Moduli<double>& m = p.result.moduli;
    const double values[] = {p.strain_dev, b.pressure, b.stress_dev, b.fabric_v, b.fabric_dev, b.coordination_nonrattler,
                             m.B, m.A1, m.A2, m.G, p.hessian.B, p.hessian.A1, p.hessian.A2, p.hessian.G};
    for (std::size_t q = 0; q < statistic_names.size(); ++q) at[q].push_back(values[q]);
  }
  return at;
}

template <class M> Case statistics_case() {
  const System<double>& start = shared_start();
  std::vector<std::vector<std::vector<double>>> runs;
  for (std::size_t k = 0; k < replicas; ++k) runs.push_back(replica<M>(start, k));
  const std::size_t n_probes = runs[0][0].size(), K = runs.size();
  std::vector<std::vector<double>> mean(statistic_names.size(), std::vector<double>(n_probes, 0)), spread = mean;
  for (std::size_t q = 0; q < statistic_names.size(); ++q)
    for (std::size_t i = 0; i < n_probes; ++i) {
      for (const auto& run : runs) mean[q][i] += run[q][i] / double(K);
      for (const auto& run : runs) spread[q][i] += std::pow(run[q][i] - mean[q][i], 2) / double(K - 1);
      spread[q][i] = std::sqrt(spread[q][i]);
    }
  Case c;
  c.id = statistics_id, c.kind = "protocol";
  c.comment = "pure shear at -400/s of the short horizon's start to eps_dev = 0.1, probes every 0.025 (e = 1e-5, tau = 1e-6); "
              "means over " + std::to_string(K) + " replicas whose start velocities differ by 1e-9 of the rms speed";
  c.flags = {"protocol", "statistic", "moduli", "deforming-box", "dashpot", "background", "polydisperse-w3", "rattlers"};
  c.state = start;
  c.parameters = model_parameters();
  c.parameters.push_back(parameter("replicas", std::to_string(K), "1"));
  c.parameters.push_back(parameter("amplitude", "1e-5", "1"));
  c.parameters.push_back(parameter("unbalanced_force", "1e-6", "1"));
  c.text_parameters = {{"contact_end", "overlap"}};
  c.scene = "# golden case " + c.id + ": " + c.comment + "\nprecision = \"double\"\n\n" + toml_start("protocol", c.id) + "\n" +
            model_text + "\n" + statistics_probes + "\n" + statistics_stage + "\n[output]\nsample_every = 1000\n";
  const std::string oracle = "veridem's shear in double (velocity Verlet; probe route of moduli/probe.hpp), the mean over " +
                             std::to_string(K) + " replicas of the stored start";
  const std::string convention = "element i: the probe at eps_dev = i * 0.025, the observables of its relaxed base state; eq. (1) "
                                 "magnitudes; moduli by eq. (3), compression-positive probes (docs/model.md, \"Moduli\")";
  const std::vector<std::string> statistic_units{"1", "Pa", "Pa", "1", "1", "1", "Pa", "Pa", "Pa", "Pa"};
  for (std::size_t q = 0; q < 10; ++q) {
    double worst_spread = 0, route = 0;
    for (std::size_t i = 0; i < n_probes; ++i) {
      worst_spread = std::max(worst_spread, spread[q][i]);
      if (q >= 6) route = std::max(route, std::abs(mean[q][i] - mean[q + 4][i]));
    }
    const double sampling = z_score * worst_spread * std::sqrt(1 + 1.0 / double(K));
    char reason[400];
    std::snprintf(reason, sizeof reason,
                  "one run against the mean of %zu replicas: 4 s sqrt(1 + 1/%zu) = %.3g, s = %.3g the largest replica standard "
                  "deviation along the path%s",
                  K, K, sampling, worst_spread, q >= 6 ? ", plus the largest probe/Hessian route difference of the means" : "");
    Expected e = expected(statistic_names[q], {n_probes}, exact_values(mean[q]), statistic_units[q], oracle, sampling + route, 0, reason);
    e.horizon = "statistic";
    e.convention = convention;
    if (q == 0) {  // where the probes are: deterministic, the schedule's rounding only
      const double step = std::sqrt(3.0) * 400 * std::stod(dt_text);  // eps_dev per step of the pure shear, eq. (1)
      e.horizon = "stepwise", e.tolerance_abs = step;
      e.tolerance_reason = "a probe is taken at the step nearest to i * 0.025 (within half a step of sqrt3 * 400/s * dt = 2.6e-6); "
                           "one whole step admits a code that rounds the other way";
    }
    c.expected.push_back(e);
  }
  return c;
}

}  // namespace protocol_family

std::vector<std::string> protocol_ids() { return {protocol_family::short_id, protocol_family::statistics_id}; }

std::vector<Case> protocol_cases(const Selection& selection) {
  std::vector<Case> cases;
  if (selection.wants(protocol_family::short_id))
    cases.push_back(protocol_family::short_horizon_case<PaperModel>());
  if (selection.wants(protocol_family::statistics_id))
    cases.push_back(protocol_family::statistics_case<PaperModel>());
  return cases;
}

}  // namespace veridem::golden
