// libFuzzer target: the scene parser (scene/load_scene.cpp) on arbitrary
// bytes.  The property checked besides "no crash, no undefined behaviour"
// (the target is built with AddressSanitizer and UBSan): every input is
// either a valid scene or refused with a SceneError whose message names the
// file and place (path:line:column: ...).  Any other exception escaping the
// parser is a finding, so the target aborts on it.
//
//   scripts/fuzz [--seconds N]          builds with clang and runs every target
#include "veridem/scene/scene.hpp"

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    veridem::parse_scene(text, "fuzz.toml");
  } catch (const veridem::SceneError& e) {
    if (std::string(e.what()).rfind("fuzz.toml:", 0) != 0) {
      std::fprintf(stderr, "scene error without its place: %s\n", e.what());
      std::abort();
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "the parser let an exception other than SceneError escape: %s\n", e.what());
    std::abort();
  }
  return 0;
}
