// The folder of `veridem reproduce` (docs/reproduction.md, "The folder"):
//   DIR/reproduction.toml      scale and number of samples (what --resume checks)
//   DIR/sample-K/*.toml        the scale's scenes; prepare.toml's seed is its seed + K - 1
//   DIR/sample-K/*.h5, *.log   the runs' output and logs
//   DIR/timings.csv            wall, CPU and peak memory of every run
//   DIR/figures/, claims.json  written by the plotting script
#pragma once

#include "veridem/cli/reproduction_scenes.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace veridem::cli {

struct ReproductionPlan {
  std::string scale;
  unsigned samples = 1;
  std::filesystem::path folder;
};

// The scale's scenes for sample k (1-based), prepare.toml first; throws for
// an unknown scale.
std::vector<ReproductionScene> sample_scenes(const std::string& scale, unsigned k);

// Creates the folder and writes its scenes.  Without resume the folder must
// not exist or be empty (nothing saved is overwritten); with resume it must
// hold a reproduction of the same scale and samples whose scenes are the
// ones this veridem would write.  Throws a message naming the problem.
void prepare_folder(const ReproductionPlan& plan, bool resume);

}  // namespace veridem::cli
