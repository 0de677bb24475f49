// A scene can start from a golden case's initial state ([start] golden, case;
// docs/scenes.md): the state reads back exactly in every precision (with the
// *_expansion datasets), a run from it equals the run of the same particles
// given as a list, bit for bit, and bad files, cases and scenes are refused
// with messages naming the file and the object or the key.
#include "support/hand_built.hpp"
#include "support/precisions.hpp"
#include "veridem/io/exact_values.hpp"
#include "veridem/io/golden_state_reader.hpp"
#include "veridem/protocol/run_scene.hpp"
#include "veridem/scene/scene.hpp"

#include <gtest/gtest.h>

#include <cstdio>

namespace veridem {
namespace test_golden_start {

struct TempFile {
  explicit TempFile(const std::string& name) : path(::testing::TempDir() + "golden_start_" + name) {}
  ~TempFile() { std::remove(path.c_str()); }
  std::string path;
};

// Two spheres about to collide, in the layout of docs/golden-format.md.
template <class T> System<T> two_spheres() {
  const T r0 = T(1) / 2000, r1 = T(1) / 1500;
  return testing::spheres_in_cube<T>(
      T(1) / 125, {r0, r1},
      {Vec3<T>(T(1) / 300, T(2) / 1000, T(2) / 1000), Vec3<T>(T(1) / 200 - T(1) / 7000000, T(2) / 1000, T(2) / 1000)},
      {Vec3<T>(T(1) / 3, 0, 0), Vec3<T>(-T(1) / 3, 0, 0)}, {sphere_volume(r0) * 2000, sphere_volume(r1) * 2000});
}

template <class T> void write_golden(const std::string& path, const std::string& case_id, const System<T>& s) {
  h5::OutputFile file(path);
  file.root().attribute("schema", "veridem-golden");
  const h5::Node all = file.root().group("cases").group(case_id).group("input").group("particles").group("all");
  const std::size_t n = s.particles.size();
  write_exact(all, "position", flatten(s.particles.position), {n, 3});
  write_exact(all, "velocity", flatten(s.particles.velocity), {n, 3});
  write_exact(all, "radius", s.particles.radius, {n});
  write_exact(all, "mass", s.particles.mass, {n});
  const Vec3<T>& L = s.box.reference_edges;
  write_exact(all.group("box"), "edges", std::vector<T>{L.x(), L.y(), L.z()}, {3});
  file.commit();
}

template <class T> class GoldenState : public ::testing::Test {};
TYPED_TEST_SUITE(GoldenState, testing::AllPrecisions, testing::PrecisionName);

TYPED_TEST(GoldenState, ReadsBackBitForBit) {
  using T = TypeParam;
  const TempFile file(std::string("exact_") + std::string(precision_name<T>()) + ".h5");
  const System<T> written = two_spheres<T>();
  write_golden(file.path, "collision-a", written);
  const System<T> read = read_golden_state<T>(file.path, "collision-a");
  EXPECT_EQ(read.particles.position, written.particles.position);
  EXPECT_EQ(read.particles.velocity, written.particles.velocity);
  EXPECT_EQ(read.particles.radius, written.particles.radius);
  EXPECT_EQ(read.particles.mass, written.particles.mass);
  EXPECT_EQ(read.box.reference_edges, written.box.reference_edges);
  EXPECT_EQ(read.box.strain, Vec3<T>::Zero());
  EXPECT_EQ(read.time, T(0));
}

TEST(GoldenState, ErrorsNameTheFileAndTheObject) {
  const TempFile file("errors.h5");
  write_golden(file.path, "collision-a", two_spheres<double>());
  auto message = [](auto&& read) {
    try {
      read();
    } catch (const std::exception& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(message([&] { read_golden_state<double>(file.path, "collision-b"); }), file.path + ": no case /cases/collision-b");
  const TempFile run_file("not_golden.h5");
  {
    h5::OutputFile f(run_file.path);
    f.root().attribute("format", "veridem-run");
    f.commit();
  }
  EXPECT_EQ(message([&] { read_golden_state<double>(run_file.path, "collision-a"); }),
            run_file.path + ": not a veridem golden file (root attribute schema is not \"veridem-golden\")");
  const TempFile partial("partial.h5");
  {
    h5::OutputFile f(partial.path);
    f.root().attribute("schema", "veridem-golden");
    const h5::Node all = f.root().group("cases").group("c").group("input").group("particles").group("all");
    write_exact(all, "radius", std::vector<double>{1e-3, 1e-3}, {2});
    f.commit();
  }
  EXPECT_NE(message([&] { read_golden_state<double>(partial.path, "c"); })
                .find(partial.path + ": no dataset /cases/c/input/particles/all/mass"),
            std::string::npos);
}

const std::string effects_and_stage = R"([effects]
linear_spring = { k = 1e8 }
normal_dashpot = { gamma = 1 }
background_dissipation = { gamma_b = 0.1 }
[time_step]
seconds = 1e-8
[[stages]]
type = "run"
duration = 2e-6
)";

// The same two spheres, once as a scene's list (double values in %.17g are
// exact) and once from a golden file, run the same, bit for bit.
TEST(GoldenStart, RunsLikeTheSameParticlesGivenAsAList) {
  const TempFile file("run.h5");
  const System<double> s = two_spheres<double>();
  write_golden(file.path, "collision-a", s);
  char list[2048];
  std::snprintf(list, sizeof list,
                "[particles]\ndensity = 2000\n"
                "[[particles.list]]\nposition = [%.17g, %.17g, %.17g]\nvelocity = [%.17g, 0, 0]\nradius = 0.0005\n"
                "[[particles.list]]\nposition = [%.17g, %.17g, %.17g]\nvelocity = [%.17g, 0, 0]\nradius = %.17g\n"
                "[box]\nedges = [0.008, 0.008, 0.008]\n",
                s.particles.position[0].x(), s.particles.position[0].y(), s.particles.position[0].z(),
                s.particles.velocity[0].x(), s.particles.position[1].x(), s.particles.position[1].y(),
                s.particles.position[1].z(), s.particles.velocity[1].x(), s.particles.radius[1]);
  const Scene listed = parse_scene(std::string(list) + effects_and_stage, "listed.toml");
  const Scene started =
      parse_scene("[start]\ngolden = \"" + file.path + "\"\ncase = \"collision-a\"\n" + effects_and_stage, "started.toml");
  ASSERT_EQ(listed.particles.list[1].radius.as<double>(), s.particles.radius[1]);
  const RunSummary a = run_scene(listed, {"", false});
  const RunSummary b = run_scene(started, {"", false});
  EXPECT_EQ(a.dt, b.dt);
  EXPECT_EQ(b.k_star, 1e8 / (2 * ((s.particles.radius[0] + s.particles.radius[1]) / 2)));  // k / (2 <r>) of the state
  ASSERT_EQ(a.stages.size(), 1u);
  ASSERT_EQ(b.stages.size(), 1u);
  EXPECT_EQ(a.stages[0].steps, b.stages[0].steps);
  EXPECT_EQ(a.stages[0].last.kinetic_energy, b.stages[0].last.kinetic_energy);
  EXPECT_EQ(a.stages[0].last.elastic_energy, b.stages[0].last.elastic_energy);
  EXPECT_GT(a.stages[0].last.kinetic_energy, 0);
}

std::string scene_error(const std::string& text) {
  try {
    parse_scene(text, "s.toml");
  } catch (const SceneError& e) {
    return e.what();
  }
  return "no error";
}

TEST(GoldenStart, SceneErrorsNameTheKey) {
  const std::string without_time_step = effects_and_stage.substr(0, effects_and_stage.find("[time_step]")) +
                                        effects_and_stage.substr(effects_and_stage.find("[[stages]]"));
  EXPECT_EQ(scene_error("[start]\ngolden = \"g.h5\"\ncase = \"c\"\n" + without_time_step),
            "s.toml:1:1: missing section [time_step]: a scene starting from a golden case needs it (the case has no dt)");
  EXPECT_EQ(scene_error("[start]\ngolden = \"g.h5\"\n" + effects_and_stage),
            "s.toml:1:1: missing key 'case' in [start]: the golden case whose initial state to start from");
  EXPECT_EQ(scene_error("[start]\ngolden = \"g.h5\"\nfile = \"r.h5\"\ncase = \"c\"\n" + effects_and_stage),
            "s.toml:1:1: [start] needs exactly one of 'file' (a veridem run file with saved states) or 'golden' (a golden "
            "file, with 'case')");
  EXPECT_EQ(scene_error("[start]\ngolden = \"g.h5\"\ncase = \"c\"\nstage = \"1_run\"\n" + effects_and_stage),
            "s.toml:4:9: 'stage' goes with 'file', not with 'golden'");
  EXPECT_EQ(scene_error("[start]\nfile = \"r.h5\"\ncase = \"c\"\n" + effects_and_stage),
            "s.toml:3:8: 'case' goes with 'golden', not with 'file'");
  EXPECT_EQ(scene_error("[start]\ngolden = \"g.h5\"\ncases = \"c\"\n" + effects_and_stage),
            "s.toml:3:9: unknown key 'cases' in [start]; did you mean 'case'?");
}

}  // namespace test_golden_start
}  // namespace veridem
