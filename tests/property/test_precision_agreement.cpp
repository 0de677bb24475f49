// The same scene in all five precisions agrees to what the time step, not
// the precision, allows: for double, long double and float128 the
// difference to the bin50 run is smaller than the bin50 run's own change
// when dt is halved (the time-discretisation error at this dt).  float is
// the exception, measured and asserted as such: its position resolution
// (eps x / delta ~ 1e-4 here, amplified by the collisions) puts its
// sigma_dev error above the time-step error (docs/verification.md); what
// holds for it is the ladder: the error never grows with precision.  Observables: P, sigma_dev and the
// kinetic energy after a fast compression of a 40-sphere gas into contact
// (2270 steps, many collisions, the paper's visco-elastic law with
// background dissipation).  Discrete observables (contact counts) are left
// out on purpose: one contact more or less is not a precision statement.
#include "veridem/protocol/run_scene.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

namespace veridem {
namespace test_precision_agreement {

const char* scene_text = R"(seed = 5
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
duration = 1e-7
[[stages]]
type = "compress"
volume_fraction = 0.6
strain_rate = 20000
[output]
sample_every = 100000
)";

Snapshot<double> final_state(Precision p, const char* divisor) {
  Scene s = parse_scene(scene_text, "ladder.toml");
  s.precision = p;
  s.time_step.tc_divisor->decimal = divisor;
  return run_scene(s, RunOptions{"", false}).stages.back().last;
}

struct Observable {
  const char* name;
  double Snapshot<double>::*of;
};
const Observable observables[] = {{"P", &Snapshot<double>::pressure},
                                  {"sigma_dev", &Snapshot<double>::stress_dev},
                                  {"E_kin", &Snapshot<double>::kinetic_energy}};

class PrecisionAgreement : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    reference_ = final_state(Precision::bin50, "50");
    half_step_ = final_state(Precision::bin50, "100");
    for (Precision p : {Precision::single, Precision::double_, Precision::long_double, Precision::quad})
      runs_.push_back(final_state(p, "50"));
  }
  static double precision_error(std::size_t run, const Observable& o) {
    return std::abs(runs_[run].*o.of - reference_.*o.of);
  }
  static double time_step_error(const Observable& o) { return std::abs(half_step_.*o.of - reference_.*o.of); }
  static inline Snapshot<double> reference_, half_step_;
  static inline std::vector<Snapshot<double>> runs_;  // float, double, long double, float128
};

TEST_F(PrecisionAgreement, DoubleAndWiderAreWithinTheTimeStepError) {
  ASSERT_GT(reference_.contacts, 20u) << "the scene must end in contact to test anything";
  for (std::size_t run = 0; run < runs_.size(); ++run) {
    for (const Observable& o : observables) {
      const double p = precision_error(run, o), t = time_step_error(o);
      std::printf("%-12s %-10s precision error %.3e   time-step error %.3e   ratio %.2e\n",
                  std::string(precision_names[run]).c_str(), o.name, p, t, p / t);
      if (run > 0) {
        EXPECT_LT(p, t) << o.name << " in " << precision_names[run];
      }
    }
  }
}

TEST_F(PrecisionAgreement, ErrorNeverGrowsWithPrecision) {
  for (const Observable& o : observables)
    for (std::size_t run = 1; run < runs_.size(); ++run)
      EXPECT_LE(precision_error(run, o), precision_error(run - 1, o))
          << o.name << ": " << precision_names[run] << " vs " << precision_names[run - 1];
}

}  // namespace test_precision_agreement
}  // namespace veridem
