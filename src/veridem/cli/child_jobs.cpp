#include "veridem/cli/child_jobs.hpp"

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <fstream>
#include <map>
#include <stdexcept>
#include <sys/resource.h>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>

namespace veridem::cli {
namespace {

using Clock = std::chrono::steady_clock;

// Set by SIGINT, SIGTERM or SIGHUP: the running jobs are stopped (their
// checkpoints stay) and no more are started.
volatile std::sig_atomic_t interrupted = 0;
extern "C" void on_interrupt(int) { interrupted = 1; }

std::filesystem::path this_executable() { return std::filesystem::read_symlink("/proc/self/exe"); }

pid_t start(const ChildJob& job, const std::filesystem::path& executable) {
  std::vector<std::string> words{(job.program.empty() ? executable : job.program).string()};
  words.insert(words.end(), job.arguments.begin(), job.arguments.end());
  std::vector<char*> argv;
  for (auto& w : words) argv.push_back(w.data());
  argv.push_back(nullptr);
  std::fflush(nullptr);
  const pid_t pid = fork();
  if (pid < 0) throw std::runtime_error("cannot start " + job.name + ": fork failed: " + std::strerror(errno));
  if (pid == 0) {  // the child: only async-signal-safe calls until exec
    const int log = open(job.log.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
    if (log < 0 || chdir(job.folder.c_str()) != 0) _exit(126);
    dup2(log, STDOUT_FILENO);
    dup2(log, STDERR_FILENO);
    close(log);
    execv(argv[0], argv.data());
    _exit(127);
  }
  return pid;
}

// The last progress message in a job's log: the text after its last
// carriage return or newline (protocol/progress.cpp rewrites its line with \r).
std::string last_message(const std::filesystem::path& log) {
  std::ifstream in(log, std::ios::binary | std::ios::ate);
  if (!in) return "";
  const std::streamoff size = in.tellg();
  const std::streamoff tail = std::min<std::streamoff>(size, 600);
  std::string text(static_cast<std::size_t>(tail), ' ');
  in.seekg(size - tail);
  in.read(text.data(), tail);
  while (!text.empty() && (text.back() == ' ' || text.back() == '\r' || text.back() == '\n')) text.pop_back();
  const std::size_t cut = text.find_last_of("\r\n");
  return cut == std::string::npos ? text : text.substr(cut + 1);
}

struct Running {
  std::size_t job;
  Clock::time_point began;
};

class StatusLine {
 public:
  StatusLine() : tty_(isatty(STDERR_FILENO) != 0) {}
  // A line that stays: job started, ended.
  void event(const std::string& text) {
    clear();
    std::fprintf(stderr, "%s\n", text.c_str());
  }
  // The line rewritten in place (a terminal only).
  void show(const std::string& text) {
    if (!tty_) return;
    std::fprintf(stderr, "\r\033[K%.*s", 200, text.c_str());
    shown_ = true;
  }
  void clear() {
    if (shown_) std::fprintf(stderr, "\r\033[K");
    shown_ = false;
  }

 private:
  bool tty_;
  bool shown_ = false;
};

}  // namespace

std::vector<JobReport> run_child_jobs(const std::vector<ChildJob>& jobs, unsigned parallel,
                                      const std::function<void(std::size_t, const JobReport&)>& ended_hook) {
  const std::filesystem::path executable = this_executable();
  std::vector<JobReport> reports(jobs.size());
  std::vector<bool> ended(jobs.size(), false), begun(jobs.size(), false);
  std::map<pid_t, Running> running;
  StatusLine status;
  interrupted = 0;
  for (const int signal : {SIGINT, SIGTERM, SIGHUP}) std::signal(signal, on_interrupt);
  bool stopping = false;
  auto ready = [&](std::size_t i) {
    return std::all_of(jobs[i].needs.begin(), jobs[i].needs.end(),
                       [&](std::size_t n) { return ended[n] && reports[n].outcome == JobOutcome::succeeded; });
  };
  auto blocked = [&](std::size_t i) {
    return std::any_of(jobs[i].needs.begin(), jobs[i].needs.end(),
                       [&](std::size_t n) { return ended[n] && reports[n].outcome != JobOutcome::succeeded; });
  };
  for (;;) {
    for (std::size_t i = 0; i < jobs.size(); ++i) {
      if (begun[i] || ended[i]) continue;
      if (interrupted) break;
      if (blocked(i)) {
        ended[i] = true;
        status.event("not run: " + jobs[i].name + " (a job it needs failed)");
      } else if (ready(i) && running.size() < std::max(1u, parallel)) {
        running[start(jobs[i], executable)] = Running{i, Clock::now()};
        begun[i] = true;
        status.event("started: " + jobs[i].name + " (log " + jobs[i].log.string() + ")");
      }
    }
    if (interrupted && !stopping) {
      stopping = true;
      status.event("interrupted: stopping the running jobs; --resume continues from their checkpoints");
      for (const auto& [pid, _] : running) kill(pid, SIGTERM);
    }
    if (running.empty()) break;
    int wait_status = 0;
    rusage usage{};
    const pid_t pid = wait4(-1, &wait_status, WNOHANG, &usage);
    if (pid > 0 && running.count(pid)) {
      const Running r = running.at(pid);
      running.erase(pid);
      JobReport& report = reports[r.job];
      report.wall_seconds = std::chrono::duration<double>(Clock::now() - r.began).count();
      report.cpu_seconds = static_cast<double>(usage.ru_utime.tv_sec + usage.ru_stime.tv_sec) +
                           1e-6 * static_cast<double>(usage.ru_utime.tv_usec + usage.ru_stime.tv_usec);
      report.max_rss_kib = usage.ru_maxrss;
      const bool ok = WIFEXITED(wait_status) && WEXITSTATUS(wait_status) == 0;
      report.outcome = ok ? JobOutcome::succeeded : JobOutcome::failed;
      report.exit_status = WIFEXITED(wait_status) ? WEXITSTATUS(wait_status) : 128 + WTERMSIG(wait_status);
      ended[r.job] = true;
      char line[256];
      std::snprintf(line, sizeof line, "%s: %s (%.0f s)", ok ? "done" : "FAILED", jobs[r.job].name.c_str(),
                    report.wall_seconds);
      status.event(line);
      if (ended_hook) ended_hook(r.job, report);
      continue;
    }
    if (pid < 0 && errno != EINTR) throw std::runtime_error(std::string("waiting for the jobs: ") + std::strerror(errno));
    std::string line;
    for (const auto& [_, r] : running) line += (line.empty() ? "" : " | ") + jobs[r.job].name + ": " + last_message(jobs[r.job].log);
    status.show(line);
    std::this_thread::sleep_for(std::chrono::milliseconds(500));
  }
  status.clear();
  for (const int signal : {SIGINT, SIGTERM, SIGHUP}) std::signal(signal, SIG_DFL);
  return reports;
}

}  // namespace veridem::cli
