// The protocol stages a scene chains (docs/scenes.md; paper, "Initial
// isotropic preparation" and "Volume conserving deviatoric deformation").
// Driving is not physics: a stage only sets the box strain rate and decides
// how long to integrate.
//
//   randomise  a granular gas: particles placed at random, velocities random
//              (done before the first force evaluation), then `duration` s
//   compress   isotropic strain rate to reach `volume_fraction` exactly
//              (to round-off): compression or decompression
//   relax      fixed box until in equilibrium, checked at its start, every
//              `check_every` steps (default 1000; independent of the output
//              sampling) and at the last (relax/relax_loop.hpp), or
//              `max_duration`: with `unbalanced_force` = tau by the criterion
//              of relax/relax_to_equilibrium.hpp, else until
//              E_kin <= kinetic_to_elastic * E_el (default 1e-8)
//   shear      volume-conserving pure shear, rate tensor strain_rate*(1,0,-1),
//              until eps_dev (eq. 1) grew by `deviatoric_strain`; with
//              `probe_every`, the moduli are probed (moduli/probe.hpp) on a
//              copy of the state at eps_dev = 0, probe_every, 2 probe_every, ...
//   run        fixed box for `duration` s
#pragma once

#include "veridem/precision.hpp"
#include "veridem/protocol/any_simulation.hpp"
#include "veridem/protocol/progress.hpp"
#include "veridem/protocol/run_fault.hpp"
#include "veridem/protocol/stage_schedule.hpp"
#include "veridem/relax/relax_loop.hpp"
#include "veridem/records/stage_record.hpp"
#include "veridem/scene/scene.hpp"

#include <cmath>
#include <functional>
#include <memory>
#include <variant>
#include <string>
#include <vector>

