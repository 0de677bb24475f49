#include "veridem/cli/reproduction_folder.hpp"

#include <toml++/toml.h>

#include <algorithm>
#include <fstream>
#include <regex>
#include <sstream>
#include <stdexcept>

namespace veridem::cli {
namespace {

namespace fs = std::filesystem;

std::string read_text(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// Written whole under a temporary name, then renamed: never half a file.
void write_text(const fs::path& path, const std::string& text) {
  const fs::path partial = path.string() + ".partial";
  {
    std::ofstream out(partial, std::ios::binary);
    out << text;
    if (!out.flush()) throw std::runtime_error("cannot write " + partial.string());
  }
  fs::rename(partial, path);
}

std::string with_seed_offset(const std::string& scene, unsigned offset, const std::string& where) {
  static const std::regex seed_line(R"(^seed = ([0-9]+)$)", std::regex::multiline);
  std::smatch m;
  if (!std::regex_search(scene, m, seed_line))
    throw std::logic_error(where + " has no line 'seed = N' to give each sample its own seed");
  const unsigned long long seed = std::stoull(m[1].str()) + offset;
  return m.prefix().str() + "seed = " + std::to_string(seed) + m.suffix().str();
}

std::string marker_text(const ReproductionPlan& plan) {
  return "# veridem reproduce: what --resume continues (docs/reproduction.md)\nscale = \"" + plan.scale +
         "\"\nsamples = " + std::to_string(plan.samples) + "\n";
}

void check_marker(const ReproductionPlan& plan) {
  const fs::path marker = plan.folder / "reproduction.toml";
  if (!fs::exists(marker))
    throw std::runtime_error(plan.folder.string() + " holds no reproduction (" + marker.string() +
                             " is missing): --resume continues one; without it, choose an empty or new folder");
  toml::table table;
  try {
    table = toml::parse_file(marker.string());
  } catch (const toml::parse_error& e) {
    throw std::runtime_error(marker.string() + ": " + std::string(e.description()));
  }
  const std::string scale = table["scale"].value_or(std::string{});
  const long long samples = table["samples"].value_or(0LL);
  if (scale != plan.scale || samples != static_cast<long long>(plan.samples))
    throw std::runtime_error(plan.folder.string() + " holds a reproduction with --scale " + scale + " --samples " +
                             std::to_string(samples) + ", not --scale " + plan.scale + " --samples " +
                             std::to_string(plan.samples) + ": resume it with those options");
}

}  // namespace

std::vector<ReproductionScene> sample_scenes(const std::string& scale, unsigned k) {
  std::vector<ReproductionScene> scenes;
  for (const auto& s : reproduction_scenes())
    if (s.scale == scale) scenes.push_back(s);
  if (scenes.empty()) throw std::invalid_argument("no scenes for --scale " + scale);
  const auto prepare = std::find_if(scenes.begin(), scenes.end(), [](const auto& s) { return s.file == "prepare.toml"; });
  if (prepare == scenes.end()) throw std::logic_error("scenes/reproduce/" + scale + " has no prepare.toml");
  std::rotate(scenes.begin(), prepare, prepare + 1);
  scenes.front().text = with_seed_offset(scenes.front().text, k - 1, "scenes/reproduce/" + scale + "/prepare.toml");
  return scenes;
}

void prepare_folder(const ReproductionPlan& plan, bool resume) {
  if (resume) {
    check_marker(plan);
  } else if (fs::exists(plan.folder) && !(fs::is_directory(plan.folder) && fs::is_empty(plan.folder))) {
    throw std::runtime_error(plan.folder.string() + " exists and is not an empty folder: --resume continues a "
                             "reproduction there; nothing in it is overwritten");
  }
  fs::create_directories(plan.folder);
  for (unsigned k = 1; k <= plan.samples; ++k) {
    const fs::path sample = plan.folder / ("sample-" + std::to_string(k));
    fs::create_directories(sample);
    for (const auto& scene : sample_scenes(plan.scale, k)) {
      const fs::path path = sample / scene.file;
      if (resume && fs::exists(path)) {
        if (read_text(path) != scene.text)
          throw std::runtime_error(path.string() + " differs from the scene this veridem runs: the reproduction was "
                                   "begun by another version; begin a new one in another folder");
        continue;
      }
      write_text(path, scene.text);
    }
  }
  if (!resume) write_text(plan.folder / "reproduction.toml", marker_text(plan));
}

}  // namespace veridem::cli
