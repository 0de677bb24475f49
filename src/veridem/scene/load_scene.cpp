// TOML -> validated Scene.  Every error names the key and its line.
#include "veridem/contact/law_registry.hpp"
#include "veridem/contact/time_step.hpp"
#include "veridem/space/particles.hpp"
#include "veridem/scene/model_params.hpp"
#include "veridem/scene/nearest_name.hpp"
#include "veridem/scene/scene.hpp"

#include <toml++/toml.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <optional>
#include <sstream>
#include <type_traits>

namespace veridem {

std::string SourcePlace::str() const {
  return file + ":" + std::to_string(line) + ":" + std::to_string(column);
}

const EffectSpec* Scene::effect(const std::string& name) const {
  for (const auto& e : effects)
    if (e.name == name) return &e;
  return nullptr;
}

namespace {

struct Reader {
  std::string file;
  std::vector<std::string> lines;
  Precision precision = Precision::double_;  // the scene's, read before any number

  SourcePlace place(const toml::node& node) const {
    const auto& b = node.source().begin;
    return {file, static_cast<int>(b.line), static_cast<int>(b.column)};
  }

  [[noreturn]] void fail(const SourcePlace& where, const std::string& message) const {
    throw SceneError(where.str() + ": " + message);
  }
  [[noreturn]] void fail(const toml::node& node, const std::string& message) const { fail(place(node), message); }

  // Rejects keys of `table` that are not in `allowed`, suggesting the nearest.
  void only_keys(const toml::table& table, const std::string& where, std::span<const std::string_view> allowed) const {
    for (const auto& [key, value] : table) {
      if (std::find(allowed.begin(), allowed.end(), key.str()) != allowed.end()) continue;
      std::string message = "unknown key '" + std::string(key.str()) + "' in " + where;
      const std::string near = nearest_name(key.str(), allowed);
      if (!near.empty()) message += "; did you mean '" + near + "'?";
      fail(value, message);
    }
  }

  // The exact decimal text of a number node, read back from the source line.
  Number number(const toml::node& node, const std::string& key) const {
    const auto value = node.value<double>();
    if (!value || !(node.is_integer() || node.is_floating_point()))
      fail(node, "'" + key + "' must be a number");
    if (!std::isfinite(*value)) fail(node, "'" + key + "' must be finite");
    const SourcePlace where = place(node);
    const std::string& line = lines.at(where.line - 1);
    std::string token;
    for (std::size_t c = where.column - 1; c < line.size(); ++c) {
      const char ch = line[c];
      if (std::isdigit(static_cast<unsigned char>(ch)) || ch == '.' || ch == 'e' || ch == 'E' || ch == '+' || ch == '-')
        token += ch;
      else if (ch != '_')
        break;
    }
    errno = 0;
    const double parsed = token.empty() ? 0 : std::strtod(token.c_str(), nullptr);
    // toml++ rounds 1e-400 to 0 silently; the decimal text would later not read as a double
    if (errno == ERANGE)
      fail(where, "'" + key + "': " + token + " is outside the range of a double (magnitudes 2.2e-308 to 1.8e308, or 0)");
    // The wider precisions hold every double; float does not, and its reading
    // (from_decimal) would fail far from the scene.
    if (precision == Precision::single && !token.empty()) {
      errno = 0;
      std::strtof(token.c_str(), nullptr);
      if (errno == ERANGE)
        fail(where, "'" + key + "': " + token + " is outside the range of a float, the scene's precision (magnitudes 1.2e-38 to 3.4e38, or 0)");
    }
    if (token.empty() || parsed != *value) fail(where, "'" + key + "': write the number in plain decimal notation");
    return {token, *value, where};
  }

  Number required_number(const toml::table& t, const std::string& key, const std::string& where,
                         const SourcePlace& table_place) const {
    const toml::node* node = t.get(key);
    if (!node) fail(table_place, "missing key '" + key + "' in " + where);
    return number(*node, key);
  }

  std::string string(const toml::node& node, const std::string& key) const {
    const auto s = node.value<std::string>();
    if (!s || !node.is_string()) fail(node, "'" + key + "' must be a string");
    return *s;
  }

