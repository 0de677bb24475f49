// Checkpoints of a run, and resuming from one (docs/hard-cases.md,
// "Checkpoints and --resume").
//
// A checkpoint is a run file (io/run_writer.hpp) of the stages completed so
// far, so every run-file reader opens it, plus the group /checkpoint: the
// stage in progress (its index, the step it was saved after, its planned
// steps, its record so far) and the simulation's Motion
// (integrate/motion.hpp): state, box strain rate, forces of the
// last evaluation, origin of the box strain, and for a run that sorts its
// particles in space the steps since the last sort and the slots' ids (the
// state and forces are stored in the slots' order, so that the resumed
// run sums its forces in the same order).  It is written atomically
// (io/h5_file.hpp: temporary file, fsync, rename), so a run killed at any
// moment leaves the previous checkpoint or the new one, never a torn file.
// A run continued from it ends bit-identical to one never interrupted.
#pragma once

#include "veridem/io/run_reader.hpp"
#include "veridem/protocol/run_scene.hpp"
#include "veridem/integrate/motion.hpp"

#include <cmath>
#include <string>
#include <vector>

namespace veridem {

// Everything a resumed run starts from.
template <class T> struct RunCheckpoint {
  std::vector<StageRecord<T>> done;  // the completed stages
  std::size_t stage = 0;             // index of the stage in progress in scene.stages
  StageResume<T> current;
  Motion<T> motion;
  T dt = 0, k_star = 0;
};

template <class T>
void write_checkpoint(const std::string& path, const Scene& scene, const std::vector<StageRecord<T>>& done,
                      std::size_t stage, const StageRecord<T>& current, std::size_t step, std::size_t planned_steps,
                      const Motion<T>& motion, const T& dt, const T& k_star) {
  h5::OutputFile file(path);
  const h5::Node root = file.root();
  write_run_contents(root, scene, done, dt, k_star, "");
  root.attribute("checkpoint", "stage " + current.name + " after step " + std::to_string(step) + " of " +
                                   std::to_string(planned_steps) + " (resume with veridem run --resume)");
  const h5::Node c = root.group("checkpoint");
  c.attribute("stage_index", std::vector<long long>{static_cast<long long>(stage)});
  c.attribute("step", std::vector<long long>{static_cast<long long>(step)});
  c.attribute("planned_steps", std::vector<long long>{static_cast<long long>(planned_steps)});
  c.attribute("steps_at_rate", std::vector<long long>{static_cast<long long>(motion.steps_at_rate)});
  c.attribute("steps_since_sort", std::vector<long long>{static_cast<long long>(motion.steps_since_sort)});
  const h5::Node record = c.group("record");
  record.attribute("name", current.name);
  detail::write_series(record.group("series"), current.series);
  if (!current.probes.empty()) write_probes(record.group("probes"), current.probes);
  const h5::Node m = c.group("motion");
  write_state_as_stored(m.group("state"), motion.system);
  const std::vector<std::size_t>& ids = motion.system.particles.id;
  if (!ids.empty()) m.dataset("id", std::vector<double>(ids.begin(), ids.end()), {ids.size()});  // exact below 2^53
  const auto vector = [](const Vec3<T>& v) { return std::vector<T>{v.x(), v.y(), v.z()}; };
  write_exact(m, "box_strain_rate", vector(motion.system.box.strain_rate), {3});
  write_exact(m, "strain_at_rate_start", vector(motion.strain_at_rate_start), {3});
  write_exact(m, "force", flatten(motion.force), {motion.force.size(), 3});
  write_exact(c, "dt", std::vector<T>{dt}, {});
  write_exact(c, "k_star", std::vector<T>{k_star}, {});
  file.commit();
}

namespace detail {
inline std::size_t count_attribute(const h5::InputFile& f, const std::string& object, const std::string& name) {
  const long long v = f.read_integer_attribute(object, name);
  if (v < 0) throw std::runtime_error(f.path() + ": attribute " + name + " of " + object + " is negative");
  return static_cast<std::size_t>(v);
}

// The slots' ids: a permutation of 0 .. n-1, or a clear error.
inline std::vector<std::size_t> read_ids(const h5::InputFile& f, const std::string& dataset, std::size_t n) {
  const h5::Array<double> stored = f.read_float64(dataset);
  std::vector<std::size_t> ids(n);
  std::vector<bool> seen(n, false);
  bool permutation = stored.shape == std::vector<std::size_t>{n};
  for (std::size_t k = 0; k < n && permutation; ++k) {
    const double v = stored.values[k];
    permutation = v >= 0 && v < double(n) && v == std::floor(v) && !seen[static_cast<std::size_t>(v)];
    if (permutation) seen[ids[k] = static_cast<std::size_t>(v)] = true;
  }
  if (!permutation)
    throw std::runtime_error(f.path() + ": " + dataset + " is not a permutation of the " + std::to_string(n) + " particle ids");
  return ids;
}
}  // namespace detail

// The checkpoint at `path` of a run of `scene` in precision T; a clear error
// if it is damaged, truncated, or was written for another scene or precision.
template <class T> RunCheckpoint<T> read_checkpoint(const std::string& path, const Scene& scene) {
  const h5::InputFile f = open_run_file(path);
  const auto refuse = [&](const std::string& why) { return std::runtime_error(path + ": " + why); };
  if (!f.exists("/checkpoint")) throw refuse("not a checkpoint (no group /checkpoint)");
  if (f.read_string("/scene") != scene.source_text)
    throw refuse("written for another scene text than " + scene.path + " (the scene changed since the checkpoint)");
  const std::string precision = f.read_string_attribute("/", "precision");
  if (precision != precision_name<T>())
    throw refuse("written in precision " + precision + ", the scene asks for " + std::string(precision_name<T>()));
  RunCheckpoint<T> c;
  const std::vector<std::string> names = f.exists("/stages") ? stage_names(f) : std::vector<std::string>{};
  for (const std::string& name : names) c.done.push_back(read_stage_record<T>(f, "/stages/" + name, name));
  c.stage = detail::count_attribute(f, "/checkpoint", "stage_index");
  if (c.stage >= scene.stages.size() || c.stage != c.done.size())
    throw refuse("stage index " + std::to_string(c.stage) + " does not follow the " + std::to_string(c.done.size()) +
                 " completed stages of a scene of " + std::to_string(scene.stages.size()) + " stages");
  c.current.step = detail::count_attribute(f, "/checkpoint", "step");
  c.current.planned_steps = detail::count_attribute(f, "/checkpoint", "planned_steps");
  if (c.current.step > c.current.planned_steps) throw refuse("step is beyond the stage's planned steps");
  StageRecord<T>& r = c.current.record;
  r.name = f.read_string_attribute("/checkpoint/record", "name");
  if (r.name != std::to_string(c.stage + 1) + "_" + scene.stages[c.stage].label)
    throw refuse("the stage in progress is " + r.name + ", not stage " + std::to_string(c.stage + 1) + " of the scene");
  r.series = detail::read_series<T>(f, "/checkpoint/record/series");
  if (f.exists("/checkpoint/record/probes")) r.probes = detail::read_probes<T>(f, "/checkpoint/record/probes");
  c.motion.system = read_state_at<T>(f, "/checkpoint/motion/state");
  const std::size_t n = c.motion.system.particles.size();
  c.motion.system.box.strain_rate = detail::vectors(detail::values_of_shape<T>(f, "/checkpoint/motion/box_strain_rate", {3}))[0];
  c.motion.strain_at_rate_start =
      detail::vectors(detail::values_of_shape<T>(f, "/checkpoint/motion/strain_at_rate_start", {3}))[0];
  c.motion.force = detail::vectors(detail::values_of_shape<T>(f, "/checkpoint/motion/force", {n, 3}));
  c.motion.steps_at_rate = detail::count_attribute(f, "/checkpoint", "steps_at_rate");
  if (f.has_attribute("/checkpoint", "steps_since_sort"))  // absent in checkpoints from before sorting existed
    c.motion.steps_since_sort = detail::count_attribute(f, "/checkpoint", "steps_since_sort");
  if (f.exists("/checkpoint/motion/id")) c.motion.system.particles.id = detail::read_ids(f, "/checkpoint/motion/id", n);
  c.dt = detail::values_of_shape<T>(f, "/checkpoint/dt", {})[0];
  c.k_star = detail::values_of_shape<T>(f, "/checkpoint/k_star", {})[0];
  return c;
}

// Compiled once per precision, in app/model_free_<precision>.cpp (docs/building.md).
#define VERIDEM_CHECKPOINT(how, T)                                                                                   \
  how template RunCheckpoint<T> read_checkpoint<T>(const std::string&, const Scene&);                                \
  how template void write_checkpoint<T>(const std::string&, const Scene&, const std::vector<StageRecord<T>>&,         \
                                        std::size_t, const StageRecord<T>&, std::size_t, std::size_t, const Motion<T>&, \
                                        const T&, const T&);
VERIDEM_FOR_EACH_PRECISION(VERIDEM_CHECKPOINT, extern)

}  // namespace veridem
