// The same scene in all five precisions agrees to what the time step, not
// the precision, allows: for every precision, the difference to the bin50
// run is smaller than the bin50 run's own change when dt is halved (the
// time-discretisation error at this dt).  Observables: P, sigma_dev and the
// kinetic energy after a fast compression of a 40-sphere gas into contact
// (2270 steps, many collisions, the paper's visco-elastic law with
// background dissipation).  Discrete observables (contact counts) are left
// out on purpose: one contact more or less is not a precision statement.
#include "veridem/protocol/run_scene.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace veridem {
namespace {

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

TEST(PrecisionAgreement, EveryPrecisionIsWithinTheTimeStepError) {
  const Snapshot<double> reference = final_state(Precision::bin50, "50");
  const Snapshot<double> half_step = final_state(Precision::bin50, "100");
  ASSERT_GT(reference.contacts, 20u) << "the scene must end in contact to test anything";
  struct Observable {
    const char* name;
    double Snapshot<double>::*of;
  };
  const Observable observables[] = {{"P", &Snapshot<double>::pressure},
                                    {"sigma_dev", &Snapshot<double>::stress_dev},
                                    {"E_kin", &Snapshot<double>::kinetic_energy}};
  for (Precision p : {Precision::single, Precision::double_, Precision::long_double, Precision::quad}) {
    const Snapshot<double> run = final_state(p, "50");
    for (const Observable& o : observables) {
      const double precision_error = std::abs(run.*o.of - reference.*o.of);
      const double time_step_error = std::abs(half_step.*o.of - reference.*o.of);
      EXPECT_LT(precision_error, time_step_error)
          << o.name << " in " << precision_names[static_cast<int>(p)] << ": precision error " << precision_error
          << ", time-step error " << time_step_error;
      std::printf("%-12s %-10s precision error %.3e   time-step error %.3e   ratio %.2e\n",
                  std::string(precision_names[static_cast<int>(p)]).c_str(), o.name, precision_error, time_step_error,
                  precision_error / time_step_error);
    }
  }
}

}  // namespace
}  // namespace veridem
