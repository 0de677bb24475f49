// veridem check CANDIDATE.h5 [--golden DIR] [--json]: judge a candidate file
// against the golden files (docs/golden-format.md, "veridem check").
#include "veridem/cli/commands.hpp"
#include "veridem/io/contained_read.hpp"

#include <veridem_golden/veridem_golden.hpp>

#include <cstdio>
#include <exception>
#include <memory>

namespace veridem::cli {
namespace {

struct CheckArgs {
  std::string candidate, golden = "golden/v1";
  bool json = false;
  unsigned time_limit = 300;
};

}  // namespace

Command add_check_command(CLI::App& app) {
  auto args = std::make_shared<CheckArgs>();
  CLI::App* check = app.add_subcommand("check", "Check a candidate file's values against the golden datasets.");
  check->footer(
      "Exit status: 0 when every compared value passes (and one was compared), 1 when one fails or\n"
      "nothing was compared, 2 when a file is malformed or the report cannot be written.\n"
      "docs/golden-format.md describes both formats.\n"
      "Example:\n  veridem check candidate.h5 --golden golden/v1");
  check->add_option("candidate", args->candidate, "Candidate file (HDF5, format veridem-candidate)")->required();
  check->add_option("--golden", args->golden, "Folder of golden files (every *.h5 in it)")->capture_default_str();
  check->add_flag("--json", args->json, "Print the report as one JSON object");
  check->add_option("--time-limit", args->time_limit, "Longest time to read the files [s]; beyond it the candidate is "
                                                      "reported as damaged (exit 2)")
      ->capture_default_str()
      ->check(CLI::Range(1u, 1000000u));  // whole seconds (alarm(2)); CLI::PositiveNumber printed DBL_MAX in full
  return [args]() {
    // The candidate comes from another code: read it contained (io/contained_read.hpp).
    return run_contained(args->candidate, args->time_limit, "--time-limit sets the limit", [&args]() {
      veridem_golden::Report report;
      try {
        report = veridem_golden::check_files(args->candidate, args->golden);
      } catch (const std::exception& e) {  // every reading failure: a missing, unreadable or malformed file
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
