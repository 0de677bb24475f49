// The HDF5 files a run reads before its first step: the state of [start]
// (a run file, or a golden file's case) and, with --resume, the checkpoint.
// `veridem run` reads each first in a child process (io/contained_read.hpp),
// so that a file that crashes or hangs the HDF5 library is reported as
// damaged instead of taking the run down.
#pragma once

#include "veridem/scene/scene.hpp"

#include <string>

namespace veridem {

// The file of the scene's [start]; empty without one.
std::string start_file(const Scene& scene);

// Read what the run will read of them (protocol/starting_point.hpp,
// protocol/checkpoint.hpp), in the scene's precision, and discard it.
// Throw as those readers do for a file that is missing, malformed or of
// another scene.
void read_start(const Scene& scene);
void read_checkpoint_of(const Scene& scene, const std::string& checkpoint);

}  // namespace veridem
