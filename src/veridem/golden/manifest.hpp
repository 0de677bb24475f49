// golden/MANIFEST: the sha256 of each golden file and the exact command
// that wrote it (docs/golden-format.md, "Provenance").
#pragma once

#include <map>
#include <string>

namespace veridem::golden {

struct ManifestEntry {
  std::string sha256, command;
};

// path relative to the golden folder (e.g. "v1/collisions.h5") -> entry.
using Manifest = std::map<std::string, ManifestEntry>;

Manifest read_manifest(const std::string& file);  // an empty manifest if the file does not exist
void write_manifest(const std::string& file, const Manifest& manifest);  // atomically
std::string sha256_of_file(const std::string& path);  // lower-case hex

}  // namespace veridem::golden
