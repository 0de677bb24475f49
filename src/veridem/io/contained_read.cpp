#include "veridem/io/contained_read.hpp"

#include <algorithm>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <sys/wait.h>
#include <unistd.h>

namespace veridem {
namespace {

// The alarm's message is formatted before the alarm is set: the handler
// makes only async-signal-safe calls.
char stuck_message[2048];
std::size_t stuck_length = 0;

extern "C" void reading_is_stuck(int) {
  const ssize_t written = write(STDERR_FILENO, stuck_message, stuck_length);
  (void)written;
  _exit(2);
}

void limit_reading_time(const std::string& file, unsigned seconds, const std::string& hint) {
  const int n = std::snprintf(stuck_message, sizeof stuck_message,
                              "veridem: error: %s: reading the files did not finish in %u s: HDF5 is stuck on a damaged "
                              "file (%s)\n",
                              file.c_str(), seconds, hint.c_str());
  stuck_length = n < 0 ? 0 : std::min(sizeof stuck_message - 1, static_cast<std::size_t>(n));
  std::signal(SIGALRM, reading_is_stuck);
  alarm(seconds);
}

int with_alarm(const std::string& file, unsigned seconds, const std::string& hint, const std::function<int()>& body) {
  limit_reading_time(file, seconds, hint);
  const int status = body();
  alarm(0);
  return status;
}

}  // namespace

int run_contained(const std::string& file, unsigned time_limit_s, const std::string& limit_hint, const std::function<int()>& body) {
  std::fflush(nullptr);
  const pid_t child = fork();
  if (child < 0) return with_alarm(file, time_limit_s, limit_hint, body);  // no child to be had: read here
  if (child == 0) {
    const int status = with_alarm(file, time_limit_s, limit_hint, body);
    std::fflush(nullptr);
    _exit(status);
  }
  int status = 0;
  while (waitpid(child, &status, 0) < 0 && errno == EINTR) {
  }
  if (WIFEXITED(status)) return WEXITSTATUS(status);
  std::fprintf(stderr, "veridem: error: %s: the HDF5 library crashed while reading it (signal %d): a damaged file\n",
               file.c_str(), WIFSIGNALED(status) ? WTERMSIG(status) : 0);
  return 2;
}

}  // namespace veridem