namespace veridem {

// One runner per precision: it drives the simulation through AnySimulation
// (protocol/any_simulation.hpp), so the stages do not depend on the model.
template <class T> class StageRunner {
 public:
  // Called after every step's sampling with the stage's record so far, the
  // step and the planned steps; a checkpoint writer decides whether to save.
  using AfterStepHook = std::function<void(const StageRecord<T>&, std::size_t, std::size_t)>;

  // Drives `sim`, which must outlive the runner.
  template <class Model>
  StageRunner(Simulation<Model, T>& sim, std::size_t sample_every, const ProbeSettings<T>& probes, Progress& progress,
              AfterStepHook hook = {})
      : sim_(std::make_unique<SimulationView<Model, T>>(sim)), sample_every_(sample_every),
        probe_settings_(probes), progress_(progress), hook_(std::move(hook)) {}

  StageRecord<T> run(const Stage& stage, std::size_t index);
  // Continues a stage interrupted after resume.step; the simulation holds
  // the state of that step (Simulation's Motion constructor).
  StageRecord<T> resume(const Stage& stage, StageResume<T> resume);

 private:
  // Integrates `steps` steps at the given strain rate, sampling every
  // sample_every steps and at the last; `before_step(step)` runs before each
  // step and once after the last.
  template <class BeforeStep>
  void integrate(StageRecord<T>& record, std::size_t steps, const Vec3<T>& rate, BeforeStep&& before_step) {
    const std::size_t first = begin(record, steps, rate);
    for (std::size_t step = first; step < steps;) {
      before_step(step);
      sim_->step();
      ++step;
      if (step == steps) before_step(step);
      after_step(record, step, steps);
    }
    end(record, steps);
  }
  void integrate(StageRecord<T>& record, std::size_t steps, const Vec3<T>& rate) {
    integrate(record, steps, rate, [](std::size_t) {});
  }

  // Sets the rate and samples the start, and returns 0; for a resumed stage
  // (the rate already set) returns the step it was interrupted after.
  std::size_t begin(StageRecord<T>& record, std::size_t steps, const Vec3<T>& rate) {
    progress_.begin_stage(record.name, steps);
    if (resuming_) {
      resuming_ = false;
      return resume_step_;
    }
    sim_->set_strain_rate(rate);
    guard(record, 0, true);
    record.series.push_back(sim_->snapshot());
    return 0;
  }
  // The planned steps of this stage: the resumed stage's own, since a plan
  // made from the interrupted state would differ (compress).
  std::size_t planned(std::size_t fresh) const { return resuming_ ? resume_planned_ : fresh; }
  // Progress, the guard, and a sample every sample_every steps and at the last.
  void after_step(StageRecord<T>& record, std::size_t step, std::size_t steps) {
    progress_.update(step, double(sim_->system().time));
    guard(record, step, step % non_finite_check_every == 0 || sampled(step, steps));
    if (sampled(step, steps)) record.series.push_back(sim_->snapshot());
    if (hook_) hook_(record, step, steps);
  }
  // Stops the run if the state is outside the model (protocol/run_guard.hpp),
  // with the stage as recorded so far and the faulty state as its final state.
  void guard(StageRecord<T>& record, std::size_t step, bool scan_values) {
    const std::string problem = sim_->problem(scan_values);
    if (problem.empty()) return;
    progress_.end_stage();
    const std::string message = "run stopped at step " + std::to_string(step) + " of stage " + record.name +
                                " (t = " + brief_number(static_cast<double>(sim_->system().time)) + " s): " + problem;
    record.steps = step;
    record.outcome = "stopped: " + message;
    record.final_state = sim_->system();
    throw RunFault<T>(message, std::move(record));
  }
  bool sampled(std::size_t step, std::size_t steps) const { return step % sample_every_ == 0 || step == steps; }
  void end(StageRecord<T>& record, std::size_t steps) {
    sim_->set_strain_rate(Vec3<T>::Zero());
    record.steps = steps;
    progress_.end_stage();
  }

  void run_stage(StageRecord<T>& record, const RandomiseStage& stage) { fixed_box(record, stage.duration.as<T>()); }
  void run_stage(StageRecord<T>& record, const RunStage& stage) { fixed_box(record, stage.duration.as<T>()); }

  void fixed_box(StageRecord<T>& record, const T& duration) {
    integrate(record, planned(fixed_box_schedule(duration, sim_->dt()).steps), Vec3<T>::Zero());
    record.outcome = "ran " + std::to_string(record.steps) + " steps";
  }

  // Isotropic, to the target volume fraction exactly (protocol/stage_schedule.hpp).
  void run_stage(StageRecord<T>& record, const CompressStage& stage) {
    const StageSchedule<T> plan =
        resuming_ ? StageSchedule<T>{resume_planned_, sim_->system().box.strain_rate}
                  : compress_schedule(sim_->snapshot().volume_fraction, stage.volume_fraction.as<T>(), stage.strain_rate.as<T>(),
                                      sim_->dt());
    integrate(record, plan.steps, plan.strain_rate);
    // from the state, not the series: a resumed stage's samples came back rounded to double
    record.outcome = "volume fraction " + to_decimal(sim_->snapshot().volume_fraction);
  }

  // Fixed box, through relax/relax_loop.hpp (the probes' loop too); the
  // state at the check that ends the stage is sampled.
  void run_stage(StageRecord<T>& record, const RelaxStage& stage) {
    const std::size_t steps = planned(fixed_box_schedule(stage.max_duration.as<T>(), sim_->dt()).steps);
    std::string criterion;
    std::function<bool()> relaxed_now;
    if (stage.unbalanced_force) {
      const T tau = stage.unbalanced_force->as<T>();
      criterion = "unbalanced force <= " + to_decimal(tau) + " and E_kin <= tau^2 E_el";
      relaxed_now = [this, tau] { return in_equilibrium(sim_->force_balance(), tau); };
    } else {
      const T ratio = stage.kinetic_to_elastic ? stage.kinetic_to_elastic->as<T>() : T(1) / 100000000;
      criterion = "E_kin <= " + to_decimal(ratio) + " E_el";
      relaxed_now = [this, ratio] {
        const Snapshot<T> s = sim_->snapshot();
        return s.elastic_energy > 0 && s.kinetic_energy <= ratio * s.elastic_energy;
      };
    }
    const std::size_t first = begin(record, steps, Vec3<T>::Zero());
    const RelaxLoopEnd done = relax_loop(
        steps, stage.check_every, [&] { sim_->step(); }, relaxed_now,
        [&](std::size_t step) { after_step(record, step, steps); }, first);
    if (done.settled && done.steps > 0 && !sampled(done.steps, steps)) record.series.push_back(sim_->snapshot());
    end(record, done.steps);
    record.outcome = (done.settled ? "relaxed: " : "max_duration reached before ") + criterion;
  }

  // Pure shear E_dot = rate (1, 0, -1) (protocol/stage_schedule.hpp): eps_dev
  // grows by deviatoric/steps per step; probe k is taken before the step at
  // which k * probe_every is reached (rounded to the nearest step).
  void run_stage(StageRecord<T>& record, const ShearStage& stage) {
    shear(record, stage.strain_rate.as<T>(), stage.deviatoric_strain.as<T>(),
          stage.probe_every ? stage.probe_every->as<T>() : T(0));
  }

  void shear(StageRecord<T>& record, const T& rate, const T& deviatoric, const T& probe_every) {
    using std::round;
    const StageSchedule<T> plan = shear_schedule(rate, deviatoric, sim_->dt());  // from the scene alone: no resume case
    const std::size_t steps = plan.steps;
    // probes k = 0 .. count-1 (the slack absorbs the rounding of e.g. 3 * 0.1 > 0.3)
    using std::floor;
    const std::size_t count =
        probe_every > 0 ? static_cast<std::size_t>(floor(deviatoric / probe_every * (1 + 8 * std::numeric_limits<T>::epsilon()))) + 1 : 0;
    std::size_t next = record.probes.size();  // those a resumed stage has taken
    auto maybe_probe = [&](std::size_t step) {
      while (next < count && static_cast<std::size_t>(round(T(next) * probe_every / deviatoric * T(steps))) == step) {
        record.probes.push_back(sim_->probe(probe_settings_));
        ++next;
      }
    };
    integrate(record, steps, plan.strain_rate, maybe_probe);
    record.outcome = "eps_dev " + to_decimal(sim_->snapshot().strain_dev);  // from the state, as in compress
    if (!record.probes.empty()) record.outcome += ", " + std::to_string(record.probes.size()) + " probes";
  }

  std::unique_ptr<AnySimulation<T>> sim_;
  std::size_t sample_every_;
  ProbeSettings<T> probe_settings_;
  Progress& progress_;
  AfterStepHook hook_;
  bool resuming_ = false;  // set by resume() until the stage's loop starts
  std::size_t resume_step_ = 0, resume_planned_ = 0;
};

// Outside the class, so that a file which sees the explicit instantiation
// declaration below does not compile the stages again.
template <class T> StageRecord<T> StageRunner<T>::run(const Stage& stage, std::size_t index) {
  StageRecord<T> record;
  record.name = std::to_string(index) + "_" + stage.label;
  std::visit([&](const auto& spec) { run_stage(record, spec); }, stage.spec);
  record.final_state = sim_->system();
  return record;
}

template <class T> StageRecord<T> StageRunner<T>::resume(const Stage& stage, StageResume<T> resume) {
  StageRecord<T> record = std::move(resume.record);
  resuming_ = true;
  resume_step_ = resume.step;
  resume_planned_ = resume.planned_steps;
  std::visit([&](const auto& spec) { run_stage(record, spec); }, stage.spec);
  record.final_state = sim_->system();
  return record;
}

// Compiled once per precision, in app/model_free_<precision>.cpp (docs/building.md).
#define VERIDEM_STAGE_RUNNER(how, T) how template class StageRunner<T>;
VERIDEM_FOR_EACH_PRECISION(VERIDEM_STAGE_RUNNER, extern)

}  // namespace veridem
