// veridem: a verification-focused reference DEM code.  `veridem --help`.
#include "veridem/cli/commands.hpp"
#include "veridem/version.hpp"

#include <cerrno>
#include <cstdio>
#include <exception>
#include <fcntl.h>
#include <unistd.h>

namespace {

// A standard stream closed when veridem starts gets /dev/null, read-only, in
// its place.  A write to it still fails, as to a closed stream (a report that
// cannot be written is exit 2), and no file or pipe opened later can take its
// number and receive, or swallow, what was meant for the stream.
void hold_closed_standard_streams() {
  for (int fd = STDIN_FILENO; fd <= STDERR_FILENO; ++fd)
    if (fcntl(fd, F_GETFD) == -1 && errno == EBADF) open("/dev/null", O_RDONLY);  // the lowest free number: fd
}

}  // namespace

int main(int argc, char** argv) {
  hold_closed_standard_streams();
  CLI::App app{"veridem: a reference discrete element code for frictionless spheres (docs/ explains the model)"};
  app.set_version_flag("--version", veridem::version_string());
  app.require_subcommand(1);
  const veridem::cli::Command run = veridem::cli::add_run_command(app);
  const veridem::cli::Command collide = veridem::cli::add_collide_command(app);
  const veridem::cli::Command moduli = veridem::cli::add_moduli_command(app);
  const veridem::cli::Command check = veridem::cli::add_check_command(app);
  const veridem::cli::Command golden = veridem::cli::add_golden_command(app, argc, argv);
  const veridem::cli::Command export_ = veridem::cli::add_export_command(app);
  const veridem::cli::Command reproduce = veridem::cli::add_reproduce_command(app);
  app.footer(
      "Exit status: 0 success; 1 a failed run, check or export; 2 bad input or a usage error (the message names "
      "it); 3 moduli whose relaxation did not reach equilibrium.");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;  // --help and --version end here too, with status 0
  }
  try {
    if (app.got_subcommand("run")) return run();
    if (app.got_subcommand("collide")) return collide();
    if (app.got_subcommand("moduli")) return moduli();
    if (app.got_subcommand("check")) return check();
    if (app.got_subcommand("golden")) return golden();
    if (app.got_subcommand("export")) return export_();
    if (app.got_subcommand("reproduce")) return reproduce();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "veridem: error: %s\n", e.what());
    return 1;
  }
  return 1;
}
