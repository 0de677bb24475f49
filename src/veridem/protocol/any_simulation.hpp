// A simulation as the stage runner (protocol/stages.hpp) sees it: what a
// stage drives and reads, without the model's type.  Driving is not physics,
// so the stages compile once per precision instead of once per model × precision
// (docs/building.md); the model's work stays in Simulation<Model, T>, behind
// one virtual call per step or per sample, never per contact.
#pragma once

#include "veridem/integrate/velocity_verlet.hpp"
#include "veridem/moduli/linear_response.hpp"
#include "veridem/moduli/probe.hpp"
#include "veridem/observables/force_balance.hpp"
#include "veridem/observables/snapshot.hpp"
#include "veridem/protocol/run_guard.hpp"
#include "veridem/records/stage_record.hpp"

#include <limits>
#include <stdexcept>
#include <string>

namespace veridem {

template <class T> class AnySimulation {
 public:
  virtual ~AnySimulation() = default;
  virtual void step() = 0;
  virtual void set_strain_rate(const Vec3<T>& rate) = 0;
  virtual const System<T>& system() const = 0;
  virtual const T& dt() const = 0;
  virtual Snapshot<T> snapshot() const = 0;
  virtual ForceBalance<T> force_balance() const = 0;
  // The run guard's findings (protocol/run_guard.hpp), empty when healthy.
  virtual std::string problem(bool scan_values) const = 0;
  // Both moduli routes at the current state (moduli/probe.hpp and
  // moduli/linear_response.hpp); the state itself is left as it is.
  virtual ProbeRecord<T> probe(const ProbeSettings<T>& settings) const = 0;
};

// The stages' view of a Simulation<Model, T>, which it refers to (and must outlive).
template <class Model, class T> class SimulationView final : public AnySimulation<T> {
 public:
  explicit SimulationView(Simulation<Model, T>& sim) : sim_(sim) {}
  void step() override;
  void set_strain_rate(const Vec3<T>& rate) override;
  const System<T>& system() const override;
  const T& dt() const override;
  Snapshot<T> snapshot() const override;
  ForceBalance<T> force_balance() const override;
  std::string problem(bool scan_values) const override;
  ProbeRecord<T> probe(const ProbeSettings<T>& settings) const override;

 private:
  Simulation<Model, T>& sim_;
};

// Outside the class, so that a file which sees an explicit instantiation
// declaration (protocol/compiled_models.hpp) does not compile them again.
template <class Model, class T> void SimulationView<Model, T>::step() { sim_.step(); }
template <class Model, class T> void SimulationView<Model, T>::set_strain_rate(const Vec3<T>& rate) {
  sim_.set_strain_rate(rate);
}
template <class Model, class T> const System<T>& SimulationView<Model, T>::system() const { return sim_.system(); }
template <class Model, class T> const T& SimulationView<Model, T>::dt() const { return sim_.dt(); }
template <class Model, class T> Snapshot<T> SimulationView<Model, T>::snapshot() const { return veridem::snapshot(sim_); }
template <class Model, class T> ForceBalance<T> SimulationView<Model, T>::force_balance() const {
  return veridem::force_balance(sim_);
}
template <class Model, class T> std::string SimulationView<Model, T>::problem(bool scan_values) const {
  return run_problem(sim_, scan_values);
}

template <class Model, class T> ProbeRecord<T> SimulationView<Model, T>::probe(const ProbeSettings<T>& settings) const {
  ProbeRecord<T> p{veridem::snapshot(sim_).strain_dev, {}, probe_moduli<Model>(sim_.system(), sim_.params(), sim_.dt(), settings),
                   {}, {}};
  Simulation<Model, T> base(p.result.base, sim_.params(), sim_.dt());
  p.base = veridem::snapshot(base);
  try {
    p.hessian = hessian_moduli<Model>(base.system(), base.cells(), base.params());
  } catch (const std::runtime_error& e) {  // a gas or a floppy network: no tangent moduli
    const T nan = std::numeric_limits<T>::quiet_NaN();
    p.hessian = {nan, nan, nan, nan};
    p.hessian_error = e.what();
  }
  return p;
}

}  // namespace veridem
