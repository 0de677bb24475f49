// Runs programs (by default this veridem executable) as child processes, each in its own folder with its
// own log, at most `parallel` at a time, each only after the jobs it needs
// have succeeded (`veridem reproduce`: a sample's shear paths after its
// preparation).  While they run, a status line shows each running job's last
// progress message (protocol/progress.cpp writes them to the job's log).
#pragma once

#include <cstddef>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace veridem::cli {

struct ChildJob {
  std::string name;                   // shown in the status line and the report, e.g. "sample-1/shear-0.751"
  std::filesystem::path folder;       // its working directory
  std::filesystem::path program;      // empty: this veridem executable
  std::vector<std::string> arguments; // e.g. {"run", "prepare.toml", "-o", "prepare.h5"}
  std::filesystem::path log;          // its stdout and stderr (appended)
  std::vector<std::size_t> needs;     // indices of jobs that must succeed first
};

enum class JobOutcome { succeeded, failed, not_run };

struct JobReport {
  JobOutcome outcome = JobOutcome::not_run;
  int exit_status = 0;     // of a failed job: its exit code, or 128 + the signal that ended it
  double wall_seconds = 0;
  double cpu_seconds = 0;  // user + system
  long max_rss_kib = 0;    // peak resident memory
};

// Runs every job whose needs succeed; a job whose need failed is not run.
// Blocks until all have ended.  SIGINT, SIGTERM or SIGHUP stops the running
// jobs (SIGTERM to each) and starts no more.
// `ended` is called as each job ends (with its index), so that what is known
// is saved even if this process is killed later.
std::vector<JobReport> run_child_jobs(const std::vector<ChildJob>& jobs, unsigned parallel,
                                      const std::function<void(std::size_t, const JobReport&)>& ended = {});

}  // namespace veridem::cli
