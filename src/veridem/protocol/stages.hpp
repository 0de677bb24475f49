// The protocol stages a scene chains (docs/scenes.md; paper, "Initial
// isotropic preparation" and "Volume conserving deviatoric deformation").
// Driving is not physics: a stage only sets the box strain rate and decides
// how long to integrate.
//
//   randomise  a granular gas: particles placed at random, velocities random
//              (done before the first force evaluation), then `duration` s
//   compress   isotropic strain rate to reach `volume_fraction` exactly
//              (to round-off): compression or decompression
//   relax      fixed box until E_kin <= kinetic_to_elastic * E_el, checked
//              every sample, or `max_duration`
//   shear      volume-conserving pure shear, rate tensor strain_rate*(1,0,-1),
//              until eps_dev (eq. 1) grew by `deviatoric_strain`
//   run        fixed box for `duration` s
#pragma once

#include "veridem/observables/snapshot.hpp"
#include "veridem/protocol/progress.hpp"
#include "veridem/scene/scene.hpp"

#include <cmath>
#include <string>
#include <vector>

namespace veridem {

template <class T> struct StageRecord {
  std::string name;                 // "1_compress", ...
  std::vector<Snapshot<T>> series;  // sampled every output.sample_every steps, plus first and last
  System<T> final_state;
  std::size_t steps = 0;
  std::string outcome;              // how the stage ended, in words
};

template <class Model, class T> class StageRunner {
 public:
  StageRunner(Simulation<Model, T>& sim, std::size_t sample_every, Progress& progress)
      : sim_(sim), sample_every_(sample_every), progress_(progress) {}

  StageRecord<T> run(const Stage& stage, std::size_t index) {
    StageRecord<T> record;
    record.name = std::to_string(index) + "_" + stage.label;
    switch (stage.kind) {
      case StageKind::randomise:
      case StageKind::run: fixed_box(record, stage.at("duration").as<T>()); break;
      case StageKind::compress: compress(record, stage.at("volume_fraction").as<T>(), stage.at("strain_rate").as<T>()); break;
      case StageKind::relax:
        relax(record, stage.at("max_duration").as<T>(),
              stage.has("kinetic_to_elastic") ? stage.at("kinetic_to_elastic").as<T>() : T(1) / 100000000);
        break;
      case StageKind::shear: shear(record, stage.at("strain_rate").as<T>(), stage.at("deviatoric_strain").as<T>()); break;
    }
    record.final_state = sim_.system();
    return record;
  }

 private:
  std::size_t steps_for(const T& duration) const {
    using std::ceil;
    return static_cast<std::size_t>(ceil(duration / sim_.dt()));
  }

  // Integrates `steps` steps at the given strain rate, sampling; `done`
  // (called at each sample) may end the stage early.
  template <class Done> void integrate(StageRecord<T>& record, std::size_t steps, const Vec3<T>& rate, Done&& done) {
    progress_.begin_stage(record.name, steps);
    sim_.set_strain_rate(rate);
    record.series.push_back(snapshot(sim_));
    std::size_t step = 0;
    bool finished = false;
    while (step < steps && !finished) {
      sim_.step();
      ++step;
      progress_.update(step, double(sim_.system().time));
      if (step % sample_every_ == 0 || step == steps) {
        record.series.push_back(snapshot(sim_));
        finished = done(record.series.back());
      }
    }
    sim_.set_strain_rate(Vec3<T>::Zero());
    record.steps = step;
    progress_.end_stage();
  }

  void fixed_box(StageRecord<T>& record, const T& duration) {
    integrate(record, steps_for(duration), Vec3<T>::Zero(), [](const Snapshot<T>&) { return false; });
    record.outcome = "ran " + std::to_string(record.steps) + " steps";
  }

  // Isotropic true strain per edge eps = ln(nu_now / nu_target) / 3, spread
  // evenly over a whole number of steps so the target is hit exactly.
  void compress(StageRecord<T>& record, const T& target, const T& rate) {
    using std::abs;
    using std::log;
    const T now = snapshot(sim_).volume_fraction;
    const T strain = log(now / target) / 3;
    const std::size_t steps = std::max<std::size_t>(1, steps_for(abs(strain) / rate));
    const T per_second = strain / (T(steps) * sim_.dt());
    integrate(record, steps, Vec3<T>(per_second, per_second, per_second), [](const Snapshot<T>&) { return false; });
    record.outcome = "volume fraction " + to_decimal(record.series.back().volume_fraction);
  }

  void relax(StageRecord<T>& record, const T& max_duration, const T& ratio) {
    bool relaxed = false;
    integrate(record, steps_for(max_duration), Vec3<T>::Zero(), [&](const Snapshot<T>& s) {
      relaxed = s.elastic_energy > 0 && s.kinetic_energy <= ratio * s.elastic_energy;
      return relaxed;
    });
    record.outcome = relaxed ? "relaxed: E_kin <= " + to_decimal(ratio) + " E_el" : "max_duration reached before E_kin <= " + to_decimal(ratio) + " E_el";
  }

  // Pure shear E_dot = rate (1, 0, -1): eps_dev (eq. 1) grows by sqrt(3)|rate| per second.
  void shear(StageRecord<T>& record, const T& rate, const T& deviatoric) {
    using std::abs;
    using std::sqrt;
    const T amplitude = deviatoric / sqrt(T(3));
    const std::size_t steps = std::max<std::size_t>(1, steps_for(amplitude / abs(rate)));
    const T per_second = (rate > 0 ? amplitude : -amplitude) / (T(steps) * sim_.dt());
    integrate(record, steps, Vec3<T>(per_second, T(0), -per_second), [](const Snapshot<T>&) { return false; });
    record.outcome = "eps_dev " + to_decimal(record.series.back().strain_dev);
  }

  Simulation<Model, T>& sim_;
  std::size_t sample_every_;
  Progress& progress_;
};

}  // namespace veridem
