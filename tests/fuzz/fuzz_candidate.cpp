// libFuzzer target: the candidate reader and the checker (golden/cpp), which
// read files written by other codes.  Each input is written to a file and
// read as a candidate, then checked against the repository's golden set
// (loaded once).  Besides "no crash, no undefined behaviour" (ASan, UBSan),
// the property is that a bad file is refused with a std::runtime_error
// naming the file ("PATH: OBJECT: what is wrong", docs/golden-format.md);
// any other exception is a finding, so the target aborts on it.
//
// Most mutations of a valid file are refused by HDF5 itself (checksums,
// signatures); the ones that get through exercise veridem's checks on
// shapes, types, names and values.
#include "veridem_golden/check.hpp"

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>
#include <unistd.h>

namespace {
const std::vector<veridem_golden::GoldenFile>& golden() {
  static const auto files = veridem_golden::load_golden_directory(VERIDEM_GOLDEN_DIRECTORY);
  return files;
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string path = "/tmp/veridem-fuzz-candidate-" + std::to_string(getpid()) + ".h5";
  {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
  try {
    const veridem_golden::Candidate candidate = veridem_golden::load_candidate(path);
    veridem_golden::check(golden(), candidate, VERIDEM_GOLDEN_DIRECTORY);
  } catch (const std::runtime_error& e) {
    if (std::string(e.what()).rfind(path, 0) != 0) {
      std::fprintf(stderr, "a refusal that does not name the file: %s\n", e.what());
      std::abort();
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "an exception other than runtime_error escaped: %s\n", e.what());
    std::abort();
  }
  return 0;
}
