// The models that tests, benchmarks and the golden generator use by name,
// compiled once per precision in app/run_<precision>.cpp (with the rest of
// the library) instead of once in every file that uses them
// (docs/building.md, "Why the build is slow, and what keeps it in check").  A file that includes this header gets
// explicit instantiation declarations: it calls these functions and classes,
// but the compiler neither instantiates nor optimises their bodies there.
// A file that uses another model, or does not include this header, compiles
// its own copy as before: the result is the same, only the build is slower.
#pragma once

#include "veridem/contact/effects/background_dissipation.hpp"
#include "veridem/contact/effects/hertz_spring.hpp"
#include "veridem/contact/effects/linear_spring.hpp"
#include "veridem/contact/effects/normal_dashpot.hpp"
#include "veridem/contact/model.hpp"
#include "veridem/contact/model_parameters.hpp"
#include "veridem/moduli/linear_response.hpp"
#include "veridem/moduli/probe.hpp"
#include "veridem/observables/snapshot.hpp"
#include "veridem/protocol/collision.hpp"
#include "veridem/protocol/stages.hpp"

namespace veridem {

using SpringModel = Model<ContactLaw<EndAtZeroOverlap, LinearSpring>>;
using SpringBackgroundModel = Model<ContactLaw<EndAtZeroOverlap, LinearSpring>, BackgroundDissipation>;
using SpringDashpotModel = Model<ContactLaw<EndAtZeroOverlap, LinearSpring, NormalDashpot>>;
using SpringDashpotForceEndModel = Model<ContactLaw<EndAtZeroForce, LinearSpring, NormalDashpot>>;
using PaperModel = Model<ContactLaw<EndAtZeroOverlap, LinearSpring, NormalDashpot>, BackgroundDissipation>;
using HertzModel = Model<ContactLaw<EndAtZeroOverlap, HertzSpring>>;
// Named for the two-sphere collisions (app/collide_impl.hpp, the golden
// collisions), which use it with the above, but not compiled here.
using PaperForceEndModel = Model<ContactLaw<EndAtZeroForce, LinearSpring, NormalDashpot>, BackgroundDissipation>;

// `how` is `extern` (a declaration, in this header) or empty (the
// definition, in app/run_<precision>.cpp).
#define VERIDEM_MODEL_INSTANCES(how, M, T)                                                                             \
  how template class Simulation<M, T>;                                                                                 \
  how template class SimulationView<M, T>;                                                                             \
  how template Snapshot<T> snapshot<M, T>(const Simulation<M, T>&);                                                    \
  how template ForceBalance<T> force_balance<M, T>(const Simulation<M, T>&);                                           \
  how template RelaxationOutcome relax_to_equilibrium<M, T>(Simulation<M, T>&, const EquilibriumCriterion<T>&);        \
  how template ProbeResult<T> probe_moduli<M, T>(const System<T>&, const typename M::template Params<T>&, const T&,     \
                                                 const ProbeSettings<T>&);                                             \
  how template LinearResponse<T> linear_response<M, T>(const System<T>&, const CellList<T>&,                           \
                                                       const typename M::template Params<T>&, bool);                   \
  how template Moduli<T> hessian_moduli<M, T>(const System<T>&, const CellList<T>&, const typename M::template Params<T>&); \
  how template ContactNetwork<T> contact_network<M, T>(const System<T>&, const CellList<T>&,                           \
                                                       const typename M::template Params<T>&);                         \
  how template typename M::template Params<T> make_params<M, T>(const T&, const T&, const T&);                          \
  how template CollisionMeasurement<T> measure_collision<M, T>(const CollisionSetup<T>&,                               \
                                                               const typename M::template Params<T>&, const T&);       \
  how template CollisionMeasurement<T> measure_collision_by_events<M, T>(const CollisionSetup<T>&,                     \
                                                                         const typename M::template Params<T>&, const T&);

#define VERIDEM_MODELS_IN(how, T)                             \
  VERIDEM_MODEL_INSTANCES(how, SpringModel, T)                \
  VERIDEM_MODEL_INSTANCES(how, SpringBackgroundModel, T)      \
  VERIDEM_MODEL_INSTANCES(how, SpringDashpotModel, T)         \
  VERIDEM_MODEL_INSTANCES(how, SpringDashpotForceEndModel, T) \
  VERIDEM_MODEL_INSTANCES(how, PaperModel, T)                 \
  VERIDEM_MODEL_INSTANCES(how, HertzModel, T)

VERIDEM_FOR_EACH_PRECISION(VERIDEM_MODELS_IN, extern)

}  // namespace veridem
