// Reads a stage's record back from a run file or checkpoint (the inverse of
// io/run_writer.hpp): the sampled series, the probes, the outcome and the
// final state.  What the writer stores in double (series, probe columns)
// comes back as those doubles in T, so writing it again gives the same
// bits; states come back exactly (io/state_reader.hpp).  Only the fields
// the writer stores are restored: a probe's stress responses and the
// unbalanced force at the end of its relaxations are not.
#pragma once

#include "veridem/io/run_writer.hpp"
#include "veridem/io/state_reader.hpp"
#include "veridem/observables/snapshot_fields.hpp"
#include "veridem/records/stage_record.hpp"

namespace veridem {

namespace detail {
// `count` rows of `width` float64 values, or an error naming the dataset.
inline std::vector<double> rows(const h5::InputFile& file, const std::string& dataset, std::size_t count, std::size_t width) {
  h5::Array<double> a = file.read_float64(dataset);
  const std::vector<std::size_t> expected =
      width == 1 ? std::vector<std::size_t>{count} : std::vector<std::size_t>{count, width};
  if (a.shape != expected)
    throw std::runtime_error(file.path() + ": " + dataset + " has shape " + shape_text(a.shape) + ", expected " +
                             shape_text(expected));
  return std::move(a.values);
}

template <class T> void assign_components(T& to, const double* from) { to = T(*from); }
inline void assign_components(std::size_t& to, const double* from) { to = static_cast<std::size_t>(*from); }
template <class T, int R, int C> void assign_components(Eigen::Matrix<T, R, C>& to, const double* from) {
  for (int a = 0; a < R; ++a)
    for (int b = 0; b < C; ++b) to(a, b) = T(from[a * C + b]);
}
template <class X> constexpr std::size_t components_of(const X&) { return 1; }
template <class T, int R, int C> constexpr std::size_t components_of(const Eigen::Matrix<T, R, C>&) { return R * C; }

// The series write_series stored in `group`, one snapshot per sample.
template <class T> std::vector<Snapshot<T>> read_series(const h5::InputFile& file, const std::string& group) {
  const std::size_t samples = file.read_float64(group + "/time").values.size();
  std::vector<Snapshot<T>> series(samples);
  for_each_snapshot_field([&](const SnapshotField& field, auto get) {
    if (samples == 0) return;
    const std::size_t width = components_of(get(series[0]));
    const std::string name = group + "/" + std::string(field.name);
    h5::Array<double> a = file.read_float64(name);
    const std::size_t side = width == 9 ? 3 : width;
    const std::vector<std::size_t> expected = width == 1   ? std::vector<std::size_t>{samples}
                                              : width == 3 ? std::vector<std::size_t>{samples, 3}
                                                           : std::vector<std::size_t>{samples, side, side};
    if (a.shape != expected)
      throw std::runtime_error(file.path() + ": " + name + " has shape " + shape_text(a.shape) + ", expected " +
                               shape_text(expected));
    for (std::size_t k = 0; k < samples; ++k) assign_components(get(series[k]), &a.values[k * width]);
  });
  return series;
}

// The probes write_probes stored in `group`.
template <class T> std::vector<ProbeRecord<T>> read_probes(const h5::InputFile& file, const std::string& group) {
  const std::size_t n = file.read_float64(group + "/strain_dev").values.size();
  auto column = [&](const char* name, std::size_t width) { return rows(file, group + "/" + name, n, width); };
  const auto strain_dev = column("strain_dev", 1), moduli = column("moduli", 4), hessian = column("moduli_hessian", 4);
  const auto opened = column("contacts_opened", 2), closed = column("contacts_closed", 2);
  const auto relaxed = column("relaxed", 1), steps = column("relaxation_steps", 3);
  std::vector<ProbeRecord<T>> probes(n);
  for (const ProbeBaseField<T>& field : probe_base_fields<T>()) {
    const auto v = column(field.name, 1);
    for (std::size_t k = 0; k < n; ++k) probes[k].base.*field.member = T(v[k]);
  }
  auto set_moduli = [](Moduli<T>& m, const double* v) { m = {T(v[0]), T(v[1]), T(v[2]), T(v[3])}; };
  for (std::size_t k = 0; k < n; ++k) {
    ProbeRecord<T>& p = probes[k];
    p.strain_dev = T(strain_dev[k]);
    set_moduli(p.result.moduli, &moduli[4 * k]);
    set_moduli(p.hessian, &hessian[4 * k]);
    const bool all_relaxed = relaxed[k] != 0;
    p.result.base_relaxation = {all_relaxed, static_cast<std::size_t>(steps[3 * k]), 0, 0};
    for (std::size_t mode = 0; mode < 2; ++mode) {
      p.result.modes[mode].opened = static_cast<std::size_t>(opened[2 * k + mode]);
      p.result.modes[mode].closed = static_cast<std::size_t>(closed[2 * k + mode]);
      p.result.modes[mode].relaxation = {all_relaxed, static_cast<std::size_t>(steps[3 * k + 1 + mode]), 0, 0};
    }
    const std::string state = group + "/base_states/" + std::to_string(k);
    p.result.base = read_state_at<T>(file, state);
    if (file.has_attribute(state, "hessian_error")) p.hessian_error = file.read_string_attribute(state, "hessian_error");
  }
  return probes;
}
}  // namespace detail

// The record of stage `name` ("3_relax") as write_run stored it under `group`.
template <class T> StageRecord<T> read_stage_record(const h5::InputFile& file, const std::string& group, const std::string& name) {
  StageRecord<T> r;
  r.name = name;
  r.outcome = file.read_string_attribute(group, "outcome");
  r.steps = static_cast<std::size_t>(file.read_integer_attribute(group, "steps"));
  r.series = detail::read_series<T>(file, group + "/series");
  r.final_state = read_state_at<T>(file, group + "/state");
  if (file.exists(group + "/probes")) r.probes = detail::read_probes<T>(file, group + "/probes");
  return r;
}

}  // namespace veridem
