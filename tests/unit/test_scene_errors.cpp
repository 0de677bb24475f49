// Bad scenes are refused with a message naming the key and its line.
#include "veridem/scene/scene.hpp"

#include <gtest/gtest.h>

#include <cctype>
#include <fstream>
#include <map>
#include <regex>
#include <string>

namespace veridem {
namespace test_scene_errors {

const std::string good = R"(seed = 3
precision = "double"
[particles]
count = 20
density = 2000
radius = { distribution = "uniform", mean = 1e-3, width_ratio = 3 }
[box]
volume_fraction = 0.1
[effects]
linear_spring = { k = 1e8 }
normal_dashpot = { gamma = 1 }
[time_step]
tc_divisor = 50
[[stages]]
type = "randomise"
speed = 1
duration = 1e-6
)";

// Two listed spheres of radii 0.5 mm and 5 mm with a given dt [s].
std::string listed_pair_with_dt(const std::string& seconds) {
  return R"(seed = 3
[particles]
density = 2000
[[particles.list]]
position = [0, 0, 0]
radius = 0.5e-3
[[particles.list]]
position = [0.01, 0, 0]
radius = 5e-3
[box]
edges = [0.03, 0.03, 0.03]
[time_step]
seconds = )" + seconds + R"(
[effects]
linear_spring = { k = 1e8 }
[[stages]]
type = "run"
duration = 1e-5
)";
}

std::string replaced(const std::string& from, const std::string& to) {
  std::string s = good;
  const auto at = s.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return s.replace(at, from.size(), to);
}

struct BadScene {
  const char* what;
  std::string text;
  std::string message;  // expected in the error, including "file:line:"
};

class SceneErrors : public ::testing::TestWithParam<BadScene> {};

TEST_P(SceneErrors, NameTheKeyAndLine) {
  const BadScene& bad = GetParam();
  try {
    parse_scene(bad.text, "s.toml");
    FAIL() << "accepted: " << bad.what;
  } catch (const SceneError& e) {
    EXPECT_NE(std::string(e.what()).find(bad.message), std::string::npos) << e.what();
  }
}

