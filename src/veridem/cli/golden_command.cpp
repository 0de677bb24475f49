// veridem golden generate|verify: the golden datasets of golden/
// (docs/golden-format.md).
#include "veridem/cli/commands.hpp"
#include "veridem/golden/generate.hpp"

#include <memory>

namespace veridem::cli {

Command add_golden_command(CLI::App& app, int argc, char** argv) {
  auto o = std::make_shared<golden::GoldenOptions>();
  CLI::App* g = app.add_subcommand("golden", "Write or verify the golden datasets other codes test against (docs/golden-format.md).");
  g->require_subcommand(1);
  CLI::App* generate = g->add_subcommand("generate", "Build the golden cases and write golden/v1/*.h5 and golden/MANIFEST; "
                                                     "refuses to change an existing value without --force.");
  CLI::App* verify = g->add_subcommand("verify", "Build the golden cases again and compare them bit for bit with the files; check MANIFEST.");
  for (CLI::App* c : {generate, verify}) {
    c->add_option("--dir", o->folder, "Folder with MANIFEST and v1/")->capture_default_str();
    c->add_option("--family", o->families, "Only these families (collisions, packings, lattices, energy, moduli, protocol)");
    c->add_option("--only", o->only, "Only these case ids");
  }
  generate->add_flag("--force", o->force, "Allow changing existing values (and dropping cases the generator no longer makes)");
  std::string command = "veridem";
  for (int i = 1; i < argc; ++i) command += std::string(" ") + argv[i];
  return [o, generate, command]() {
    o->command = command;
    try {
      return generate->parsed() ? golden::generate(*o) : golden::verify(*o);
    } catch (const std::invalid_argument& e) {
      std::fprintf(stderr, "veridem golden: %s\n", e.what());
      return 2;
    }
  };
}

}  // namespace veridem::cli
