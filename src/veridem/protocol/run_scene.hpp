// Runs a scene's stages in the scene's precision and writes its HDF5 file.
#pragma once

#include "veridem/observables/snapshot.hpp"
#include "veridem/scene/scene.hpp"

#include <array>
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
  double k_star;   // k / (2 <r>) [Pa], the paper's stress unit
  std::vector<StageSummary> stages;
};

struct RunOptions {
  std::string output_file;  // empty: write nothing
  bool progress = true;
};

RunSummary run_scene(const Scene& scene, const RunOptions& options);

// One per precision, in src/veridem/app/run_<precision>.cpp.
template <class T> RunSummary run_scene_in(const Scene& scene, const RunOptions& options);

}  // namespace veridem
