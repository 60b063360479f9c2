// Every scene config shipped in configs/ reads and validates, and places its grains.
#include <gtest/gtest.h>

#include <filesystem>

#include "scene/config.hpp"
#include "scene/placement.hpp"

TEST(ShippedConfigs, EveryConfigParsesAndPlaces) {
  int n = 0;
  for (const auto& e : std::filesystem::directory_iterator(std::string(MAGRAINS_SOURCE_DIR) + "/configs")) {
    if (e.path().extension() != ".toml") continue;
    const mg::SceneConfig c = mg::load_config_file(e.path().string());
    EXPECT_EQ(mg::initial_state(c).grains.size(), static_cast<std::size_t>(c.total_grains())) << e.path();
    ++n;
  }
  EXPECT_GE(n, 6);
}
