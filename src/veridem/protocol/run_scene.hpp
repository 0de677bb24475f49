// Runs a scene's stages in the scene's precision and writes its HDF5 file.
#pragma once

#include "veridem/observables/snapshot.hpp"
#include "veridem/scene/scene.hpp"

#include <array>
#include <filesystem>
#include <string>
#include <vector>

namespace veridem {

// One probe of a shear stage, rounded to double: B, A1, A2, G [Pa].
struct ProbeSummary {
  double strain_dev;
  std::array<double, 4> probe, hessian;
  std::size_t contacts_changed;  // opened + closed, both probes
  bool relaxed;
};

struct StageSummary {
  std::string name, outcome;
  std::size_t steps;
  Snapshot<double> last;
  std::vector<ProbeSummary> probes;
};

struct RunSummary {
  double dt;       // [s]
  double k_star;   // the law's stress unit [Pa]: k / (2 <r>), the paper's, for the linear spring
  std::string k_star_formula;  // how the law defines it, e.g. "k/(2<r>)"
  std::vector<StageSummary> stages;
};

struct RunOptions {
  std::string output_file;  // empty: write nothing
  bool progress = true;
  // With an output file: a checkpoint beside it every checkpoint_every s of
  // wall time (0: none), removed when the run ends (protocol/checkpoint.hpp);
  // resume continues from it.
  double checkpoint_every = 0;
  bool resume = false;
};

RunSummary run_scene(const Scene& scene, const RunOptions& options);

// Where the checkpoints of a run writing `output` go: OUT.h5 -> OUT.checkpoint.h5.
inline std::string checkpoint_path(const std::string& output) {
  std::filesystem::path stem = output;
  stem.replace_extension();
  return stem.string() + ".checkpoint.h5";
}

// One per precision, in src/veridem/app/run_<precision>.cpp.
template <class T> RunSummary run_scene_in(const Scene& scene, const RunOptions& options);

}  // namespace veridem