INSTANTIATE_TEST_SUITE_P(
    All, SceneErrors,
    ::testing::Values(
        BadScene{"typo in a key", replaced("density = 2000", "densty = 2000"), "s.toml:5:10: unknown key 'densty' in [particles]; did you mean 'density'?"},
        BadScene{"negative radius", replaced("mean = 1e-3", "mean = -1e-3"), "s.toml:6:45: 'mean' = -1e-3 is not physical: must be > 0"},
        BadScene{"zero density", replaced("density = 2000", "density = 0"), "s.toml:5:11: 'density' = 0 is not physical"},
        BadScene{"w below 1", replaced("width_ratio = 3", "width_ratio = 0.5"), "'width_ratio' = 0.5 is not physical: w = r_max / r_min must be >= 1"},
        BadScene{"negative stiffness", replaced("k = 1e8", "k = -1e8"), "s.toml:10:"},
        BadScene{"negative damping", replaced("gamma = 1", "gamma = -1"), "s.toml:11:"},
        BadScene{"volume fraction 1", replaced("volume_fraction = 0.1", "volume_fraction = 1.0"), "s.toml:8:19: 'volume_fraction' = 1.0 is not physical: a volume fraction must lie in (0, 1)"},
        BadScene{"unstable time step", replaced("tc_divisor = 50", "tc_divisor = 1"), "s.toml:13:14: the time step"},
        BadScene{"unknown precision", replaced("\"double\"", "\"duoble\""), "s.toml:2:13: unknown precision 'duoble' (float, double, long_double, float128, bin50); did you mean 'double'?"},
        BadScene{"unknown effect", replaced("normal_dashpot = {", "normal_dashpod = {"), "s.toml:11:18: unknown effect 'normal_dashpod'; did you mean 'normal_dashpot'?"},
        BadScene{"unknown relaxation", good + "[probes]\nrelaxation = \"fir\"\n", "s.toml:19:14: unknown 'relaxation' 'fir' in [probes] (damped, fire); did you mean 'fire'?"},
        BadScene{"unknown scheme", good + "[integrator]\nscheme = \"rk4_event\"\n", "s.toml:19:10: unknown 'scheme' 'rk4_event' in [integrator] (velocity_verlet, rk4_events); did you mean 'rk4_events'?"},
        BadScene{"scheme not a string", good + "[integrator]\nscheme = 4\n", "s.toml:19:10: 'scheme' must be a string"},
        BadScene{"unknown integrator key", good + "[integrator]\norder = 4\n", "unknown key 'order' in [integrator]"},
        BadScene{"negative sort interval", good + "[pair_search]\nsort_every = -1\n", "s.toml:19:14: 'sort_every' must be a non-negative integer (steps between spatial sorts; 0: never)"},
        BadScene{"fractional sort interval", good + "[pair_search]\nsort_every = 1.5\n", "s.toml:19:14: 'sort_every' must be a non-negative integer"},
        BadScene{"sorting with the event scheme", good + "[integrator]\nscheme = \"rk4_events\"\n[pair_search]\nsort_every = 10\n", "s.toml:21:14: 'sort_every' in [pair_search] needs [integrator] scheme = \"velocity_verlet\""},
        BadScene{"unknown pair_search key", good + "[pair_search]\nevery = 4\n", "unknown key 'every' in [pair_search]"},
        BadScene{"unknown parameter", replaced("gamma = 1", "gama = 1"), "unknown key 'gama' in [effects.normal_dashpot]; did you mean 'gamma'?"},
        BadScene{"dashpot without spring", replaced("linear_spring = { k = 1e8 }", ""), "needs exactly one spring ('linear_spring', 'hertz_spring')"},
        BadScene{"two springs", replaced("linear_spring = { k = 1e8 }", "linear_spring = { k = 1e8 }\nhertz_spring = { effective_modulus = 1e9 }"), "needs exactly one spring"},
        BadScene{"negative Hertz modulus", replaced("linear_spring = { k = 1e8 }", "hertz_spring = { effective_modulus = -1 }"), "'effective_modulus' = -1 is not physical: must be > 0"},
        BadScene{"Hertz with tc_divisor", replaced("linear_spring = { k = 1e8 }", "hertz_spring = { effective_modulus = 1e9 }"), "hertz_spring has no overlap-independent contact time; give 'seconds'"},
        BadScene{"force end without dashpot", replaced("normal_dashpot = { gamma = 1 }", "contact_end = \"force\""), "only differs from \"overlap\" with a damper ('normal_dashpot'"},
        BadScene{"unknown stage", replaced("type = \"randomise\"", "type = \"randomize\""), "s.toml:15:8: unknown stage type 'randomize'; did you mean 'randomise'?"},
        BadScene{"missing stage key", replaced("speed = 1\n", ""), "s.toml:14:1: missing key 'speed' in a 'randomise' stage"},
        BadScene{"syntax error", replaced("seed = 3", "seed = = 3"), "s.toml:1:"},
        BadScene{"float seed beyond int64 (was undefined behaviour, fuzz_scene)", replaced("seed = 3", "seed = 1.1e124"),
                 "s.toml:1:8: 'seed' must be a non-negative integer"},
        BadScene{"float count", replaced("count = 20", "count = 20.0"), "'count' must be an integer >= 2"},
        BadScene{"one particle", replaced("count = 20", "count = 1"), "s.toml:4:9: 'count' must be an integer >= 2"},
        BadScene{"zero probe relaxation time", good + "[probes]\nmax_duration = 0\n", "s.toml:19:16: 'max_duration' = 0 is not physical: must be > 0"},
        BadScene{"negative probe criterion", good + "[probes]\nunbalanced_force = -1e-9\n", "s.toml:19:20: 'unbalanced_force' = -1e-9 is not physical: must be > 0"},
        // dt = 1e-6 s is stable for the pair of 5 mm spheres (2/omega0 = 4.6e-6 s)
        // but not for the 0.5 mm pair (1.4e-7 s): the check must use the smallest.
        BadScene{"listed spheres, dt unstable for the smallest pair", listed_pair_with_dt("1e-6"),
                 "s.toml:13:11: the time step 1e-06 s exceeds the stability limit 2/omega0 = 1.4472e-07 s of the stiffest pair (two spheres of radius 0.0005 m)"},
        BadScene{"number underflowing a double (was an escaping std::out_of_range, fuzz_scene in CI)",
                 replaced("gamma = 1", "gamma = 1e-4003"), "is outside the range of a double"},
        BadScene{"number overflowing a double", replaced("k = 1e8", "k = 1e400"), "s.toml:10:"},
        // A float scene reads its numbers as floats: one that fits a double but
        // not a float was an escaping std::out_of_range ("stof") at the first
        // reading, e.g. by `veridem moduli` of a stored state.
        BadScene{"number underflowing a float in a float scene",
                 replaced("precision = \"double\"", "precision = \"float\"") + "[probes]\nunbalanced_force = 1e-40\n",
                 "s.toml:19:20: 'unbalanced_force': 1e-40 is outside the range of a float, the scene's precision"},
        BadScene{"number overflowing a float in a float scene", replaced("precision = \"double\"", "precision = \"float\"") + "[probes]\nmax_duration = 1e39\n",
                 "s.toml:19:16: 'max_duration': 1e39 is outside the range of a float"},
        BadScene{"no [particles] (was a crash)", replaced("[particles]\ncount = 20\ndensity = 2000\nradius = { distribution = \"uniform\", mean = 1e-3, width_ratio = 3 }\n", ""),
                 "missing section [particles]"},
        BadScene{"no [box] (was a crash)", replaced("[box]\nvolume_fraction = 0.1\n", ""), "missing section [box]"},
        BadScene{"no [effects] (was a crash)", replaced("[effects]\nlinear_spring = { k = 1e8 }\nnormal_dashpot = { gamma = 1 }\n", ""),
                 "missing section [effects]"},
        BadScene{"non-decimal number", replaced("k = 1e8", "k = 0x5f5e100"), "s.toml:10:23: 'k': write the number in plain decimal notation"},
        BadScene{"relax with both criteria", good + "[[stages]]\ntype = \"relax\"\nmax_duration = 1e-3\nunbalanced_force = 1e-6\nkinetic_to_elastic = 1e-8\n",
                 "s.toml:18:1: a 'relax' stage takes one of 'unbalanced_force' or 'kinetic_to_elastic', not both"}),
    // test names from the case's description (the default would print the struct's bytes)
    [](const ::testing::TestParamInfo<BadScene>& info) {
      std::string name;
      for (const char c : std::string(info.param.what)) name += std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
      return name;
    });

