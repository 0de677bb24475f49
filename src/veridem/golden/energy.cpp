// Golden family "energy": kinetic and elastic energy time series of a
// packing of 128 spheres (w = 3) at rest near equilibrium, set moving with
// small random velocities, undamped and damped, in a fixed and in a
// deforming box.
//
// The values are veridem's velocity-Verlet run in double; a code with the
// same scheme matches them step by step: the tolerance is 10 x the
// round-off this double run carries (its largest deviation from the same
// run in float128 from the same inputs).  Every input is exactly
// representable in binary (dt = 2^-28 s, gamma_b = 0.125 kg/s, rates 10/s,
// dyadic targets), so the float128 run solves exactly the same problem.
#include "veridem/contact/model_parameters.hpp"
#include "veridem/golden/families.hpp"
#include "veridem/golden/prepared_state.hpp"
#include "veridem/golden/scene_text.hpp"
#include "veridem/golden/widen.hpp"
#include "veridem/protocol/compiled_models.hpp"
#include "veridem/protocol/random_stream.hpp"
#include "veridem/protocol/stages.hpp"

#include <cmath>
#include <cstdio>

namespace veridem::golden {
// Named, not anonymous: the families compile as one unity unit (docs/building.md).
namespace energy_family {

const std::string& dt_text = packing_dt_text;  // families.hpp
const std::string sample_text = "20";

enum class Driving { fixed_box, compression, shear };

struct Spec {
  std::string id, comment;
  bool damped;
  Driving kind;
  std::vector<std::string> flags;
};

std::vector<Spec> specs() {
  return {
      {"energy-undamped-fixed-box", "128 spheres, spring only, fixed box, 2000 steps", false, Driving::fixed_box, {"energy", "undamped", "fixed-box", "polydisperse-w3"}},
      {"energy-damped-fixed-box", "128 spheres, spring, dashpot and background damping, fixed box, 2000 steps", true, Driving::fixed_box, {"energy", "dashpot", "background", "fixed-box", "polydisperse-w3"}},
      {"energy-undamped-compression", "128 spheres, spring only, isotropic compression at 10/s", false, Driving::compression, {"energy", "undamped", "deforming-box", "polydisperse-w3"}},
      {"energy-damped-shear", "128 spheres, spring, dashpot and background damping, pure shear at -10/s", true, Driving::shear, {"energy", "dashpot", "background", "deforming-box", "polydisperse-w3"}},
  };
}

// The shared start: compressed to 0.75 and relaxed a little, then given
// velocity components uniform in [-0.01, 0.01] m/s (doubles, so exact in
// every wider precision).
const System<double>& start_state() {
  static const System<double> s = [] {
    System<double> p = prepared_state(
        "seed = 5\n[particles]\ncount = 128\ndensity = 2000\nradius = { distribution = \"uniform\", mean = 1e-3, width_ratio = 3 }\n"
        "[box]\nvolume_fraction = 0.3\n[effects]\nlinear_spring = { k = 1e8 }\nnormal_dashpot = { gamma = 1 }\n"
        "background_dissipation = { gamma_b = 0.1 }\n[time_step]\ntc_divisor = 50\n"
        "[[stages]]\ntype = \"randomise\"\nspeed = 1\nduration = 1e-6\n"
        "[[stages]]\ntype = \"compress\"\nvolume_fraction = 0.75\nstrain_rate = 2000\n"
        "[[stages]]\ntype = \"relax\"\nunbalanced_force = 1e-2\nmax_duration = 2e-4\n",
        "golden energy start");
    RandomStream random(17);
    for (auto& v : p.particles.velocity)
      for (int c = 0; c < 3; ++c) v[c] = (2 * random.uniform() - 1) / 100;
    return p;
  }();
  return s;
}

Number number(const std::string& text) { return {text, std::stod(text), {}}; }

// The stage of a spec; the compression target is a dyadic fraction just
// above the start's volume fraction (exact in every precision).
Stage stage_of(const Spec& spec, const System<double>& s) {
  if (spec.kind == Driving::fixed_box) {
    return {RunStage{number("7.450580596923828125e-6")}, "run", {}};  // 2000 steps of 2^-28 s
  } else if (spec.kind == Driving::compression) {
    double solid = 0;
    for (double r : s.particles.radius) solid += sphere_volume(r);
    const double target = std::ceil(solid / s.box.volume() * (1 + 2e-4) * 1048576) / 1048576;
    char text[40];
    std::snprintf(text, sizeof text, "%.20f", target);  // k / 2^20 has exactly 20 decimals
    return {CompressStage{number(text), number("10")}, "compress", {}};
  }
  return {ShearStage{number("-10"), number("0.0001220703125"), std::nullopt}, "shear", {}};  // 2^-13
}

struct Series {
  std::vector<bin50> kinetic, elastic;
};

template <class M, class T> Series run(const Spec& spec, const System<double>& start) {
  const T k = T(100000000), gamma = spec.damped ? T(1) : T(0), gamma_b = spec.damped ? T(1) / 8 : T(0);
  Simulation<M, T> sim(widen<T>(start), make_params<M>(k, gamma, gamma_b), from_decimal<T>(dt_text));
  Progress quiet(false);
  const ProbeSettings<T> unused{T(0), {T(0), T(0)}};
  StageRunner<T> runner(sim, std::stoul(sample_text), unused, quiet);
  const StageRecord<T> r = runner.run(stage_of(spec, start), 1);
  Series s;
  for (const auto& x : r.series) s.kinetic.push_back(bin50(x.kinetic_energy)), s.elastic.push_back(bin50(x.elastic_energy));
  return s;
}

template <class M> Case make_case(const Spec& spec) {
  const System<double>& start = start_state();
  const Series d = run<M, double>(spec, start), q = run<M, float128>(spec, start);
  Case c;
  c.id = spec.id, c.kind = "energy", c.comment = spec.comment, c.flags = spec.flags;
  c.state = start;
  c.parameters = {{"k", 1e8, "1e8", "kg/s^2"},
                  {"gamma", spec.damped ? 1.0 : 0.0, spec.damped ? "1" : "0", "kg/s"},
                  {"gamma_b", spec.damped ? 0.125 : 0.0, spec.damped ? "0.125" : "0", "kg/s"},
                  {"dt", std::stod(dt_text), dt_text, "s"},
                  {"sample_every", std::stod(sample_text), sample_text, "1"}};
  c.text_parameters = {{"contact_end", "overlap"}};
  const Stage st = stage_of(spec, start);
  std::string stage = "[[stages]]\ntype = \"" + st.label + "\"\n";
  // keys in alphabetical order, as the files have always had them
  if (const auto* run = st.as<RunStage>()) stage += "duration = " + run->duration.decimal + "\n";
  if (const auto* c = st.as<CompressStage>())
    stage += "strain_rate = " + c->strain_rate.decimal + "\nvolume_fraction = " + c->volume_fraction.decimal + "\n";
  if (const auto* sh = st.as<ShearStage>())
    stage += "deviatoric_strain = " + sh->deviatoric_strain.decimal + "\nstrain_rate = " + sh->strain_rate.decimal + "\n";
  c.scene = "# golden case " + c.id + ": " + c.comment + "\nprecision = \"double\"\n\n" + toml_start("energy", c.id) + "\n[effects]\n" +
            "linear_spring = { k = 1e8 }\n" + (spec.damped ? "normal_dashpot = { gamma = 1 }\nbackground_dissipation = { gamma_b = 0.125 }\n" : "") +
            "\n[time_step]\nseconds = " + dt_text + "\n\n" + stage + "\n[output]\nsample_every = " + sample_text + "\n";
  for (const auto& [name, golden, wide] : {std::tuple{"kinetic_energy", &d.kinetic, &q.kinetic}, std::tuple{"elastic_energy", &d.elastic, &q.elastic}}) {
    double scale = 0;
    for (const bin50& v : *golden) scale = std::max(scale, double(v));
    Expected e = expected(name, {golden->size()}, *golden, "J",
                          "veridem, velocity Verlet (kick-drift-kick), forces from the half-step velocity, in double; sampled "
                          "before the first step and every sample_every steps", std::max(10 * largest_difference(*golden, *wide), 4 * eps<double>() * scale), 0,
                          "10 x the round-off of this double run (its largest deviation from the same run in float128 from the same inputs), at least 4 ulp of the largest value");
    e.scheme = "velocity-verlet-halfstep";
    e.convention = "row s is the state after s * sample_every steps (the last row: the stage's last step); peculiar velocities";
    c.expected.push_back(e);
  }
  return c;
}

}  // namespace energy_family

std::vector<std::string> energy_ids() {
  std::vector<std::string> ids;
  for (const energy_family::Spec& s : energy_family::specs()) ids.push_back(s.id);
  return ids;
}

std::vector<Case> energy_cases(const Selection& selection) {
  std::vector<Case> cases;
  for (const energy_family::Spec& s : energy_family::specs()) {
    if (!selection.wants(s.id)) continue;
    cases.push_back(s.damped ? energy_family::make_case<PaperModel>(s) : energy_family::make_case<SpringModel>(s));
  }
  return cases;
}

}  // namespace veridem::golden
