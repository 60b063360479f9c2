// One source of the scene defaults: the member initialisers of SceneConfig
// (src/scene/config.hpp). configs/default.toml, the default scene embedded in the binary and
// the list of every key with its meaning, restates each of them and is checked against them
// here, key by key, through to_toml: the text config.toml and the run hash are made of, so a
// key the reader learns is a key these tests compare.
#include <gtest/gtest.h>

#include <map>
#include <sstream>
#include <string>

#include "core/embedded.hpp"
#include "core/toml_file.hpp"
#include "scene/config.hpp"

namespace {

const std::string kFile = "configs/default.toml";  // embedded at build time as "default.toml"

// "section.name" -> value as to_toml writes it, from to_toml's text: one "[section]" (or
// "[[grains]]") header, then one "name = value" a line.
std::map<std::string, std::string> values_by_key(const std::string& resolved) {
  std::map<std::string, std::string> out;
  std::istringstream lines(resolved);
  std::string line, section;
  int grain = 0;
  while (std::getline(lines, line)) {
    if (line.empty() || line[0] == '#') continue;
    if (line == "[[grains]]") {
      section = "grains[" + std::to_string(grain++) + "]";
    } else if (line[0] == '[') {
      section = line.substr(1, line.size() - 2);
    } else {
      const auto eq = line.find(" = ");
      out[section + "." + line.substr(0, eq)] = line.substr(eq + 3);
    }
  }
  return out;
}

}  // namespace

// Every key of the resolved scene has in the default scene (default_config(), what `magrains
// run` runs with no CONFIG) the value of SceneConfig{}; a difference names the key and both values.
TEST(SceneDefaults, DefaultTomlGivesEveryKeyTheValueOfSceneConfig) {
  const auto defaults = values_by_key(mg::to_toml(mg::SceneConfig{}));
  const auto file = values_by_key(mg::to_toml(mg::default_config()));
  ASSERT_GE(defaults.size(), 40u);  // the reader's keys, [[grains]] none
  for (const auto& [key, value] : defaults) {
    const auto it = file.find(key);
    ASSERT_NE(it, file.end()) << key;
    EXPECT_EQ(it->second, value) << kFile << ": " << key << " = " << it->second << ", but SceneConfig{} "
                                 << "(src/scene/config.hpp) has " << value;
  }
  for (const auto& [key, value] : file)
    EXPECT_TRUE(defaults.count(key)) << kFile << ": " << key << " = " << value << ", which SceneConfig{} has not";
}

// The reader fills a key a file leaves out from SceneConfig{}, so the comparison above cannot
// see a key missing from the file; the file says it lists every key, so it must.
TEST(SceneDefaults, DefaultTomlListsEveryKey) {
  const toml::table root = mg::parse_toml(mg::embedded::file("default.toml"), kFile);
  for (const auto& [key, value] : values_by_key(mg::to_toml(mg::SceneConfig{})))
    EXPECT_TRUE(root.at_path(key)) << kFile << " does not list " << key << " (SceneConfig{} has " << value << ")";
}
