// The veridem subcommands; each registers its options on the CLI11 app and
// returns the function that runs it (exit code).
#pragma once

#include <CLI/CLI.hpp>

#include <functional>

namespace veridem::cli {

using Command = std::function<int()>;

Command add_run_command(CLI::App& app);
Command add_collide_command(CLI::App& app);
Command add_moduli_command(CLI::App& app);

}  // namespace veridem::cli
