// A relax stage checks for equilibrium every `check_every` steps, a key of
// the stage (docs/scenes.md, "Stages"), so an output setting never changes a
// physics result: the same scene sampled every 7, 50 or 1000 steps stops its
// relax stage at the same step, in the same state, bit for bit.  And the
// check interval itself is obeyed: the stage stops at a multiple of it.
#include "veridem/protocol/run_scene.hpp"
#include "veridem/scene/scene.hpp"

#include <gtest/gtest.h>

#include <string>

namespace veridem {
namespace test_stage_checks {

// The relax stage's criterion line(s), unless a test gives its own.
const std::string by_force_balance = "unbalanced_force = 1e-3\n";

std::string scene_text(int sample_every, int check_every, const std::string& criterion = by_force_balance) {
  return R"(seed = 4
[particles]
count = 40
density = 2000
radius = { distribution = "uniform", mean = 1e-3, width_ratio = 3 }
[box]
volume_fraction = 0.3
[effects]
linear_spring = { k = 1e8 }
normal_dashpot = { gamma = 1 }
background_dissipation = { gamma_b = 0.1 }
[time_step]
tc_divisor = 50
[[stages]]
type = "randomise"
speed = 1
duration = 1e-6
[[stages]]
type = "compress"
volume_fraction = 0.7
strain_rate = 2000
[[stages]]
type = "relax"
)" + criterion + R"(max_duration = 1e-3
check_every = )" + std::to_string(check_every) + "\n[output]\nsample_every = " + std::to_string(sample_every) + "\n";
}

RunSummary run(int sample_every, int check_every, const std::string& criterion = by_force_balance) {
  RunOptions quiet;
  quiet.progress = false;
  return run_scene(parse_scene(scene_text(sample_every, check_every, criterion), "check.toml"), quiet);
}

TEST(RelaxStage, SamplingDoesNotChangeWhereItStops) {
  const RunSummary reference = run(1000, 50);
  const StageSummary& relax = reference.stages.back();
  ASSERT_NE(relax.outcome.find("relaxed"), std::string::npos) << relax.outcome;
  ASSERT_GT(relax.steps, 50u) << "the stage must take more than one check to test anything";
  EXPECT_EQ(relax.steps % 50, 0u) << "stops at a check";
  for (int sample_every : {7, 50}) {
    const RunSummary sampled = run(sample_every, 50);
    const StageSummary& other = sampled.stages.back();
    EXPECT_EQ(other.steps, relax.steps) << "sample_every " << sample_every;
    EXPECT_EQ(other.outcome, relax.outcome);
    // the last sample is the state where the stage stopped, whatever the sampling
    EXPECT_EQ(other.last.time, relax.last.time);
    EXPECT_EQ(other.last.pressure, relax.last.pressure);
    EXPECT_EQ(other.last.kinetic_energy, relax.last.kinetic_energy);
  }
}

TEST(RelaxStage, ChecksAtItsOwnInterval) {
  const StageSummary fine = run(1000, 10).stages.back();
  const StageSummary coarse = run(1000, 50).stages.back();
  EXPECT_EQ(fine.steps % 10, 0u);
  // The criterion first holds at some step s; a check every c steps sees it at
  // the first multiple of c at or after s (if it still holds there), so the
  // finer check stops no later than the coarser one.
  EXPECT_LE(fine.steps, coarse.steps) << "checking more often never stops later";
}

// Without a criterion the stage stops at E_kin <= 1e-8 E_el, the default of
// docs/scenes.md: the same stop, bit for bit, as with the key written out, and
// the state there meets it.
TEST(RelaxStage, WithoutACriterionStopsAtTheDocumentedKineticRatio) {
  const StageSummary by_default = run(1000, 10, "").stages.back();
  const StageSummary written = run(1000, 10, "kinetic_to_elastic = 1e-8\n").stages.back();
  ASSERT_NE(written.outcome.find("relaxed"), std::string::npos) << written.outcome;
  EXPECT_EQ(by_default.outcome, written.outcome);
  EXPECT_EQ(by_default.steps, written.steps);
  EXPECT_EQ(by_default.last.kinetic_energy, written.last.kinetic_energy);
  EXPECT_LE(written.last.kinetic_energy, 1e-8 * written.last.elastic_energy);
}

}  // namespace test_stage_checks
}  // namespace veridem
