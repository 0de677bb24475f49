// Scene -> LAMMPS deck (export/lammps_deck.hpp; the mapping and the known
// differences are in docs/lammps.md).
#include "veridem/export/lammps_deck.hpp"

#include "veridem/contact/effects/background_dissipation.hpp"
#include "veridem/contact/effects/hertz_spring.hpp"
#include "veridem/contact/effects/linear_spring.hpp"
#include "veridem/contact/effects/normal_dashpot.hpp"
#include "veridem/protocol/stage_schedule.hpp"
#include "veridem/protocol/starting_point.hpp"
#include "veridem/version.hpp"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace veridem {
namespace {

// 17 significant digits read back as the same double: every value in the deck
// (LAMMPS parses numbers with strtod).
std::string exact(double x) {
  char text[32];
  std::snprintf(text, sizeof text, "%.17g", x);
  return text;
}

// A JSON string literal.
std::string quoted(const std::string& text) {
  std::string out = "\"";
  for (const char c : text) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

// One stage as LAMMPS runs it: a fixed or deforming box for a number of steps.
struct LammpsStage {
  std::string name;  // veridem's stage name, "2_compress"
  std::string kind;  // "run" (also a randomise stage: its gas is in the data file), "compress", "shear"
  StageSchedule<double> schedule;
  std::string dump() const { return name + ".dump"; }
};

// A parameter of Effect by its scene key; a key the effect does not declare
// (its `parameters`, contact/effects/) does not compile.
template <class Effect> struct ParameterOf {
  std::string_view key;
  consteval ParameterOf(const char* name) : key(name) {
    if (std::none_of(Effect::parameters.begin(), Effect::parameters.end(),
                     [&](const ParameterSpec& p) { return p.name == key; }))
      throw "not a parameter of this effect";
  }
};

// The scene's entry for Effect, or nullptr when the scene does not name it.
template <class Effect> const EffectSpec* effect_of(const Scene& scene) { return scene.effect(std::string(Effect::name)); }

template <class Effect> bool has(const Scene& scene) { return effect_of<Effect>(scene) != nullptr; }

// The value, 0 when the scene does not name the effect.
template <class Effect> double parameter(const Scene& scene, ParameterOf<Effect> p) {
  const EffectSpec* e = effect_of<Effect>(scene);
  return e ? e->parameters.at(std::string(p.key)).template as<double>() : 0.0;
}

// The scene's exact decimal text, "0" when the scene does not name the effect.
template <class Effect> std::string parameter_text(const Scene& scene, ParameterOf<Effect> p) {
  const EffectSpec* e = effect_of<Effect>(scene);
  return e ? e->parameters.at(std::string(p.key)).decimal : "0";
}

// The effects the deck maps (input_deck); a scene naming any other effect is
// refused rather than exported without it.
template <class... Mapped> bool is_mapped(const std::string& name, TypeList<Mapped...>) {
  return ((name == Mapped::name) || ...);
}
using MappedEffects = TypeList<LinearSpring, HertzSpring, NormalDashpot, BackgroundDissipation>;

void refuse_unexportable(const Scene& scene) {
  for (const EffectSpec& e : scene.effects)
    if (!is_mapped(e.name, MappedEffects{}))
      throw ExportRefused("the effect '" + e.name + "' has no LAMMPS equivalent in the export (export/lammps_deck.cpp, "
                          "MappedEffects; docs/lammps.md)");
  if (!has<LinearSpring>(scene) && !has<HertzSpring>(scene))
    throw ExportRefused("the export writes LAMMPS's linear or Hertzian spring (pair granular hooke or hertz), and this "
                        "scene has neither '" + std::string(LinearSpring::name) + "' nor '" + std::string(HertzSpring::name) + "'");
  for (std::size_t i = 0; i < scene.stages.size(); ++i) {
    const Stage& st = scene.stages[i];
    const std::string name = "stage " + std::to_string(i + 1) + " (" + st.label + ", " + st.where.str() + ")";
    if (st.as<RelaxStage>())
      throw ExportRefused(name + " has no LAMMPS equivalent: it ends when veridem's equilibrium criterion is met "
                                 "(docs/model.md, \"Relaxation\"), after a number of steps known only by running it");
    if (const auto* shear = st.as<ShearStage>(); shear && shear->probe_every)
      throw ExportRefused(name + " probes the moduli (probe_every), which needs veridem's relaxation and strain "
                                 "steps; LAMMPS has no equivalent");
  }
}

// veridem's step counts and rates (protocol/stage_schedule.hpp); a compress
// stage starts from the volume fraction the earlier stages leave, so the box
// strain follows it as velocity_verlet.hpp computes it (from the step count).
std::vector<LammpsStage> lammps_stages(const Scene& scene, const System<double>& start, double dt) {
  PeriodicBox<double> box = start.box;
  double solid = 0;
  for (const double& r : start.particles.radius) solid += sphere_volume(r);
  std::vector<LammpsStage> stages;
  for (std::size_t i = 0; i < scene.stages.size(); ++i) {
    const Stage& st = scene.stages[i];
    LammpsStage s{std::to_string(i + 1) + "_" + st.label, "run", {}};
    if (const auto* r = st.as<RandomiseStage>()) s.schedule = fixed_box_schedule(r->duration.as<double>(), dt);
    if (const auto* r = st.as<RunStage>()) s.schedule = fixed_box_schedule(r->duration.as<double>(), dt);
    if (const auto* c = st.as<CompressStage>()) {
      s.kind = "compress";
      s.schedule = compress_schedule(solid / box.volume(), c->volume_fraction.as<double>(), c->strain_rate.as<double>(), dt);
    }
    if (const auto* sh = st.as<ShearStage>()) {
      s.kind = "shear";
      s.schedule = shear_schedule(sh->strain_rate.as<double>(), sh->deviatoric_strain.as<double>(), dt);
    }  // relax stages are refused before
    if (!s.schedule.strain_rate.isZero())
      box.strain = strain_after_steps(box.strain, s.schedule.strain_rate, s.schedule.steps, dt);
    stages.push_back(s);
  }
  return stages;
}

std::string data_file(const Scene& scene, const System<double>& s) {
  const Particles<double>& p = s.particles;
  const Vec3<double> L = s.box.edges();
  std::ostringstream out;
  out << "veridem export lammps: the initial state of " << scene.path << "\n\n"
      << p.size() << " atoms\n1 atom types\n\n";
  const char* axes[] = {"x", "y", "z"};
  for (int d = 0; d < 3; ++d) out << "0 " << exact(L[d]) << " " << axes[d] << "lo " << axes[d] << "hi\n";
  // density: only nominal; in.lammps sets veridem's exact masses from masses.txt
  out << "\nAtoms # sphere\n\n";
  for (std::size_t i = 0; i < p.size(); ++i)
    out << i + 1 << " 1 " << exact(2 * p.radius[i]) << " " << exact(p.mass[i] / sphere_volume(p.radius[i])) << " "
        << exact(p.position[i].x()) << " " << exact(p.position[i].y()) << " " << exact(p.position[i].z()) << "\n";
  out << "\nVelocities\n\n";
  for (std::size_t i = 0; i < p.size(); ++i)
    out << i + 1 << " " << exact(p.velocity[i].x()) << " " << exact(p.velocity[i].y()) << " "
        << exact(p.velocity[i].z()) << " 0 0 0\n";
  return out.str();
}

std::string masses_file(const Particles<double>& p) {
  std::ostringstream out;
  out << "# veridem's masses m = (4/3) pi r^3 rho, one line per atom: id mass [kg]\n" << p.size() << "\n";
  for (std::size_t i = 0; i < p.size(); ++i) out << i + 1 << " " << exact(p.mass[i]) << "\n";
  return out.str();
}

std::string input_deck(const Scene& scene, const System<double>& s, double dt, const std::vector<LammpsStage>& stages) {
  const double r_max = s.particles.largest_radius();
  const double r_min = s.particles.smallest_radius();
  const std::size_t every = scene.output.sample_every;
  std::ostringstream in;
  in << "# veridem export lammps " << scene.path << "\n# by " << version_string()
     << "; docs/lammps.md explains the mapping and where LAMMPS's conventions differ from veridem's.\n"
     << "# Runs unchanged in serial (lmp -in in.lammps) and in parallel (mpirun -np 2 lmp -in in.lammps).\n\n"
     << "units si\natom_style sphere\ndimension 3\nboundary p p p\n"
     << "newton off\ncomm_modify vel yes   # the dashpot needs the ghost atoms' velocities\n"
     << "atom_modify map yes   # masses.txt is read by atom id\nread_data data.lammps\n"
     << "variable mass atomfile masses.txt\nset group all mass v_mass\n\n";
  // Frictionless linear spring-dashpot: f_n = k delta + gamma d(delta)/dt,
  // gamma not mass-scaled (damping velocity); no tangential force.  The
  // Hertzian spring is LAMMPS's hertz model, f_n = k_N sqrt(R*) delta^(3/2)
  // (docs/lammps.md), so k_N = (4/3) E*.
  const bool hertz = has<HertzSpring>(scene);
  in << "pair_style granular\npair_coeff * * "
     << (hertz ? "hertz " + exact(4 * parameter<HertzSpring>(scene, "effective_modulus") / 3)
               : "hooke " + parameter_text<LinearSpring>(scene, "k"))
     << " " << parameter_text<NormalDashpot>(scene, "gamma") << " tangential linear_nohistory 0 0 damping velocity"
     << (scene.contact_end == "force" ? " limit_damping   # contact_end = force: f_n = max(0, k delta + gamma d(delta)/dt)"
                                      : "   # contact_end = overlap: the force may turn tensile while delta > 0")
     << "\n";
  // Neighbour lists rebuilt whenever a sphere moved half the skin; the
  // largest contact distance is 2 r_max.
  in << "neighbor " << exact(r_min / 2) << " bin\nneigh_modify delay 0 every 1 check yes\n"
     << "# (largest contact distance 2 r_max = " << exact(2 * r_max) << " m)\n"
     << "timestep " << exact(dt) << "\n\n";
  in << "fix contact_force all store/force   # the contact force alone, before fix viscous adds its drag\n"
     << "fix integrate all nve   # velocity Verlet; forces see the half-step velocity\n";
  if (has<BackgroundDissipation>(scene))
    in << "fix background all viscous " << parameter_text<BackgroundDissipation>(scene, "gamma_b") << "\n";
  in << "compute ke all ke\ncompute virial all pressure NULL virial   # (1/V) sum l f, compression positive\n"
     << "compute contacts all contact/atom\n"
     << "thermo_style custom step c_ke c_virial[1] c_virial[2] c_virial[3] c_virial[4] c_virial[5] c_virial[6]\n"
     << "thermo_modify format float %.17g norm no\n";
  const std::string columns = "id radius mass x y z vx vy vz f_contact_force[1] f_contact_force[2] f_contact_force[3] c_contacts";
  for (std::size_t k = 0; k < stages.size(); ++k) {
    const LammpsStage& st = stages[k];
    const std::string n = std::to_string(st.schedule.steps), id = std::to_string(k + 1);
    // veridem samples a stage at its first step, every sample_every steps and at its last.
    in << "\n# stage " << st.name << ": " << st.kind << ", " << n << " steps\n"
       << "reset_timestep 0\nthermo " << every << "\n"
       << "variable after_" << id << " equal \"(floor(step/" << every << ")+1)*" << every << "\"\n"
       << "variable sample_" << id << " equal \"(step<" << n << ")*((v_after_" << id << "<" << n << ")*v_after_" << id
       << "+(v_after_" << id << ">=" << n << ")*" << n << ")+(step>=" << n << ")*(step+1)\"\n"
       << "dump stage_" << id << " all custom 1 " << st.dump() << " " << columns << "\n"
       << "dump_modify stage_" << id << " sort id format float %.17g every v_sample_" << id << " first yes\n";
    const Vec3<double>& rate = st.schedule.strain_rate;
    if (!rate.isZero()) {
      in << "fix deform_" << id << " all deform 1";
      const char* axes[] = {"x", "y", "z"};
      for (int d = 0; d < 3; ++d)
        if (rate[d] != 0) in << " " << axes[d] << " trate " << exact(rate[d]);
      in << " remap x   # veridem's true strain rate per second, exactly\n";
    }
    in << "run " << n << "\n";
    if (!rate.isZero()) in << "unfix deform_" << id << "\n";
    in << "undump stage_" << id << "\n";
  }
  return in.str();
}

std::string json_file(const Scene& scene, const System<double>& s, double dt, double k_star,
                      const std::vector<LammpsStage>& stages) {
  std::ostringstream j;
  j << "{\n  \"format\": \"veridem-lammps-export\",\n  \"scene\": " << quoted(scene.path) << ",\n"
    << "  \"generator\": " << quoted(version_string()) << ",\n"
    << "  \"particles\": " << s.particles.size() << ",\n  \"dt\": " << exact(dt) << ",\n"
    << "  \"k\": " << exact(parameter<LinearSpring>(scene, "k")) << ",\n"
    << "  \"effective_modulus\": " << exact(parameter<HertzSpring>(scene, "effective_modulus")) << ",\n"
    << "  \"gamma\": " << exact(parameter<NormalDashpot>(scene, "gamma")) << ",\n"
    << "  \"gamma_b\": " << exact(parameter<BackgroundDissipation>(scene, "gamma_b")) << ",\n"
    << "  \"contact_end\": \"" << scene.contact_end << "\",\n  \"k_star\": " << exact(k_star) << ",\n"
    << "  \"sample_every\": " << scene.output.sample_every << ",\n  \"log\": \"log.lammps\",\n"
    << "  \"thermo\": [\"step\", \"ke\", \"pxx\", \"pyy\", \"pzz\", \"pxy\", \"pxz\", \"pyz\"],\n"
    << "  \"dump_columns\": [\"id\", \"radius\", \"mass\", \"x\", \"y\", \"z\", \"vx\", \"vy\", \"vz\", \"fx\", \"fy\", \"fz\", "
       "\"contacts\"],\n  \"stages\": [";
  for (std::size_t k = 0; k < stages.size(); ++k) {
    const LammpsStage& st = stages[k];
    const Vec3<double>& r = st.schedule.strain_rate;
    j << (k ? "," : "") << "\n    {\"name\": \"" << st.name << "\", \"kind\": \"" << st.kind
      << "\", \"steps\": " << st.schedule.steps << ", \"strain_rate\": [" << exact(r.x()) << ", " << exact(r.y())
      << ", " << exact(r.z()) << "], \"dump\": \"" << st.dump() << "\"}";
  }
  j << "\n  ]\n}\n";
  return j.str();
}

}  // namespace

LammpsDeck lammps_deck(const Scene& scene) {
  refuse_unexportable(scene);
  const Start<double> start = starting_point<double>(scene);
  const std::vector<LammpsStage> stages = lammps_stages(scene, start.system, start.dt);
  return {input_deck(scene, start.system, start.dt, stages), data_file(scene, start.system),
          masses_file(start.system.particles), json_file(scene, start.system, start.dt, start.k_star, stages)};
}

void write_lammps_deck(const LammpsDeck& deck, const std::string& folder) {
  std::filesystem::create_directories(folder);
  const std::pair<const char*, const std::string*> files[] = {
      {"in.lammps", &deck.input}, {"data.lammps", &deck.data}, {"masses.txt", &deck.masses}, {"export.json", &deck.json}};
  for (const auto& [name, text] : files) {
    const std::filesystem::path path = std::filesystem::path(folder) / name;
    std::ofstream out(path);
    out << *text;
    if (!out) throw std::runtime_error("cannot write " + path.string());
  }
}

}  // namespace veridem
