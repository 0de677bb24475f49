#include "veridem/golden/manifest.hpp"

#include <openssl/evp.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <memory>
#include <stdexcept>
#include <vector>

namespace veridem::golden {

namespace {
const char* const heading =
    "# golden/MANIFEST: one line per golden file: its sha256, its path below golden/, and the command (run from\n"
    "# the repository root) that wrote it. `veridem golden verify` checks every checksum. Written by the generator.\n";
}

Manifest read_manifest(const std::string& file) {
  Manifest m;
  std::ifstream in(file);
  if (!in) return m;
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    if (line.empty() || line[0] == '#') continue;
    const std::size_t a = line.find("  "), b = a == std::string::npos ? a : line.find("  ", a + 2);
    if (b == std::string::npos || a != 64)
      throw std::runtime_error(file + ":" + std::to_string(number) + ": expected 'SHA256  PATH  COMMAND'");
    m[line.substr(a + 2, b - a - 2)] = {line.substr(0, a), line.substr(b + 2)};
  }
  return m;
}

void write_manifest(const std::string& file, const Manifest& manifest) {
  const std::string temporary = file + ".tmp";
  {
    std::ofstream out(temporary);
    out << heading;
    for (const auto& [path, e] : manifest) out << e.sha256 << "  " << path << "  " << e.command << "\n";
    if (!out) throw std::runtime_error("cannot write " + temporary);
  }
  std::filesystem::rename(temporary, file);
}

std::string sha256_of_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + path);
  const std::vector<char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  unsigned char digest[EVP_MAX_MD_SIZE];
  unsigned int length = 0;
  if (EVP_Digest(bytes.data(), bytes.size(), digest, &length, EVP_sha256(), nullptr) != 1)
    throw std::runtime_error("sha256 of " + path + " failed");
  std::string hex;
  char two[3];
  for (unsigned int i = 0; i < length; ++i) {
    std::snprintf(two, sizeof two, "%02x", digest[i]);
    hex += two;
  }
  return hex;
}

}  // namespace veridem::golden
