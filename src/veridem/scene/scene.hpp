// A scene: everything a run needs, validated, independent of the precision.
// Numbers keep the exact decimal text of the file (so "0.1" reaches a quad
// run as 0.1, not as the double nearest to it) and where they were written.
// The TOML layout is documented in docs/scenes.md.
#pragma once

#include "veridem/precision.hpp"

#include <array>
#include <cstdint>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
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

enum class StageKind { randomise, compress, relax, shear, run };

struct Stage {
  StageKind kind;
  std::string label;  // "randomise", ... as written
  SourcePlace where;
  std::map<std::string, Number> values;  // the stage's keys (docs/scenes.md)
  const Number& at(const std::string& key) const { return values.at(key); }
  bool has(const std::string& key) const { return values.count(key) != 0; }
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
  std::string relaxation = "damped";          // "damped" or "fire" (protocol/relax_to_equilibrium.hpp)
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
  std::vector<Stage> stages;
  OutputSpec output;

  const EffectSpec* effect(const std::string& name) const;
};

// Parses and validates a scene; throws SceneError naming key and line.
Scene load_scene(const std::string& path);
Scene parse_scene(const std::string& text, const std::string& path_for_messages);

}  // namespace veridem
