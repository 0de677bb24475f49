#include "veridem/golden/generate.hpp"

#include "veridem/golden/golden_file.hpp"
#include "veridem/golden/manifest.hpp"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <set>
#include <stdexcept>

namespace veridem::golden {
namespace {

struct Planned {
  const Family* family;
  Selection selection;
};

// The families and cases the options name; unknown names are an error.
std::vector<Planned> plan(const GoldenOptions& o) {
  std::set<std::string> unknown_families(o.families.begin(), o.families.end());
  std::set<std::string> unknown_ids(o.only.begin(), o.only.end());
  std::vector<Planned> planned;
  for (const Family& f : families()) {
    unknown_families.erase(f.name);
    if (!o.families.empty() && std::find(o.families.begin(), o.families.end(), f.name) == o.families.end()) continue;
    Selection s;
    for (const std::string& id : f.ids())
      if (unknown_ids.erase(id)) s.ids.push_back(id);
    if (o.only.empty() || !s.ids.empty()) planned.push_back({&f, s});
  }
  if (!unknown_families.empty()) throw std::invalid_argument("no golden family " + *unknown_families.begin());
  if (!unknown_ids.empty()) throw std::invalid_argument("no golden case " + *unknown_ids.begin() + " (in the families asked for)");
  return planned;
}

// The files are v1/<family>.h5 in the folder, and MANIFEST names each by that path.
const std::string data_folder = "v1";
std::string listed_name(const std::string& file_name) { return data_folder + "/" + file_name; }
std::string listed_name(const Family& f) { return listed_name(f.name + ".h5"); }
std::string data_folder_of(const GoldenOptions& o) { return o.folder + "/" + data_folder; }
std::string file_of(const GoldenOptions& o, const Family& f) { return o.folder + "/" + listed_name(f); }
std::string manifest_of(const GoldenOptions& o) { return o.folder + "/MANIFEST"; }

}  // namespace

int generate(const GoldenOptions& o) {
  struct Build {
    const Family* family;
    std::vector<Case> cases;
    std::unique_ptr<h5::InputFile> previous;
    std::vector<std::string> kept;
  };
  std::vector<Build> builds;
  std::size_t refused = 0;
  for (const Planned& p : plan(o)) {
    Build b{p.family, p.family->make(p.selection), nullptr, {}};
    const std::string path = file_of(o, *p.family);
    if (std::filesystem::exists(path)) {
      b.previous = std::make_unique<h5::InputFile>(path);
      const std::vector<std::string> current = p.family->ids();
      for (const std::string& id : case_ids(*b.previous)) {
        const bool fresh = std::any_of(b.cases.begin(), b.cases.end(), [&](const Case& c) { return c.id == id; });
        if (!fresh && std::find(current.begin(), current.end(), id) != current.end()) b.kept.push_back(id);
        else if (!fresh && !o.force) {
          std::printf("REFUSED %s: the generator no longer makes this case (--force drops it)\n", id.c_str());
          ++refused;
        }
      }
      for (const Case& c : b.cases) {
        if (!b.previous->exists("/cases/" + c.id)) continue;
        for (const std::string& d : differences(*b.previous, c)) {
          std::printf("%s %s: %s\n", o.force ? "CHANGED" : "REFUSED", c.id.c_str(), d.c_str());
          if (!o.force) ++refused;
        }
      }
    }
    builds.push_back(std::move(b));
  }
  if (refused) {
    std::printf("golden generate: %zu existing values would change; nothing written (--force to change them)\n", refused);
    return 1;
  }
  std::filesystem::create_directories(data_folder_of(o));
  Manifest manifest = read_manifest(manifest_of(o));
  for (Build& b : builds) {
    const std::string path = file_of(o, *b.family);
    write_family_file(path, *b.family, b.cases, b.previous.get(), b.kept);
    b.previous.reset();
    manifest[listed_name(*b.family)] = {sha256_of_file(path), o.command};
    std::printf("wrote %s: %zu cases built, %zu kept\n", path.c_str(), b.cases.size(), b.kept.size());
  }
  write_manifest(manifest_of(o), manifest);
  return 0;
}

// One family file against the cases the generator makes now.
template <class Fail>
void verify_family_file(const std::string& path, const Family& family, const std::vector<Case>& made, Fail& fail,
                        std::size_t& passed) {
  const h5::InputFile file(path);
  const std::vector<std::string> ids = family.ids();
  for (const std::string& id : case_ids(file))
    if (std::find(ids.begin(), ids.end(), id) == ids.end()) fail(path + " " + id, "the generator does not make this case");
  for (const Case& c : made) {
    if (!file.exists("/cases/" + c.id)) {
      fail(c.id, "not in " + path);
      continue;
    }
    const std::vector<std::string> d = differences(file, c);
    for (const std::string& line : d) fail(c.id, line);
    if (d.empty()) ++passed;
  }
}

int verify(const GoldenOptions& o) {
  std::size_t passed = 0, failed = 0;
  auto fail = [&](const std::string& what, const std::string& why) {
    std::printf("FAIL %s: %s\n", what.c_str(), why.c_str());
    ++failed;
  };
  // generate starts a MANIFEST where there is none; verify needs one.
  const std::string where = " (--dir names the folder that holds MANIFEST and v1/)";
  if (!std::filesystem::is_directory(o.folder)) throw std::invalid_argument(o.folder + ": no such directory" + where);
  if (!std::filesystem::is_regular_file(manifest_of(o))) throw std::invalid_argument(manifest_of(o) + ": no such file" + where);
  const std::vector<Planned> planned = plan(o);  // an unknown --family is refused before anything is printed
  const Manifest manifest = read_manifest(manifest_of(o));
  for (const auto& [path, entry] : manifest) {
    const std::string file = o.folder + "/" + path;
    if (!std::filesystem::exists(file)) fail(path, "listed in MANIFEST but missing");
    else if (sha256_of_file(file) != entry.sha256) fail(path, "sha256 differs from MANIFEST");
    else ++passed;
  }
  // A file beside the listed ones would be read by `veridem check`, unverified.
  if (std::filesystem::is_directory(data_folder_of(o)))
    for (const auto& entry : std::filesystem::directory_iterator(data_folder_of(o))) {
      const std::string listed = listed_name(entry.path().filename().string());
      if (entry.path().extension() == ".h5" && !manifest.count(listed)) fail(listed, "in v1/ but not in MANIFEST");
    }
  for (const Planned& p : planned) {
    const std::string path = file_of(o, *p.family);
    if (!manifest.count(listed_name(*p.family))) fail(path, "not in MANIFEST");
    if (!std::filesystem::exists(path)) {
      fail(path, "missing (veridem golden generate writes it)");
      continue;
    }
    const std::vector<Case> made = p.family->make(p.selection);
    for (const Case& c : made) validate(c);
    try {
      verify_family_file(path, *p.family, made, fail, passed);
    } catch (const std::runtime_error& e) {  // a damaged or truncated file (io/h5_file.hpp): it fails, the rest goes on
      fail(e.what(), "the file is damaged or truncated");  // what() names the file
    }
  }
  std::printf("golden verify: %zu passed, %zu failed\n", passed, failed);
  return failed ? 1 : 0;
}

}  // namespace veridem::golden
