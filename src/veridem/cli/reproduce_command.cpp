// veridem reproduce [--scale reduced|full] [-o DIR] [--samples N] [--jobs N] [--resume]:
// the paper's whole protocol (docs/reproduction.md).  Each sample's
// preparation, then its four shear paths, each a `veridem run` of a scene of
// scenes/reproduce/<scale>/ in its own process; then the plotting script
// (scripts/plot-reproduction, copied beside the executable) draws Figs. 1-6
// and checks the paper's claims.
#include "veridem/cli/child_jobs.hpp"
#include "veridem/cli/commands.hpp"
#include "veridem/cli/reproduction_folder.hpp"
#include "veridem/protocol/run_scene.hpp"

#include <cstdio>
#include <fstream>
#include <memory>
#include <thread>

namespace veridem::cli {
namespace {

namespace fs = std::filesystem;

struct ReproduceArgs {
  std::string scale = "reduced";
  std::string output;
  unsigned samples = 3;
  unsigned jobs = std::max(1u, std::thread::hardware_concurrency());
  bool resume = false;
  bool figures = true;
  double checkpoint_every = 300;
};

struct PlannedRun {  // the columns of timings.csv
  std::string sample, scene;
};

// The runs still to do: a run whose output exists is complete (veridem run
// writes it whole at its end), and resumes from its checkpoint if it has one.
std::vector<ChildJob> jobs_to_run(const ReproductionPlan& plan, const ReproduceArgs& args,
                                  std::vector<PlannedRun>& runs) {
  std::vector<ChildJob> jobs;
  for (unsigned k = 1; k <= plan.samples; ++k) {
    const std::string sample = "sample-" + std::to_string(k);
    const fs::path folder = fs::absolute(plan.folder / sample);
    std::vector<std::size_t> needs;  // the shear paths need this sample's preparation
    for (const auto& scene : sample_scenes(plan.scale, k)) {
      const std::string stem = fs::path(scene.file).stem().string();
      const std::string output = stem + ".h5";
      if (fs::exists(folder / output)) continue;
      char every[32];
      std::snprintf(every, sizeof every, "%.17g", args.checkpoint_every);
      std::vector<std::string> arguments{"run", scene.file, "-o", output, "--checkpoint-every", every};
      if (fs::exists(folder / checkpoint_path(output))) arguments.push_back("--resume");
      const bool is_preparation = stem == "prepare";
      jobs.push_back(ChildJob{sample + "/" + stem, folder, {}, arguments, folder / (stem + ".log"),
                              is_preparation ? std::vector<std::size_t>{} : needs});
      runs.push_back(PlannedRun{sample, stem});
      if (is_preparation) needs = {jobs.size() - 1};
    }
  }
  return jobs;
}

// A run's line in DIR/timings.csv, written as it ends (appended: a resumed
// reproduction keeps the earlier lines).
void append_timing(const fs::path& folder, const PlannedRun& run, const JobReport& r) {
  const fs::path path = folder / "timings.csv";
  const bool fresh = !fs::exists(path);
  std::ofstream out(path, std::ios::app);
  if (fresh) out << "sample,run,outcome,wall_s,cpu_s,max_rss_mib\n";
  char line[256];
  std::snprintf(line, sizeof line, "%s,%s,%s,%.1f,%.1f,%.1f\n", run.sample.c_str(), run.scene.c_str(),
                r.outcome == JobOutcome::succeeded ? "done" : "failed", r.wall_seconds, r.cpu_seconds,
                static_cast<double>(r.max_rss_kib) / 1024.0);
  out << line;
}

int report_failures(const std::vector<ChildJob>& jobs, const std::vector<JobReport>& reports) {
  int failed = 0;
  for (std::size_t i = 0; i < jobs.size(); ++i) {
    if (reports[i].outcome == JobOutcome::succeeded) continue;
    ++failed;
    if (reports[i].outcome == JobOutcome::failed)
      std::fprintf(stderr, "veridem reproduce: %s failed (exit %d): see %s\n", jobs[i].name.c_str(),
                   reports[i].exit_status, jobs[i].log.c_str());
  }
  return failed;
}

int draw_figures(const fs::path& folder) {
  const fs::path script = fs::read_symlink("/proc/self/exe").parent_path() / "plot-reproduction";
  if (!fs::exists(script)) {
    std::fprintf(stderr, "veridem reproduce: %s not found (the build puts scripts/plot-reproduction there): the runs "
                         "are complete in %s; draw the figures with scripts/plot-reproduction %s\n",
                 script.c_str(), folder.c_str(), folder.c_str());
    return 1;
  }
  const fs::path log = fs::absolute(folder / "figures.log");
  const std::vector<JobReport> report =
      run_child_jobs({ChildJob{"figures", fs::absolute(folder), script, {"."}, log, {}}}, 1);
  if (report[0].outcome != JobOutcome::succeeded) {
    std::fprintf(stderr, "veridem reproduce: the plotting script failed (exit %d): see %s; the runs are complete, "
                         "so --resume only draws the figures again\n", report[0].exit_status, log.c_str());
    return 1;
  }
  return 0;
}

}  // namespace

Command add_reproduce_command(CLI::App& app) {
  auto args = std::make_shared<ReproduceArgs>();
  CLI::App* cmd = app.add_subcommand("reproduce", "Run the paper's whole protocol and draw its Figs. 1-6 "
                                                  "(docs/reproduction.md).");
  cmd->footer("Example:\n  veridem reproduce --scale reduced -o reproduction-reduced");
  cmd->add_option("--scale", args->scale, "reduced: 500 spheres, about a minute; full: the paper's 9261 spheres")
      ->check(CLI::IsMember({"reduced", "full"}))
      ->capture_default_str();
  cmd->add_option("-o,--output", args->output, "Folder of the reproduction (default: reproduction-SCALE)");
  cmd->add_option("--samples", args->samples, "Independent samples (seeds) of the whole protocol")
      ->check(CLI::Range(1u, 100u))
      ->capture_default_str();
  cmd->add_option("--jobs", args->jobs, "Runs at the same time (default: the number of cores)")->check(CLI::Range(1u, 256u));
  cmd->add_flag("--resume", args->resume, "Continue an interrupted reproduction in the folder: skip the complete "
                                          "runs, resume the others from their checkpoints");
  cmd->add_flag("!--no-figures", args->figures, "Run only; do not draw the figures");
  cmd->add_option("--checkpoint-every", args->checkpoint_every, "Wall-clock seconds between each run's checkpoints")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  return [args]() {
    const ReproductionPlan plan{args->scale, args->samples,
                                args->output.empty() ? fs::path("reproduction-" + args->scale) : fs::path(args->output)};
    try {
      prepare_folder(plan, args->resume);
    } catch (const std::runtime_error& e) {
      std::fprintf(stderr, "veridem reproduce: error: %s\n", e.what());
      return 2;
    }
    std::vector<PlannedRun> runs;
    const std::vector<ChildJob> jobs = jobs_to_run(plan, *args, runs);
    std::printf("veridem reproduce --scale %s --samples %u in %s: %zu runs to do, %u at a time\n", plan.scale.c_str(),
                plan.samples, plan.folder.c_str(), jobs.size(), args->jobs);
    std::fflush(stdout);
    const std::vector<JobReport> reports = run_child_jobs(
        jobs, args->jobs, [&](std::size_t i, const JobReport& r) { append_timing(plan.folder, runs[i], r); });
    if (const int failed = report_failures(jobs, reports)) {
      std::fprintf(stderr, "veridem reproduce: %d runs did not complete; what completed is kept: fix the cause and "
                           "continue with --resume\n", failed);
      return 1;
    }
    if (args->figures && draw_figures(plan.folder) != 0) return 1;
    std::printf("runs in %s/sample-*/, timings in %s/timings.csv%s\n", plan.folder.c_str(), plan.folder.c_str(),
                args->figures ? (", figures and claims in " + plan.folder.string() + "/figures/").c_str() : "");
    return 0;
  };
}

}  // namespace veridem::cli
