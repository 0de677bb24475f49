#include "veridem/io/contained_read.hpp"

#include <algorithm>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <string>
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

// Everything the child wrote to standard output, read until it closes the
// pipe (it has ended).  Read as it comes, so the child never waits for this
// process's reader: a slow or closed reader cannot run out its time limit.
std::string read_until_closed(int fd) {
  std::string text;
  char chunk[65536];
  for (;;) {
    const ssize_t n = read(fd, chunk, sizeof chunk);
    if (n > 0) text.append(chunk, static_cast<std::size_t>(n));
    else if (n == 0 || errno != EINTR) return text;
  }
}

// `status`, once what went to standard output has reached it; 2, naming the
// failure (a full disk, a closed file), if it did not.
int flushed(int status) {
  if (std::fflush(stdout) == 0 && !std::ferror(stdout)) return status;
  std::fprintf(stderr, "veridem: error: writing to the standard output failed: %s\n", std::strerror(errno));
  return 2;
}

// The body run in this process, when no pipe or child can be had.
int run_here(const std::string& file, unsigned seconds, const std::string& hint, const std::function<int()>& body) {
  return flushed(with_alarm(file, seconds, hint, body));
}

}  // namespace

int run_contained(const std::string& file, unsigned time_limit_s, const std::string& limit_hint, const std::function<int()>& body) {
  std::fflush(nullptr);
  int out[2];
  if (pipe(out) != 0) return run_here(file, time_limit_s, limit_hint, body);
  const pid_t child = fork();
  if (child < 0) {
    close(out[0]);
    close(out[1]);
    return run_here(file, time_limit_s, limit_hint, body);
  }
  if (child == 0) {
    close(out[0]);
    dup2(out[1], STDOUT_FILENO);
    close(out[1]);
    const int status = with_alarm(file, time_limit_s, limit_hint, body);
    std::fflush(nullptr);
    _exit(status);
  }
  close(out[1]);
  const std::string text = read_until_closed(out[0]);
  close(out[0]);
  int status = 0;
  while (waitpid(child, &status, 0) < 0) {
    if (errno == EINTR) continue;
    // No status to be had (SIGCHLD ignored by whoever started us): not a success.
    std::fprintf(stderr, "veridem: error: %s: the reading process's outcome is unknown: %s\n", file.c_str(),
                 std::strerror(errno));
    return 2;
  }
  if (WIFEXITED(status)) {
    std::fwrite(text.data(), 1, text.size(), stdout);  // a short write sets stdout's error indicator
    return flushed(WEXITSTATUS(status));
  }
  // What a crashed child wrote is dropped: no half-written report.
  std::fprintf(stderr, "veridem: error: %s: the HDF5 library crashed while reading it (signal %d): a damaged file\n",
               file.c_str(), WIFSIGNALED(status) ? WTERMSIG(status) : 0);
  return 2;
}

}  // namespace veridem
