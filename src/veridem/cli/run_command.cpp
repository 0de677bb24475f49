// veridem run SCENE.toml [-o OUT.h5]
#include "veridem/cli/commands.hpp"
#include "veridem/io/contained_read.hpp"
#include "veridem/protocol/run_inputs.hpp"
#include "veridem/protocol/run_scene.hpp"

#include <cstdio>
#include <exception>
#include <filesystem>
#include <functional>
#include <memory>
#include <unistd.h>

namespace veridem::cli {
namespace {

struct RunArgs {
  std::string scene_path, output;
  bool quiet = false;
  double checkpoint_every = 300;
  bool resume = false;
  unsigned read_time_limit = 300;
};

// Reads the [start] file and, resuming, the checkpoint in a child process
// first (io/contained_read.hpp): 0, or the exit status of a refused file
// after its message.
int read_inputs_contained(const Scene& scene, const std::string& checkpoint, const RunArgs& args) {
  auto refused = [](const std::function<void()>& read) {
    return [read]() {
      try {
        read();
        return 0;
      } catch (const std::exception& e) {  // a missing, malformed or mismatched file
        std::fprintf(stderr, "veridem: error: %s\n", e.what());
        return 2;
      }
    };
  };
  const std::string hint = "--read-time-limit sets the limit";
  if (scene.start)
    if (const int status = run_contained(start_file(scene), args.read_time_limit, hint, refused([&] { read_start(scene); })))
      return status;
  if (args.resume)
    return run_contained(checkpoint, args.read_time_limit, hint, refused([&] { read_checkpoint_of(scene, checkpoint); }));
  return 0;
}

void print_summary(const Scene& scene, const RunSummary& s, const std::string& output) {
  std::printf("scene %s: %s precision, dt = %.6g s, k* = %s = %.6g Pa\n", scene.path.c_str(),
              std::string(precision_names[static_cast<int>(scene.precision)]).c_str(), s.dt, s.k_star_formula.c_str(),
              s.k_star);
  std::printf("%-14s %9s %9s %12s %12s %9s %9s %7s %7s\n", "stage", "steps", "nu", "P/k*", "sigma_dev/k*", "F_v",
              "F_dev", "C", "C*");
  for (const auto& st : s.stages) {
    const auto& x = st.last;
    std::printf("%-14s %9zu %9.5f %12.5e %12.5e %9.5f %9.5f %7.4f %7.4f\n", st.name.c_str(), st.steps, x.volume_fraction,
                x.pressure / s.k_star, x.stress_dev / s.k_star, x.fabric_v, x.fabric_dev, x.coordination,
                x.coordination_nonrattler);
  }
  for (const auto& st : s.stages) std::printf("  %s: %s\n", st.name.c_str(), st.outcome.c_str());
  for (const auto& st : s.stages) {
    if (st.probes.empty()) continue;
    std::printf("moduli of %s (eq. 3, in k*; probe route / Hessian route):\n", st.name.c_str());
    std::printf("  %8s %21s %21s %21s %21s %8s\n", "eps_dev", "B", "A1", "A2", "G", "changed");
    for (const auto& p : st.probes) {
      std::printf("  %8.4f", p.strain_dev);
      for (int k = 0; k < 4; ++k) std::printf(" %10.6f/%-10.6f", p.probe[k] / s.k_star, p.hessian[k] / s.k_star);
      std::printf(" %8zu%s\n", p.contacts_changed, p.relaxed ? "" : "  NOT RELAXED");
    }
  }
  if (!output.empty()) std::printf("wrote %s\n", output.c_str());
}

// Fails before a long run rather than after it.
void check_writable(const std::string& output) {
  const std::filesystem::path folder = std::filesystem::absolute(output).parent_path();
  if (!std::filesystem::is_directory(folder) || access(folder.c_str(), W_OK) != 0)
    throw std::runtime_error("cannot write " + output + ": folder " + folder.string() + " is missing or not writable");
}

}  // namespace

Command add_run_command(CLI::App& app) {
  auto args = std::make_shared<RunArgs>();
  CLI::App* run = app.add_subcommand("run", "Run a scene's protocol stages and write an HDF5 file.");
  run->footer("Example:\n  veridem run scenes/default.toml -o default.h5");
  run->add_option("scene", args->scene_path, "Scene file (TOML, docs/scenes.md)")->required()->check(CLI::ExistingFile);
  run->add_option("-o,--output", args->output, "HDF5 output file (default: the scene's [output] file, else SCENE.h5)");
  run->add_flag("-q,--quiet", args->quiet, "No progress line");
  run->add_option("--checkpoint-every", args->checkpoint_every,
                  "Wall-clock seconds between checkpoints OUT.checkpoint.h5 (0: none; default 300); removed when the run ends")
      ->check(CLI::NonNegativeNumber);
  run->add_flag("--resume", args->resume, "Continue from OUT.checkpoint.h5 of an interrupted run of the same scene");
  run->add_option("--read-time-limit", args->read_time_limit,
                  "Longest time to read the [start] file and the checkpoint [s]; beyond it the file is reported as damaged")
      ->capture_default_str()
      ->check(CLI::Range(1u, 1000000u));  // whole seconds (alarm(2)), as check's --time-limit
  return [args]() {
    const std::optional<Scene> loaded = load_scene_or_report(args->scene_path);
    if (!loaded) return 2;
    const Scene& scene = *loaded;
    std::string output = args->output;
    if (output.empty()) output = scene.output.file;
    if (output.empty()) output = std::filesystem::path(args->scene_path).filename().replace_extension(".h5").string();
    check_writable(output);
    const std::string checkpoint = checkpoint_path(output);
    if (args->resume && !std::filesystem::exists(checkpoint)) {
      std::fprintf(stderr, "veridem run --resume: no checkpoint %s to continue from (a run writes one every "
                           "--checkpoint-every seconds; docs/hard-cases.md)\n", checkpoint.c_str());
      return 2;
    }
    if (!args->resume && std::filesystem::exists(checkpoint)) {
      std::fprintf(stderr, "veridem run: %s exists, from an interrupted run: continue it with --resume, or delete it "
                           "to start over\n", checkpoint.c_str());
      return 2;
    }
    if (const int status = read_inputs_contained(scene, checkpoint, *args)) return status;
    const RunSummary summary = run_scene(scene, RunOptions{output, !args->quiet, args->checkpoint_every, args->resume});
    print_summary(scene, summary, output);
    return 0;
  };
}

}  // namespace veridem::cli
