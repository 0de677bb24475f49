// A scene: everything a run needs, validated, independent of the precision.
// Numbers keep the exact decimal text of the file (so "0.1" reaches a quad
// run as 0.1, not as the double nearest to it) and where they were written.
// The TOML layout is documented in docs/scenes.md.
#pragma once

#include "veridem/integrate/scheme.hpp"
#include "veridem/precision.hpp"

#include <array>
#include <cstdint>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <variant>
#include <vector>

namespace veridem {

struct SourcePlace {
  std::string file;
  int line = 0;
  int column = 0;
  std::string str() const;  // "file:line:column"
};

// A bad scene: the message names the key and the place.
class SceneError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct Number {
  std::string decimal;  // exact text, e.g. "1e-3"
  double value = 0;     // nearest double, for checks and messages
  SourcePlace where;
  template <class T> T as() const { return from_decimal<T>(decimal); }
};

struct RadiusDistribution {
  Number mean;         // <r> [m]
  Number width_ratio;  // w = r_max / r_min >= 1; radii uniform in [r_min, r_max]
  // r_min = 2 <r> / (1 + w), so that the mean of [r_min, w r_min] is <r>.
  template <class T> T r_min() const { return 2 * mean.as<T>() / (1 + width_ratio.as<T>()); }
};

struct ExplicitParticle {
  std::array<Number, 3> position;
  std::array<Number, 3> velocity;
  Number radius;
};

struct ParticleSpec {
  Number density;  // rho [kg/m^3]
  // Either a count with a radius distribution (random placement) ...
  std::size_t count = 0;
  std::optional<RadiusDistribution> radius;
  // ... or an explicit list.
  std::vector<ExplicitParticle> list;
};

struct BoxSpec {
  std::optional<Number> volume_fraction;     // initial, with a cubic box
  std::optional<std::array<Number, 3>> edges;  // explicit [m]
};

struct EffectSpec {
  std::string name;
  std::map<std::string, Number> parameters;
};

struct TimeStepSpec {
  std::optional<Number> seconds;
  std::optional<Number> tc_divisor;  // dt = t_c(smallest pair) / tc_divisor
};

// The stages (docs/scenes.md, "Stages"): one type each, parsed and checked
// once by scene/load_scene.cpp, run by protocol/stages.hpp.
struct RandomiseStage {
  Number speed;     // velocity components uniform in [-speed, speed] [m/s]
  Number duration;  // [s] in a fixed box
};
struct CompressStage {
  Number volume_fraction;  // the target
  Number strain_rate;      // > 0 [1/s]
};
struct RelaxStage {
  Number max_duration;                      // [s]
  std::optional<Number> unbalanced_force;   // tau (relax/relax_to_equilibrium.hpp); or else ...
  std::optional<Number> kinetic_to_elastic;  // ... E_kin <= this * E_el (default 1e-8)
  std::size_t check_every = 1000;           // steps between equilibrium checks (not tied to output)
};
struct ShearStage {
  Number strain_rate;                 // != 0 [1/s]; E_dot = strain_rate (1, 0, -1)
  Number deviatoric_strain;           // > 0, the growth of eps_dev
  std::optional<Number> probe_every;  // probe the moduli every this much eps_dev
};
struct RunStage {
  Number duration;  // [s] in a fixed box
};
using StageSpec = std::variant<RandomiseStage, CompressStage, RelaxStage, ShearStage, RunStage>;

struct Stage {
  StageSpec spec;
  std::string label;  // "randomise", ... as written
  SourcePlace where;
  template <class S> const S* as() const { return std::get_if<S>(&spec); }
};

// A scene may start from a state instead of [particles] and [box]: the
// state saved by an earlier run (file, stage), or the initial state of a
// golden case (golden, case_id; docs/golden-format.md).  Paths are relative
// to the working directory (as [output] file).
struct StartSpec {
  std::string file;     // a veridem run file
  std::string stage;    // its stage name, e.g. "9_compress"; empty: the last stage
  std::string golden;   // or: a veridem golden file ...
  std::string case_id;  // ... and the case whose input/particles/all state to start from
  SourcePlace where;
};

// How moduli are measured (moduli/probe.hpp): by shear stages with
// 'probe_every' and by `veridem moduli`.  Defaults in docs/scenes.md.
struct ProbeSpec {
  Number amplitude{"1e-6", 1e-6, {}};         // e, compression positive
  Number unbalanced_force{"1e-9", 1e-9, {}};  // relaxation criterion tau
  Number max_duration{"0.01", 0.01, {}};      // [s] per relaxation
  std::string relaxation = "damped";          // "damped" or "fire" (relax/relax_to_equilibrium.hpp)
};

struct OutputSpec {
  std::string file;            // may be empty: then only the printed summary
  std::size_t sample_every = 1000;  // steps between time-series samples
};

struct Scene {
  std::string path;
  std::string source_text;  // stored verbatim in every output file
  std::uint64_t seed = 1;
  Precision precision = Precision::double_;
  std::optional<StartSpec> start;  // set: no [particles] or [box]
  ParticleSpec particles;
  BoxSpec box;
  std::vector<EffectSpec> effects;
  std::string contact_end = "overlap";
  std::size_t model_index = 0;  // into Registry (contact/law_registry.hpp)
  TimeStepSpec time_step;  // with [start] and no [time_step]: the file's dt
  ProbeSpec probes;
  Scheme scheme = Scheme::velocity_verlet;  // [integrator] scheme
  std::size_t sort_every = 0;  // [pair_search]: steps between spatial sorts, 0 never (partition/spatial_sort.hpp)
  std::vector<Stage> stages;
  OutputSpec output;

  const EffectSpec* effect(const std::string& name) const;
};

// Parses and validates a scene; throws SceneError naming key and line.
Scene load_scene(const std::string& path);
Scene parse_scene(const std::string& text, const std::string& path_for_messages);

}  // namespace veridem
