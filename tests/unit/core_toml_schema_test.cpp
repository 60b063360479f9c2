// core/toml_schema: the one wording of a bad TOML value, "<where>: <key>: <what is wrong>
// (got <value>)", for every reader of one value.
#include <gtest/gtest.h>

#include <functional>
#include <string>

#include "core/error.hpp"
#include "core/toml_file.hpp"
#include "core/toml_schema.hpp"

namespace mg {
namespace {

// The message of reading key `v` of `text` ("v = ...") with `read`.
std::string refusal(const std::string& text, const std::function<void(const TomlValue&)>& read) {
  const toml::table t = parse_toml(text, "f.toml");
  const toml::node& n = *t.get("v");
  try {
    read(TomlValue{toml_at("f.toml", n), "s.v", n});
  } catch (const InputError& e) {
    return e.what();
  }
  return "(accepted)";
}

TEST(TomlSchema, EveryReaderSaysWhereWhichKeyWhatAndTheValueGot) {
  EXPECT_EQ(refusal("v = \"x\"", [](const TomlValue& v) { v.number(); }), "f.toml:1: s.v: must be a number (got \"x\")");
  EXPECT_EQ(refusal("v = 2", [](const TomlValue& v) { v.number(0, 1); }), "f.toml:1: s.v: must be >= 0 and <= 1 (got 2)");
  EXPECT_EQ(refusal("v = 0", [](const TomlValue& v) { v.number(0, 1, true); }), "f.toml:1: s.v: must be > 0 and <= 1 (got 0)");
  EXPECT_EQ(refusal("v = nan", [](const TomlValue& v) { v.number(0, 1); }), "f.toml:1: s.v: must be >= 0 and <= 1 (got nan)");
  EXPECT_EQ(refusal("v = 1.5", [](const TomlValue& v) { v.integer(1, 9); }), "f.toml:1: s.v: must be an integer (got 1.5)");
  EXPECT_EQ(refusal("v = 10", [](const TomlValue& v) { v.integer(1, 9); }), "f.toml:1: s.v: must be >= 1 and <= 9 (got 10)");
  EXPECT_EQ(refusal("v = 1", [](const TomlValue& v) { v.boolean(); }), "f.toml:1: s.v: must be true or false (got 1)");
  EXPECT_EQ(refusal("v = 1", [](const TomlValue& v) { v.string(); }), "f.toml:1: s.v: must be a string (got 1)");
  EXPECT_EQ(refusal("v = \"c\"", [](const TomlValue& v) { v.one_of({"a", "b"}); }),
            "f.toml:1: s.v: must be one of \"a\", \"b\" (got \"c\")");
  EXPECT_EQ(refusal("[v]\na = 1", [](const TomlValue& v) { v.string(); }), "f.toml:1: s.v: must be a string (got a table)");
  EXPECT_EQ(refusal("v = { a = 1 }", [](const TomlValue& v) { v.string(); }),
            "f.toml:1: s.v: must be a string (got { a = 1 })");
  EXPECT_EQ(refusal("v = 0.5", [](const TomlValue& v) { v.number(0, 1); }), "(accepted)");
}

TEST(TomlSchema, UnknownKeysAndSectionsNameWhatIsAllowed) {
  auto what = [](const std::function<void()>& f) {
    try {
      f();
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("(none)");
  };
  EXPECT_EQ(what([] { toml_unknown_key("f.toml:3", "s.x", "a, b"); }), "f.toml:3: s.x: unknown key (allowed: a, b)");
  EXPECT_EQ(what([] { toml_unknown_key("f.toml:3", "s.x", "a, b", "s"); }),
            "f.toml:3: s.x: unknown key (allowed in [s]: a, b)");
  EXPECT_EQ(what([] { toml_unknown_section("f.toml:1", "t", "s, u"); }), "f.toml:1: t: unknown section (allowed: s, u)");
}

}  // namespace
}  // namespace mg
