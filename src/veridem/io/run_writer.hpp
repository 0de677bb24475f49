// Writes a run's HDF5 file (layout in docs/output-format.md): the scene
// text, the run's metadata, and per stage the sampled time series and the
// final state (exact in any precision, io/exact_values.hpp).
#pragma once

#include "veridem/io/exact_values.hpp"
#include "veridem/observables/snapshot_fields.hpp"
#include "veridem/records/stage_record.hpp"
#include "veridem/scene/scene.hpp"
#include "veridem/version.hpp"

#include <array>

namespace veridem {

namespace detail {
// One double per component, flattened in row-major order.
inline void append_components(std::vector<double>& out, std::size_t x) { out.push_back(double(x)); }
template <class T> void append_components(std::vector<double>& out, const T& x) { out.push_back(static_cast<double>(x)); }
template <class T, int R, int C> void append_components(std::vector<double>& out, const Eigen::Matrix<T, R, C>& x) {
  for (int a = 0; a < R; ++a)
    for (int b = 0; b < C; ++b) out.push_back(static_cast<double>(x(a, b)));
}
inline std::vector<std::size_t> field_shape(std::size_t n, std::size_t components) {
  if (components == 1) return {n};
  if (components == 3) return {n, 3};
  return {n, 3, 3};
}

// The time series of a stage, one dataset per field of the snapshot table
// (observables/snapshot_fields.hpp).
template <class T> void write_series(const h5::Node& g, const std::vector<Snapshot<T>>& series) {
  for_each_snapshot_field([&](const SnapshotField& field, auto get) {
    std::vector<double> v;
    for (const auto& s : series) append_components(v, get(s));
    const std::size_t components = series.empty() ? 1 : v.size() / series.size();
    g.dataset(std::string(field.name), v, field_shape(series.size(), components))
        .attribute("units", std::string(field.units));
  });
}
}  // namespace detail

// The particles in their slots' order, and the box and time.
template <class T> void write_state_as_stored(const h5::Node& g, const System<T>& s) {
  const std::size_t n = s.particles.size();
  write_exact(g, "position", flatten(s.particles.position), {n, 3});
  write_exact(g, "velocity", flatten(s.particles.velocity), {n, 3});
  write_exact(g, "radius", s.particles.radius, {n});
  write_exact(g, "mass", s.particles.mass, {n});
  const auto& b = s.box;
  write_exact(g, "box_reference_edges", std::vector<T>{b.reference_edges.x(), b.reference_edges.y(), b.reference_edges.z()}, {3});
  write_exact(g, "box_strain", std::vector<T>{b.strain.x(), b.strain.y(), b.strain.z()}, {3});
  write_exact(g, "time", std::vector<T>{s.time}, {});
}

// A state as every reader expects it: the particles listed by id, whether
// or not the run sorted them in space (partition/spatial_sort.hpp).
template <class T> void write_state(const h5::Node& g, const System<T>& s) {
  if (s.particles.id.empty()) write_state_as_stored(g, s);
  else write_state_as_stored(g, in_id_order(s));
}

// The observables of a probe's base state that the probe table stores
// (io/run_reader.hpp reads them back through the same table).
template <class T> struct ProbeBaseField {
  const char* name;
  const char* units;
  T Snapshot<T>::*member;
};
template <class T> std::array<ProbeBaseField<T>, 9> probe_base_fields() {
  return {{{"pressure", "Pa", &Snapshot<T>::pressure},
           {"stress_dev", "Pa", &Snapshot<T>::stress_dev},
           {"stress_dev_signed", "Pa", &Snapshot<T>::stress_dev_signed},
           {"fabric_v", "1", &Snapshot<T>::fabric_v},
           {"fabric_dev", "1", &Snapshot<T>::fabric_dev},
           {"fabric_dev_signed", "1", &Snapshot<T>::fabric_dev_signed},
           {"coordination", "1", &Snapshot<T>::coordination},
           {"coordination_nonrattler", "1", &Snapshot<T>::coordination_nonrattler},
           {"volume_fraction", "1", &Snapshot<T>::volume_fraction}}};
}

// The probes of a shear stage: one row per probe (docs/output-format.md).
template <class T> void write_probes(const h5::Node& g, const std::vector<ProbeRecord<T>>& probes) {
  const std::size_t n = probes.size();
  auto column = [&](const char* name, std::size_t width, auto get, const char* units) {
    std::vector<double> v;
    for (const auto& p : probes)
      for (std::size_t k = 0; k < width; ++k) v.push_back(static_cast<double>(get(p, k)));
    h5::Node d = g.dataset(name, v, width == 1 ? std::vector<std::size_t>{n} : std::vector<std::size_t>{n, width});
    d.attribute("units", units);
    return d;
  };
  auto moduli = [](const Moduli<T>& m, std::size_t k) { return k == 0 ? m.B : k == 1 ? m.A1 : k == 2 ? m.A2 : m.G; };
  column("strain_dev", 1, [](const auto& p, std::size_t) { return p.strain_dev; }, "1");
  column("moduli", 4, [&](const auto& p, std::size_t k) { return moduli(p.result.moduli, k); }, "Pa")
      .attribute("columns", "B, A1, A2, G (eq. 3; divide by k_star for the paper's units)");
  column("moduli_hessian", 4, [&](const auto& p, std::size_t k) { return moduli(p.hessian, k); }, "Pa")
      .attribute("columns", "B, A1, A2, G of the relaxed base state by the Hessian route; NaN: no rigid network");
  for (const ProbeBaseField<T>& field : probe_base_fields<T>())
    column(field.name, 1, [&](const auto& p, std::size_t) { return p.base.*field.member; }, field.units);
  column("contacts_opened", 2, [](const auto& p, std::size_t k) { return double(p.result.modes[k].opened); }, "1");
  column("contacts_closed", 2, [](const auto& p, std::size_t k) { return double(p.result.modes[k].closed); }, "1");
  column("relaxed", 1, [](const auto& p, std::size_t) { return double(p.result.relaxed()); }, "1");
  column("relaxation_steps", 3, [](const auto& p, std::size_t k) {
    return double(k == 0 ? p.result.base_relaxation.steps : p.result.modes[k - 1].relaxation.steps);
  }, "1").attribute("columns", "base, volumetric, deviatoric");
  const h5::Node states = g.group("base_states");
  for (std::size_t k = 0; k < n; ++k) {
    const h5::Node state = states.group(std::to_string(k));
    write_state(state, probes[k].result.base);
    if (!probes[k].hessian_error.empty()) state.attribute("hessian_error", probes[k].hessian_error);
  }
}

// One stage's record in its group (read back by io/run_reader.hpp).
template <class T> void write_stage_record(const h5::Node& g, const StageRecord<T>& r) {
  g.attribute("outcome", r.outcome);
  g.attribute("steps", std::vector<long long>{static_cast<long long>(r.steps)});
  detail::write_series(g.group("series"), r.series);
  write_state(g.group("state"), r.final_state);
  if (!r.probes.empty()) write_probes(g.group("probes"), r.probes);
}

// The contents of a run file below `root`; `fault`: why the run stopped, for
// the dump of a run its guard stopped (protocol/run_guard.hpp), written as
// the root attribute "fault" if given.
template <class T>
void write_run_contents(const h5::Node& root, const Scene& scene, const std::vector<StageRecord<T>>& records, const T& dt,
                        const T& k_star, const std::string& fault) {
  root.attribute("format", "veridem-run");
  root.attribute("format_version", std::vector<long long>{0, 1});
  root.attribute("generator", version_string());
  root.attribute("precision", std::string(precision_name<T>()));
  root.attribute("seed", std::to_string(scene.seed));
  root.attribute("contact_end", scene.contact_end);
  root.attribute("units", "SI (m, kg, s); stress compression positive");
  root.attribute("dt", to_decimal(dt));
  root.attribute("k_star", static_cast<double>(k_star));
  root.string("scene", scene.source_text);
  if (!fault.empty()) root.attribute("fault", fault);
  const h5::Node stages = root.group("stages");
  for (const auto& r : records) write_stage_record(stages.group(r.name), r);
}

// A run file at `path`, written whole or not at all (io/h5_file.hpp).
template <class T>
void write_run(const std::string& path, const Scene& scene, const std::vector<StageRecord<T>>& records, const T& dt,
               const T& k_star, const std::string& fault = "") {
  h5::OutputFile file(path);
  write_run_contents(file.root(), scene, records, dt, k_star, fault);
  file.commit();
}

// Compiled once per precision, in app/model_free_<precision>.cpp (docs/building.md).
#define VERIDEM_WRITE_RUN(how, T) \
  how template void write_run<T>(const std::string&, const Scene&, const std::vector<StageRecord<T>>&, const T&, const T&, \
                                 const std::string&);
VERIDEM_FOR_EACH_PRECISION(VERIDEM_WRITE_RUN, extern)

}  // namespace veridem