TEST(Scene, KeepsTheExactDecimalText) {
  const Scene s = parse_scene(replaced("gamma = 1", "gamma = 0.1"), "s.toml");
  EXPECT_EQ(s.effect("normal_dashpot")->parameters.at("gamma").decimal, "0.1");
  // A quad run reads 0.1 from the text, not from the double nearest to it.
  EXPECT_NE(s.effect("normal_dashpot")->parameters.at("gamma").as<float128>(), float128(0.1));
  EXPECT_EQ(s.effect("normal_dashpot")->parameters.at("gamma").as<float128>(), float128(1) / 10);
}

// The boundary cases the checks above must not refuse: a monodisperse packing
// (w = 1: r_min = r_max = <r>) and a listed pair whose dt is just stable.
TEST(Scene, AcceptsTheBoundaryCases) {
  const Scene mono = parse_scene(replaced("width_ratio = 3", "width_ratio = 1"), "s.toml");
  EXPECT_EQ(mono.particles.radius->r_min<double>(), 1e-3);
  EXPECT_NO_THROW(parse_scene(listed_pair_with_dt("1e-7"), "s.toml"));
}

// The [probes] defaults are the ones docs/scenes.md gives: each documented
// line "key = ... (default X" against the value a scene without [probes] has.
TEST(Scene, ProbeDefaultsAreTheDocumentedOnes) {
  std::ifstream in(VERIDEM_SOURCE_DIR "/docs/scenes.md");
  ASSERT_TRUE(in) << "docs/scenes.md";
  const std::regex line(R"(^(amplitude|unbalanced_force|max_duration) = .*\(default ([-+.0-9e]+)[;)])");
  std::map<std::string, std::string> documented;
  bool in_probes = false;
  for (std::string text; std::getline(in, text);) {
    if (text.rfind("[", 0) == 0) in_probes = text.rfind("[probes]", 0) == 0;
    std::smatch m;
    if (in_probes && std::regex_search(text, m, line)) documented[m[1]] = m[2];
  }
  const ProbeSpec probes = parse_scene(good, "s.toml").probes;
  const std::map<std::string, const Number*> defaults{
      {"amplitude", &probes.amplitude}, {"unbalanced_force", &probes.unbalanced_force}, {"max_duration", &probes.max_duration}};
  std::map<std::string, std::string> in_code;
  for (const auto& [key, n] : defaults) {
    in_code[key] = n->decimal;
    EXPECT_EQ(n->value, std::stod(n->decimal)) << key << ": the double and the decimal text of the default differ";
  }
  EXPECT_EQ(documented, in_code);
}

// [pair_search] sort_every: steps between spatial sorts; without it, never.
TEST(Scene, ReadsTheSortInterval) {
  EXPECT_EQ(parse_scene(good, "s.toml").sort_every, 0u);
  EXPECT_EQ(parse_scene(good + "[pair_search]\nsort_every = 1000\n", "s.toml").sort_every, 1000u);
  EXPECT_EQ(parse_scene(good + "[pair_search]\nsort_every = 0\n", "s.toml").sort_every, 0u);
}

// [integrator] scheme selects the scheme; without it, velocity Verlet.
TEST(Scene, ReadsTheIntegratorScheme) {
  EXPECT_EQ(parse_scene(good, "s.toml").scheme, Scheme::velocity_verlet);
  EXPECT_EQ(parse_scene(good + "[integrator]\nscheme = \"rk4_events\"\n", "s.toml").scheme, Scheme::rk4_events);
  EXPECT_EQ(parse_scene(good + "[integrator]\nscheme = \"velocity_verlet\"\n", "s.toml").scheme, Scheme::velocity_verlet);
}

}  // namespace test_scene_errors
}  // namespace veridem