  const toml::table& table(const toml::node& node, const std::string& key) const {
    if (!node.is_table()) fail(node, "'" + key + "' must be a table");
    return *node.as_table();
  }
};

// Physical checks on numbers, each with a message that says what is wrong.
void require(const Reader& r, const Number& n, bool ok, const std::string& key, const std::string& what) {
  if (!ok) r.fail(n.where, "'" + key + "' = " + n.decimal + " is not physical: " + what);
}
void positive(const Reader& r, const Number& n, const std::string& key) { require(r, n, n.value > 0, key, "must be > 0"); }
void non_negative(const Reader& r, const Number& n, const std::string& key) {
  require(r, n, n.value >= 0, key, "must be >= 0");
}
void fraction(const Reader& r, const Number& n, const std::string& key) {
  require(r, n, n.value > 0 && n.value < 1, key, "a volume fraction must lie in (0, 1)");
}

constexpr std::string_view top_keys[] = {"seed",      "precision", "start",  "particles", "box",
                                         "effects",   "time_step", "probes", "stages",    "output",
                                         "integrator", "pair_search"};
constexpr std::string_view start_keys[] = {"file", "stage", "golden", "case"};
constexpr std::string_view probe_keys[] = {"amplitude", "unbalanced_force", "max_duration", "relaxation"};
constexpr std::string_view relaxation_methods[] = {"damped", "fire"};  // relax/relax_to_equilibrium.hpp
constexpr std::string_view particle_keys[] = {"count", "density", "radius", "list"};
constexpr std::string_view radius_keys[] = {"distribution", "mean", "width_ratio"};
constexpr std::string_view listed_particle_keys[] = {"position", "velocity", "radius"};
constexpr std::string_view box_keys[] = {"volume_fraction", "edges"};
constexpr std::string_view time_step_keys[] = {"seconds", "tc_divisor"};
constexpr std::string_view output_keys[] = {"file", "sample_every"};
constexpr std::string_view integrator_keys[] = {"scheme"};
constexpr std::string_view pair_search_keys[] = {"sort_every"};
void nonzero(const Reader& r, const Number& n, const std::string& key) { require(r, n, n.value != 0, key, "must not be 0"); }

// The node's integer, or none if it is not a TOML integer.  (toml++'s
// value<int64_t>() would also convert a float node, and a float beyond the
// int64 range is undefined behaviour there: found by fuzz_scene.)
std::optional<std::int64_t> integer_of(const toml::node& n) {
  return n.is_integer() ? n.value<std::int64_t>() : std::nullopt;
}

std::size_t positive_count(const Reader& r, const toml::node& n, const std::string& key) {
  const auto v = integer_of(n);
  if (!v || *v < 1) r.fail(n, "'" + key + "' must be an integer >= 1");
  return static_cast<std::size_t>(*v);
}

// A stage type's schema: its keys, whether each is required, its check, and
// where it goes in the stage's struct (scene/scene.hpp).
template <class S> struct StageKey {
  std::string_view name;
  bool required;
  void (*check)(const Reader&, const Number&, const std::string&);
  void (*set)(S&, const Number&);
};
template <class S> struct StageSchema;
template <> struct StageSchema<RandomiseStage> {
  static constexpr std::string_view type = "randomise";
  static constexpr StageKey<RandomiseStage> keys[] = {
      {"speed", true, positive, [](RandomiseStage& s, const Number& n) { s.speed = n; }},
      {"duration", true, positive, [](RandomiseStage& s, const Number& n) { s.duration = n; }}};
};
template <> struct StageSchema<CompressStage> {
  static constexpr std::string_view type = "compress";
  static constexpr StageKey<CompressStage> keys[] = {
      {"volume_fraction", true, fraction, [](CompressStage& s, const Number& n) { s.volume_fraction = n; }},
      {"strain_rate", true, positive, [](CompressStage& s, const Number& n) { s.strain_rate = n; }}};
};
template <> struct StageSchema<RelaxStage> {
  static constexpr std::string_view type = "relax";
  static constexpr StageKey<RelaxStage> keys[] = {
      {"max_duration", true, positive, [](RelaxStage& s, const Number& n) { s.max_duration = n; }},
      {"kinetic_to_elastic", false, positive, [](RelaxStage& s, const Number& n) { s.kinetic_to_elastic = n; }},
      {"unbalanced_force", false, positive, [](RelaxStage& s, const Number& n) { s.unbalanced_force = n; }}};
  static constexpr std::string_view count_key = "check_every";  // an integer, read apart
};
template <> struct StageSchema<ShearStage> {
  static constexpr std::string_view type = "shear";
  static constexpr StageKey<ShearStage> keys[] = {
      {"strain_rate", true, nonzero, [](ShearStage& s, const Number& n) { s.strain_rate = n; }},
      {"deviatoric_strain", true, positive, [](ShearStage& s, const Number& n) { s.deviatoric_strain = n; }},
      {"probe_every", false, positive, [](ShearStage& s, const Number& n) { s.probe_every = n; }}};
};
template <> struct StageSchema<RunStage> {
  static constexpr std::string_view type = "run";
  static constexpr StageKey<RunStage> keys[] = {
      {"duration", true, positive, [](RunStage& s, const Number& n) { s.duration = n; }}};
};

// The stage types in the order of StageSpec's alternatives.
constexpr std::string_view stage_types[] = {StageSchema<RandomiseStage>::type, StageSchema<CompressStage>::type,
                                            StageSchema<RelaxStage>::type, StageSchema<ShearStage>::type,
                                            StageSchema<RunStage>::type};

template <class S> S read_stage(const Reader& r, const toml::table& t, const toml::node& entry) {
  using Schema = StageSchema<S>;
  const std::string label(Schema::type);
  std::vector<std::string_view> allowed{"type"};
  for (const auto& k : Schema::keys) allowed.push_back(k.name);
  if constexpr (requires { Schema::count_key; }) allowed.push_back(Schema::count_key);
  r.only_keys(t, "a '" + label + "' stage", allowed);
  S stage{};
  for (const auto& k : Schema::keys) {
    const toml::node* v = t.get(k.name);
    if (!v) {
      if (k.required) r.fail(entry, "missing key '" + std::string(k.name) + "' in a '" + label + "' stage");
      continue;
    }
    const Number n = r.number(*v, std::string(k.name));
    k.check(r, n, std::string(k.name));
    k.set(stage, n);
  }
  if constexpr (requires { Schema::count_key; })
    if (const toml::node* v = t.get(Schema::count_key))
      stage.check_every = positive_count(r, *v, std::string(Schema::count_key));
  if constexpr (std::is_same_v<S, RelaxStage>)
    if (stage.unbalanced_force && stage.kinetic_to_elastic)
      r.fail(entry, "a 'relax' stage takes one of 'unbalanced_force' or 'kinetic_to_elastic', not both");
  return stage;
}

std::array<Number, 3> triple(const Reader& r, const toml::node& node, const std::string& key) {
  const toml::array* a = node.as_array();
  if (!a || a->size() != 3) r.fail(node, "'" + key + "' must be an array of 3 numbers");
  return {r.number((*a)[0], key), r.number((*a)[1], key), r.number((*a)[2], key)};
}

void read_particles(const Reader& r, const toml::table& t, const SourcePlace& at, Scene& scene) {
  r.only_keys(t, "[particles]", particle_keys);
  ParticleSpec& p = scene.particles;
  p.density = r.required_number(t, "density", "[particles]", at);
  positive(r, p.density, "density");
  const toml::node* count = t.get("count");
  const toml::node* list = t.get("list");
  if (!count == !list) r.fail(at, "[particles] needs exactly one of 'count' (with 'radius') or 'list'");
  if (count) {
    const auto n = integer_of(*count);
    if (!n || *n < 2) r.fail(*count, "'count' must be an integer >= 2");
    p.count = static_cast<std::size_t>(*n);
    const toml::node* radius = t.get("radius");
    if (!radius) r.fail(at, "missing key 'radius' in [particles] (a table: distribution, mean, width_ratio)");
    const toml::table& rt = r.table(*radius, "radius");
    r.only_keys(rt, "[particles.radius]", radius_keys);
    const toml::node* dist = rt.get("distribution");
    if (dist && r.string(*dist, "distribution") != "uniform")
      r.fail(*dist, "'distribution' must be \"uniform\" (the paper's size distribution)");
    RadiusDistribution d{r.required_number(rt, "mean", "[particles.radius]", r.place(*radius)),
                         r.required_number(rt, "width_ratio", "[particles.radius]", r.place(*radius))};
    positive(r, d.mean, "mean");
    require(r, d.width_ratio, d.width_ratio.value >= 1, "width_ratio", "w = r_max / r_min must be >= 1");
    p.radius = d;
  } else {
    if (t.get("radius")) r.fail(*t.get("radius"), "'radius' goes with 'count', not with 'list'");
    const toml::array* a = list->as_array();
    if (!a || !a->is_array_of_tables() || a->size() < 2)
      r.fail(*list, "'list' must be an array of at least 2 tables [[particles.list]]");
    for (const toml::node& entry : *a) {
      const toml::table& e = *entry.as_table();
      r.only_keys(e, "[[particles.list]]", listed_particle_keys);
      ExplicitParticle ep;
      const toml::node* pos = e.get("position");
      if (!pos) r.fail(entry, "missing key 'position' in [[particles.list]]");
      ep.position = triple(r, *pos, "position");
      if (const toml::node* vel = e.get("velocity")) ep.velocity = triple(r, *vel, "velocity");
      else ep.velocity = {Number{"0", 0, r.place(entry)}, Number{"0", 0, r.place(entry)}, Number{"0", 0, r.place(entry)}};
      ep.radius = r.required_number(e, "radius", "[[particles.list]]", r.place(entry));
      positive(r, ep.radius, "radius");
      p.list.push_back(ep);
    }
  }
}

void read_box(const Reader& r, const toml::table& t, const SourcePlace& at, Scene& scene) {
  r.only_keys(t, "[box]", box_keys);
  const toml::node* nu = t.get("volume_fraction");
  const toml::node* edges = t.get("edges");
  if (!nu == !edges) r.fail(at, "[box] needs exactly one of 'volume_fraction' (a cube) or 'edges'");
  if (nu) {
    scene.box.volume_fraction = r.number(*nu, "volume_fraction");
    fraction(r, *scene.box.volume_fraction, "volume_fraction");
  } else {
    scene.box.edges = triple(r, *edges, "edges");
    for (const Number& e : *scene.box.edges) positive(r, e, "edges");
  }
}

// The bound a parameter's declaration asks for (contact/effect.hpp).
void check_bound(const Reader& r, const Number& n, const ParameterSpec& spec) {
  const std::string key(spec.name);
  if (spec.bound == Bound::positive) positive(r, n, key);
  else non_negative(r, n, key);
}

// One [effects.<name>] table, read by the declaration of the effect of that
// name in the effect list (contact/effect_list.hpp); false if no effect has it.
bool read_listed_effect(const Reader& r, const std::string& name, const toml::node& value, Scene& scene) {
  bool known = false;
  [&]<class... Listed>(TypeList<Listed...>) {
    auto read = [&]<class Effect>() {
      if (known || name != Effect::name) return;
      known = true;
      const toml::table& params = r.table(value, name);
      const std::string where = "[effects." + name + "]";
      std::array<std::string_view, Effect::parameters.size()> allowed;
      std::transform(Effect::parameters.begin(), Effect::parameters.end(), allowed.begin(),
                     [](const ParameterSpec& p) { return p.name; });
      r.only_keys(params, where, allowed);
      EffectSpec spec{name, {}};
      for (const ParameterSpec& p : Effect::parameters) {
        const Number n = r.required_number(params, std::string(p.name), where, r.place(value));
        check_bound(r, n, p);
        spec.parameters[std::string(p.name)] = n;
      }
      scene.effects.push_back(spec);
    };
    (read.template operator()<Listed>(), ...);
  }(Effects{});
  return known;
}

void read_effects(const Reader& r, const toml::table& t, const SourcePlace& at, Scene& scene) {
  for (const auto& [key, value] : t) {
    const std::string name(key.str());
    if (name == "contact_end") {
      scene.contact_end = r.string(value, name);
      if (scene.contact_end != "overlap" && scene.contact_end != "force")
        r.fail(value, "'contact_end' must be \"overlap\" or \"force\"");
      continue;
    }
    if (!read_listed_effect(r, name, value, scene)) {
      std::vector<std::string_view> names(effect_names.begin(), effect_names.end());
      names.push_back("contact_end");
      std::string message = "unknown effect '" + name + "'";
      const std::string near = nearest_name(name, names);
      if (!near.empty()) message += "; did you mean '" + near + "'?";
      r.fail(value, message);
    }
  }
  std::vector<std::string> names;
  for (const auto& e : scene.effects) names.push_back(e.name);
  const ModelChoice choice = select_model(names, scene.contact_end);
  if (!choice.error.empty()) r.fail(at, "[effects]: " + choice.error);
  scene.model_index = choice.index;
}

void read_stages(const Reader& r, const toml::node& node, Scene& scene) {
  const toml::array* a = node.as_array();
  if (!a || !a->is_array_of_tables() || a->empty()) r.fail(node, "'stages' must be a list of tables [[stages]]");
  for (const toml::node& entry : *a) {
    const toml::table& t = *entry.as_table();
    const toml::node* type = t.get("type");
    if (!type) r.fail(entry, "a [[stages]] table needs 'type' (randomise, compress, relax, shear or run)");
    Stage stage{RunStage{}, r.string(*type, "type"), r.place(entry)};
    const auto found = std::find(std::begin(stage_types), std::end(stage_types), stage.label);
    if (found == std::end(stage_types)) {
      std::string message = "unknown stage type '" + stage.label + "'";
      const std::string near = nearest_name(stage.label, stage_types);
      if (!near.empty()) message += "; did you mean '" + near + "'?";
      r.fail(*type, message);
    }
    const std::size_t index = static_cast<std::size_t>(found - std::begin(stage_types));
    [&]<std::size_t... I>(std::index_sequence<I...>) {
      (void)((index == I ? (stage.spec = read_stage<std::variant_alternative_t<I, StageSpec>>(r, t, entry), true) : false) || ...);
    }(std::make_index_sequence<std::variant_size_v<StageSpec>>{});
    scene.stages.push_back(stage);
  }
}

std::string no_contact_time(std::string_view spring) {
  return "'tc_divisor': " + std::string(spring) + " has no overlap-independent contact time; give 'seconds'";
}

// The lightest pair sets the time scale (contact/time_step.hpp): checked here
// in double when the particles are in the scene, else when the run starts.
void read_time_step(const Reader& r, const toml::table& t, const SourcePlace& at, Scene& scene) {
  r.only_keys(t, "[time_step]", time_step_keys);
  const toml::node* seconds = t.get("seconds");
  const toml::node* divisor = t.get("tc_divisor");
  if (!seconds == !divisor) r.fail(at, "[time_step] needs exactly one of 'seconds' or 'tc_divisor' (dt = t_c / tc_divisor)");
  std::optional<double> dt_seconds, tc_divisor;
  if (seconds) {
    scene.time_step.seconds = r.number(*seconds, "seconds");
    positive(r, *scene.time_step.seconds, "seconds");
    dt_seconds = scene.time_step.seconds->value;
  } else {
    scene.time_step.tc_divisor = r.number(*divisor, "tc_divisor");
    positive(r, *scene.time_step.tc_divisor, "tc_divisor");
    tc_divisor = scene.time_step.tc_divisor->value;
  }
  const SourcePlace where = seconds ? r.place(*seconds) : r.place(*divisor);
  if (scene.start) {  // the particles are in the state file: checked when the run starts
    if (divisor) with_model(scene.model_index, [&]<class M>() {
        if (!M::contact_law::template constant_stiffness<double>(model_params<M, double>(scene).contact))
          r.fail(where, no_contact_time(M::contact_law::spring::name));
      });
    return;
  }
  double r_min = std::numeric_limits<double>::infinity();
  if (scene.particles.radius) r_min = scene.particles.radius->r_min<double>();
  for (const auto& p : scene.particles.list) r_min = std::min(r_min, p.radius.value);
  const double m_min = sphere_volume(r_min) * scene.particles.density.value;
  with_model(scene.model_index, [&]<class M>() {
    const TimeStep<double> step = resolve_time_step<typename M::contact_law>(dt_seconds, tc_divisor, m_min,
                                                                             model_params<M, double>(scene).contact);
    std::ostringstream m;
    switch (step.problem) {
      case TimeStepProblem::none: return;
      case TimeStepProblem::no_constant_stiffness:
        r.fail(where, no_contact_time(M::contact_law::spring::name));
      case TimeStepProblem::overdamped:
        r.fail(where, "'tc_divisor': the smallest pair is over-damped, so it has no contact time; give 'seconds'");
      case TimeStepProblem::unstable:
        m << "the time step " << step.dt << " s exceeds the stability limit 2/omega0 = " << *step.stability_limit
          << " s of the stiffest pair (two spheres of radius " << r_min << " m)";
        r.fail(where, m.str());
    }
  });
}

void read_start(const Reader& r, const toml::table& t, const SourcePlace& at, Scene& scene) {
  r.only_keys(t, "[start]", start_keys);
  const toml::node* file = t.get("file");
  const toml::node* golden = t.get("golden");
  if (!file == !golden)
    r.fail(at, "[start] needs exactly one of 'file' (a veridem run file with saved states) or 'golden' (a golden file, with 'case')");
  StartSpec start{"", "", "", "", at};
  if (file) {
    start.file = r.string(*file, "file");
    if (const toml::node* c = t.get("case")) r.fail(*c, "'case' goes with 'golden', not with 'file'");
    if (const toml::node* stage = t.get("stage")) start.stage = r.string(*stage, "stage");
  } else {
    start.golden = r.string(*golden, "golden");
    if (const toml::node* stage = t.get("stage")) r.fail(*stage, "'stage' goes with 'file', not with 'golden'");
    const toml::node* c = t.get("case");
    if (!c) r.fail(at, "missing key 'case' in [start]: the golden case whose initial state to start from");
    start.case_id = r.string(*c, "case");
  }
  scene.start = start;
}

void read_probes(const Reader& r, const toml::table& t, Scene& scene) {
  r.only_keys(t, "[probes]", probe_keys);
  auto read = [&](const char* key, Number& into) {
    if (const toml::node* n = t.get(key)) {
      into = r.number(*n, key);
      if (std::string(key) != "amplitude") positive(r, into, key);
      else require(r, into, into.value != 0 && std::abs(into.value) < 0.1, key, "the strain step must be nonzero and small (|e| < 0.1)");
    }
  };
  read("amplitude", scene.probes.amplitude);
  read("unbalanced_force", scene.probes.unbalanced_force);
  read("max_duration", scene.probes.max_duration);
  if (const toml::node* n = t.get("relaxation")) {
    const std::string name = r.string(*n, "relaxation");
    if (std::find(std::begin(relaxation_methods), std::end(relaxation_methods), name) == std::end(relaxation_methods)) {
      std::string message = "unknown 'relaxation' '" + name + "' in [probes] (damped, fire)";
      const std::string near = nearest_name(name, relaxation_methods);
      if (!near.empty()) message += "; did you mean '" + near + "'?";
      r.fail(*n, message);
    }
    scene.probes.relaxation = name;
  }
}

void read_integrator(const Reader& r, const toml::table& t, Scene& scene) {
  r.only_keys(t, "[integrator]", integrator_keys);
  if (const toml::node* n = t.get("scheme")) {
    const std::string name = r.string(*n, "scheme");
    const std::optional<Scheme> scheme = scheme_named(name);
    if (!scheme) {
      std::string message = "unknown 'scheme' '" + name + "' in [integrator] (velocity_verlet, rk4_events)";
      const std::string near = nearest_name(name, scheme_names);
      if (!near.empty()) message += "; did you mean '" + near + "'?";
      r.fail(*n, message);
    }
    scene.scheme = *scheme;
  }
}

// After [integrator]: sorting is for velocity Verlet only (its checkpoints
// keep the sort's step count; the event scheme keeps a contact set by slot).
void read_pair_search(const Reader& r, const toml::table& t, Scene& scene) {
  r.only_keys(t, "[pair_search]", pair_search_keys);
  if (const toml::node* n = t.get("sort_every")) {
    const auto v = integer_of(*n);
    if (!v || *v < 0) r.fail(*n, "'sort_every' must be a non-negative integer (steps between spatial sorts; 0: never)");
    if (*v > 0 && scene.scheme != Scheme::velocity_verlet)
      r.fail(*n, "'sort_every' in [pair_search] needs [integrator] scheme = \"velocity_verlet\": the event scheme keeps "
                 "its contacts by slot and does not sort");
    scene.sort_every = static_cast<std::size_t>(*v);
  }
}

void read_output(const Reader& r, const toml::table& t, Scene& scene) {
  r.only_keys(t, "[output]", output_keys);
  if (const toml::node* f = t.get("file")) scene.output.file = r.string(*f, "file");
  if (const toml::node* n = t.get("sample_every")) {
    scene.output.sample_every = positive_count(r, *n, "sample_every");
  }
}

}  // namespace

Scene parse_scene(const std::string& text, const std::string& path) {
  Reader r{path, {}};
  std::istringstream split(text);
  for (std::string line; std::getline(split, line);) r.lines.push_back(line);
  toml::table root;
  try {
    root = toml::parse(text, path);
  } catch (const toml::parse_error& e) {
    const auto& b = e.source().begin;
    throw SceneError(path + ":" + std::to_string(b.line) + ":" + std::to_string(b.column) +
                     ": TOML syntax error: " + std::string(e.description()));
  }
  const SourcePlace top{path, 1, 1};
  r.only_keys(root, "the scene", top_keys);
  Scene scene;
  scene.path = path;
  scene.source_text = text;
  if (const toml::node* seed = root.get("seed")) {
    const auto v = integer_of(*seed);
    if (!v || *v < 0) r.fail(*seed, "'seed' must be a non-negative integer");
    scene.seed = static_cast<std::uint64_t>(*v);
  }
  if (const toml::node* p = root.get("precision")) {
    const std::string name = r.string(*p, "precision");
    const auto found = std::find(std::begin(precision_names), std::end(precision_names), name);
    if (found == std::end(precision_names)) {
      std::string message = "unknown precision '" + name + "' (float, double, long_double, float128, bin50)";
      const std::string near = nearest_name(name, precision_names);
      if (!near.empty()) message += "; did you mean '" + near + "'?";
      r.fail(*p, message);
    }
    scene.precision = static_cast<Precision>(found - std::begin(precision_names));
    r.precision = scene.precision;
  }
  auto section = [&](const char* key) -> const toml::table& {
    const toml::node* n = root.get(key);
    if (!n) r.fail(top, std::string("missing section [") + key + "]");
    return r.table(*n, key);
  };
  if (const toml::node* start = root.get("start")) {
    read_start(r, r.table(*start, "start"), r.place(*start), scene);
    for (const char* key : {"particles", "box"})
      if (const toml::node* n = root.get(key))
        r.fail(*n, std::string("[") + key + "] cannot be given with [start]: the particles and box come from the state file");
  } else {
    const toml::table& particles = section("particles");  // before place(): a missing section is an error, not a null
    read_particles(r, particles, r.place(*root.get("particles")), scene);
    const toml::table& box = section("box");
    read_box(r, box, r.place(*root.get("box")), scene);
  }
  const toml::table& effects = section("effects");
  read_effects(r, effects, r.place(*root.get("effects")), scene);
  if (scene.start && !scene.start->golden.empty() && !root.get("time_step"))
    r.fail(top, "missing section [time_step]: a scene starting from a golden case needs it (the case has no dt)");
  if (!scene.start || root.get("time_step"))
    read_time_step(r, section("time_step"), r.place(*root.get("time_step")), scene);
  if (const toml::node* probes = root.get("probes")) read_probes(r, r.table(*probes, "probes"), scene);
  if (const toml::node* integrator = root.get("integrator")) read_integrator(r, r.table(*integrator, "integrator"), scene);
  if (const toml::node* search = root.get("pair_search")) read_pair_search(r, r.table(*search, "pair_search"), scene);
  const toml::node* stages = root.get("stages");
  if (!stages) r.fail(top, "missing [[stages]]: a scene needs at least one stage");
  read_stages(r, *stages, scene);
  if (const toml::node* out = root.get("output")) read_output(r, r.table(*out, "output"), scene);
  if (scene.start) {
    for (const Stage& st : scene.stages)
      if (st.as<RandomiseStage>()) r.fail(st.where, "a scene with [start] cannot randomise: it continues a saved state");
    return scene;
  }
  const bool placed = !scene.particles.list.empty();
  const bool randomised = scene.stages.front().as<RandomiseStage>() != nullptr;
  if (!placed && !randomised)
    r.fail(scene.stages.front().where, "particles given by 'count' need a first stage of type 'randomise' to place them");
  if (placed && !scene.box.edges)
    r.fail(r.place(*root.get("box")), "particles given by 'list' need explicit [box] 'edges'");
  return scene;
}

Scene load_scene(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw SceneError(path + ": cannot open the scene file");
  std::ostringstream text;
  text << in.rdbuf();
  return parse_scene(text.str(), path);
}

}  // namespace veridem
