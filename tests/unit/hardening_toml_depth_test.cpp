// Deep TOML keys: a key or table header of more than kMaxTomlKeyParts dotted parts is refused
// before toml++ parses it (60000 parts overflowed its stack: SIGSEGV), naming the file and the
// line; dots in strings, comments and numbers are not parts.
#include <gtest/gtest.h>

#include "core/error.hpp"
#include "core/toml_file.hpp"

namespace mg {
namespace {

std::string dotted(int parts) {
  std::string s = "a";
  for (int i = 1; i < parts; ++i) s += ".a";
  return s;
}

std::string message_of(const std::string& text) {
  try {
    parse_toml(text, "deep.toml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(HardeningTomlDepth, KeyOfSixtyThousandPartsIsRefusedNamingItsLine) {
  EXPECT_EQ(message_of("[scene]\n" + dotted(60000) + " = 1\n"),
            "deep.toml:2: a key of more than 100 dotted parts (nested too deep to read)");
}

TEST(HardeningTomlDepth, TableHeaderAndArrayOfTablesOfThatDepthAreRefused) {
  EXPECT_EQ(message_of("x = 1\n\n[" + dotted(60000) + "]\n").rfind("deep.toml:3: a key of more than", 0), 0u);
  EXPECT_EQ(message_of("[[" + dotted(60000) + "]]\n").rfind("deep.toml:1: a key of more than", 0), 0u);
  EXPECT_EQ(message_of("v = { " + dotted(60000) + " = 1 }\n").rfind("deep.toml:1: a key of more than", 0), 0u);
  EXPECT_FALSE(try_parse_toml("v = { " + dotted(60000) + " = 1 }"));
}

TEST(HardeningTomlDepth, HundredPartsAndDotsInStringsCommentsAndNumbersAreAccepted) {
  EXPECT_NO_THROW(parse_toml(dotted(100) + " = 1\n", "ok.toml"));
  const std::string many_dots(500, '.');
  const toml::table t = parse_toml("s = \"" + many_dots + "\"\nl = '" + many_dots + "'\nm = \"\"\"\n" + many_dots +
                                       "\\\" \"\"\"\n# " + many_dots + "\nx = [1.5, 2.5, 3.5, 4.5]\n",
                                   "ok.toml");
  EXPECT_EQ(t["s"].value<std::string>().value(), many_dots);
  EXPECT_EQ(t["x"].as_array()->size(), 4u);
  // A line count kept through multi-line strings: the deep key is named on its own line.
  EXPECT_EQ(message_of("m = '''\n\n'''\n" + dotted(200) + " = 1\n").rfind("deep.toml:4:", 0), 0u);
}

}  // namespace
}  // namespace mg
