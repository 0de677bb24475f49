// Every scene shipped in scenes/ (and the test scenes) loads without error,
// so a typo in an example is caught here and not by a user.
#include "veridem/scene/scene.hpp"

#include <gtest/gtest.h>

#include <filesystem>

namespace veridem {
namespace test_shipped_scenes {

TEST(ShippedScenes, AllLoad) {
  std::size_t count = 0;
  for (const char* dir : {VERIDEM_SOURCE_DIR "/scenes", VERIDEM_SOURCE_DIR "/tests/moduli"})
    for (const auto& entry : std::filesystem::recursive_directory_iterator(dir))
      if (entry.path().extension() == ".toml") {
        EXPECT_NO_THROW(load_scene(entry.path().string())) << entry.path();
        ++count;
      }
  EXPECT_GE(count, 10u);
}

}  // namespace test_shipped_scenes
}  // namespace veridem
