// libFuzzer target: the run-file readers, on arbitrary bytes written to a
// file: the state reader a scene's [start] uses (io/state_reader.hpp) and
// the checkpoint reader of `veridem run --resume` (protocol/checkpoint.hpp),
// the latter for the scene the seeds in tests/fuzz/run-seeds/ were written
// with, so mutations of a seed get past the scene check.  Besides "no
// crash, no undefined behaviour" (ASan, UBSan), the property is that a bad
// file is refused with a std::runtime_error whose message starts with the
// file's path; any other exception is a finding, so the target aborts on it.
#include "veridem/protocol/checkpoint.hpp"
#include "veridem/scene/scene.hpp"

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>
#include <unistd.h>

// The normal build compiles the state and checkpoint readers in
// app/model_free_double.cpp; this target does not link the library, so here, in this unit.
namespace veridem {
VERIDEM_READ_STATE(, double)
template RunCheckpoint<double> read_checkpoint<double>(const std::string&, const Scene&);
}  // namespace veridem

namespace {
const veridem::Scene& seed_scene() {
  static const veridem::Scene scene = veridem::load_scene(VERIDEM_RUN_SEED_SCENE);
  return scene;
}

template <class Read> void expect_clean_refusal(const std::string& path, Read&& read) {
  try {
    read();
  } catch (const std::runtime_error& e) {
    if (std::string(e.what()).rfind(path, 0) != 0) {
      std::fprintf(stderr, "a refusal that does not name the file: %s\n", e.what());
      std::abort();
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "an exception other than runtime_error escaped: %s\n", e.what());
    std::abort();
  }
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string path = "/tmp/veridem-fuzz-run-" + std::to_string(getpid()) + ".h5";
  {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
  expect_clean_refusal(path, [&] { veridem::read_state<double>(path); });
  expect_clean_refusal(path, [&] { veridem::read_checkpoint<double>(path, seed_scene()); });
  return 0;
}
