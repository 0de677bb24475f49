// veridem export lammps SCENE.toml -o DIR
#include "veridem/cli/commands.hpp"
#include "veridem/export/lammps_deck.hpp"

#include <cstdio>
#include <memory>

namespace veridem::cli {
namespace {

struct ExportArgs {
  std::string scene_path, folder;
};

}  // namespace

Command add_export_command(CLI::App& app) {
  auto args = std::make_shared<ExportArgs>();
  CLI::App* exporter = app.add_subcommand("export", "Write a scene as another code's input.");
  exporter->require_subcommand(1);
  CLI::App* lammps = exporter->add_subcommand(
      "lammps", "Write a scene as a LAMMPS deck (in.lammps, data.lammps, masses.txt, export.json; docs/lammps.md).");
  lammps->footer("Example:\n  veridem export lammps scene.toml -o deck && cd deck && lmp -in in.lammps");
  lammps->add_option("scene", args->scene_path, "Scene file (TOML, docs/scenes.md)")->required()->check(CLI::ExistingFile);
  lammps->add_option("-o,--output", args->folder, "Folder for the deck (created)")->required();
  return [args]() {
    const std::optional<Scene> loaded = load_scene_or_report(args->scene_path);
    if (!loaded) return 2;
    const Scene& scene = *loaded;
    LammpsDeck deck;
    try {
      deck = lammps_deck(scene);  // everything in memory first: a refused scene leaves no folder
    } catch (const ExportRefused& e) {
      std::fprintf(stderr, "veridem: cannot export %s to LAMMPS: %s\n", args->scene_path.c_str(), e.what());
      return 1;
    }
    write_lammps_deck(deck, args->folder);
    if (scene.precision != Precision::double_)
      std::printf("note: the scene asks for %s precision; LAMMPS runs in double, and so does the deck\n",
                  std::string(precision_names[static_cast<int>(scene.precision)]).c_str());
    std::printf("wrote %s/in.lammps, data.lammps, masses.txt, export.json\n", args->folder.c_str());
    return 0;
  };
}

}  // namespace veridem::cli
