// The veridem subcommands; each registers its options on the CLI11 app and
// returns the function that runs it (exit code).
#pragma once

#include "veridem/precision.hpp"
#include "veridem/scene/scene.hpp"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <cstdio>
#include <optional>
#include <functional>
#include <string>
#include <vector>

namespace veridem::cli {

using Command = std::function<int()>;

// --precision NAME (one of precision_names), stored as the enum.
inline void add_precision_option(CLI::App& command, Precision& into, const std::string& help) {
  const std::vector<std::string> names(std::begin(precision_names), std::end(precision_names));
  command
      .add_option_function<std::string>(
          "--precision",
          [&into, names](const std::string& name) {
            into = static_cast<Precision>(std::find(names.begin(), names.end(), name) - names.begin());
          },
          help)
      ->check(CLI::IsMember(names))
      ->default_str("double");
}

// The scene at path, or nullopt after printing "veridem: scene error: ..."
// (the caller then exits with status 2).
inline std::optional<Scene> load_scene_or_report(const std::string& path) {
  try {
    return load_scene(path);
  } catch (const SceneError& e) {
    std::fprintf(stderr, "veridem: scene error: %s\n", e.what());
    return std::nullopt;
  }
}

Command add_run_command(CLI::App& app);
Command add_collide_command(CLI::App& app);
Command add_moduli_command(CLI::App& app);
Command add_check_command(CLI::App& app);
Command add_golden_command(CLI::App& app, int argc, char** argv);
Command add_export_command(CLI::App& app);
Command add_reproduce_command(CLI::App& app);

}  // namespace veridem::cli
