// veridem export lammps refuses a scene naming an effect its deck does not
// map (export/lammps_deck.cpp, MappedEffects), instead of writing a deck
// that silently leaves the effect out.  Every effect in today's list is
// mapped, so the test adds a name by hand, after the scene's checks.
#include "veridem/export/lammps_deck.hpp"
#include "veridem/scene/scene.hpp"

#include <gtest/gtest.h>

#include <string>

namespace test_lammps_export {

const char* const pair_scene = R"(seed = 3
[particles]
density = 2000
list = [
  { position = [0.001, 0.001, 0.001], velocity = [1, 0, 0], radius = 0.0005 },
  { position = [0.0025, 0.001, 0.001], velocity = [-1, 0, 0], radius = 0.0005 },
]
[box]
edges = [0.01, 0.01, 0.01]
[effects]
linear_spring = { k = 1e8 }
normal_dashpot = { gamma = 1 }
[time_step]
seconds = 1e-9
[[stages]]
type = "run"
duration = 1e-6
)";

TEST(LammpsExport, test_every_listed_effect_is_exported) {
  EXPECT_NO_THROW(veridem::lammps_deck(veridem::parse_scene(pair_scene, "s.toml")));
}

TEST(LammpsExport, test_an_effect_the_deck_does_not_map_is_refused_by_name) {
  veridem::Scene scene = veridem::parse_scene(pair_scene, "s.toml");
  scene.effects.push_back({"surface_cohesion", {}});
  try {
    veridem::lammps_deck(scene);
    FAIL() << "exported a scene with an unmapped effect";
  } catch (const veridem::ExportRefused& e) {
    EXPECT_NE(std::string(e.what()).find("'surface_cohesion' has no LAMMPS equivalent"), std::string::npos) << e.what();
  }
}

}  // namespace test_lammps_export
