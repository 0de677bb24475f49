// `veridem golden generate` and `veridem golden verify` (docs/golden-format.md).
#pragma once

#include <string>
#include <vector>

namespace veridem::golden {

struct GoldenOptions {
  std::string folder = "golden";        // holds MANIFEST and v1/
  std::vector<std::string> families;    // empty: every family
  std::vector<std::string> only;        // empty: every case of those families
  bool force = false;                   // generate: allow changing existing values
  std::string command;                  // the command line, recorded in MANIFEST
};

// Builds the selected cases and writes their family files; refuses (exit 1,
// nothing written) to change an existing value without `force`.  Returns
// the exit status; prints what it did.
int generate(const GoldenOptions& options);

// Builds the selected cases again and compares them, bit for bit, with the
// files; checks every checksum of MANIFEST.  Returns the exit status.
int verify(const GoldenOptions& options);

}  // namespace veridem::golden
