// veridem check CANDIDATE.h5 [--golden DIR] [--json]: judge a candidate file
// against the golden files (docs/golden-format.md, "veridem check").
#include "veridem/cli/commands.hpp"

#include <veridem_golden/veridem_golden.hpp>

#include <algorithm>
#include <csignal>
#include <cstdio>
#include <exception>
#include <cerrno>
#include <functional>
#include <memory>
#include <sys/wait.h>
#include <unistd.h>

namespace veridem::cli {
namespace {

struct CheckArgs {
  std::string candidate, golden = "golden/v1";
  bool json = false;
  unsigned time_limit = 300;
};

// HDF5 1.10 can loop forever on some damaged files (found by fuzz_candidate:
// reading a variable-length string attribute never returns;
// docs/hard-cases.md, "Fuzzing").  Reading is therefore bounded by an alarm:
// when it rings, the file is reported as damaged and the command exits 2.
// The handler makes only async-signal-safe calls, so the message is
// formatted before the alarm is set.
char stuck_message[2048];
std::size_t stuck_length = 0;

extern "C" void reading_is_stuck(int) {
  const ssize_t written = write(STDERR_FILENO, stuck_message, stuck_length);
  (void)written;
  _exit(2);
}

void limit_reading_time(const std::string& candidate, unsigned seconds) {
  const int n = std::snprintf(stuck_message, sizeof stuck_message,
                              "veridem: error: %s: reading the files did not finish in %u s: HDF5 is stuck on a damaged "
                              "file (--time-limit sets the limit)\n",
                              candidate.c_str(), seconds);
  stuck_length = n < 0 ? 0 : std::min(sizeof stuck_message - 1, static_cast<std::size_t>(n));
  std::signal(SIGALRM, reading_is_stuck);
  alarm(seconds);
}

// Damaged bytes can crash HDF5 itself (found by fuzz_candidate: a memcpy
// beyond the global heap in H5HG_read).  The check therefore runs in a child
// process, and a child killed by a signal is reported as a damaged file,
// exit 2, as the Python module's command line does.
int in_child_process(const std::string& candidate, const std::function<int()>& body) {
  std::fflush(nullptr);
  const pid_t child = fork();
  if (child < 0) return body();  // no child to be had: check here
  if (child == 0) {
    const int status = body();
    std::fflush(nullptr);
    _exit(status);
  }
  int status = 0;
  while (waitpid(child, &status, 0) < 0 && errno == EINTR) {
  }
  if (WIFEXITED(status)) return WEXITSTATUS(status);
  std::fprintf(stderr, "veridem: error: %s: the HDF5 library crashed while reading it (signal %d): a damaged file\n",
               candidate.c_str(), WIFSIGNALED(status) ? WTERMSIG(status) : 0);
  return 2;
}

}  // namespace

Command add_check_command(CLI::App& app) {
  auto args = std::make_shared<CheckArgs>();
  CLI::App* check = app.add_subcommand("check", "Check a candidate file's values against the golden datasets.");
  check->footer(
      "Exit status: 0 when every compared value passes (and one was compared), 1 when one fails or\n"
      "nothing was compared, 2 when a file is malformed.  docs/golden-format.md describes both formats.\n"
      "Example:\n  veridem check candidate.h5 --golden golden/v1");
  check->add_option("candidate", args->candidate, "Candidate file (HDF5, format veridem-candidate)")->required();
  check->add_option("--golden", args->golden, "Folder of golden files (every *.h5 in it)")->capture_default_str();
  check->add_flag("--json", args->json, "Print the report as one JSON object");
  check->add_option("--time-limit", args->time_limit, "Longest time to read the files [s]; beyond it the candidate is "
                                                      "reported as damaged (exit 2)")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  return [args]() {
    return in_child_process(args->candidate, [&args]() {
      veridem_golden::Report report;
      try {
        limit_reading_time(args->candidate, args->time_limit);
        report = veridem_golden::check_files(args->candidate, args->golden);
        alarm(0);
      } catch (const std::exception& e) {  // every reading failure: a missing, unreadable or malformed file
        alarm(0);
        std::fprintf(stderr, "veridem: error: %s\n", e.what());
        return 2;
      }
      const std::string text = args->json ? veridem_golden::format_json(report) : veridem_golden::format_table(report);
      std::fputs(text.c_str(), stdout);
      return report.exit_status();
    });
  };
}

}  // namespace veridem::cli
