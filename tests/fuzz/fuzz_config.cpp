// libFuzzer target: the strict TOML scene reader, mg::parse_config.
//
// Input: TOML text, optionally followed by a line "#--set" and then one --set assignment
// ("key.path=value") per line, applied as overrides. Without that line there are no
// overrides, so the real configs of tests/fuzz/corpus/config seed it as they are.
// Criterion: accepted or InputError (one line); an accepted scene round-trips exactly:
// to_toml(parse_config(to_toml(c))) == to_toml(c).

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "fuzz_support.hpp"
#include "scene/config.hpp"

namespace {
constexpr std::string_view kSetMarker = "\n#--set\n";
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view input(reinterpret_cast<const char*>(data), size);
  std::string_view toml = input;
  std::vector<std::string> sets;
  if (const auto m = input.find(kSetMarker); m != std::string_view::npos) {
    toml = input.substr(0, m);
    std::string_view rest = input.substr(m + kSetMarker.size());
    while (!rest.empty() && sets.size() < 16) {
      const auto nl = rest.find('\n');
      sets.emplace_back(rest.substr(0, nl));
      rest = nl == std::string_view::npos ? std::string_view{} : rest.substr(nl + 1);
    }
  }
  mg::SceneConfig c;
  try {
    c = mg::parse_config(toml, "fuzz.toml", sets);
  } catch (const mg::InputError& e) {
    mg::fuzz::check_one_line(e);
    return 0;
  }
  // Derived quantities must be computable for every accepted scene.
  (void)c.packing_fraction();
  (void)c.has_dipoles();
  const std::string once = mg::to_toml(c);
  std::string twice;
  try {
    twice = mg::to_toml(mg::parse_config(once, "roundtrip.toml"));
  } catch (const mg::InputError& e) {
    mg::fuzz::finding(std::string("to_toml output of an accepted scene is refused: ") + e.what() + "\n" + once);
  }
  if (twice != once) mg::fuzz::finding("to_toml does not round-trip:\n" + once + "\n----\n" + twice);
  return 0;
}
