// The generator string stored in every output: version and git commit.
#pragma once

#include <string>

namespace veridem {
std::string version_string();  // e.g. "veridem 0.1.0 (commit 1a2b3c4, g++ 12.2.0)"
}
