// Regression tests for what fuzzing the readers found (tests/fuzz/, scripts/fuzz-smoke.sh),
// and the fuzz corpus itself: each input is inlined. Criterion throughout: a reader either
// accepts an input or refuses it with mg::InputError, one line naming the file and line.

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "io/xyz.hpp"
#include "scene/config.hpp"
#include "sweep/sweep_spec.hpp"

namespace fs = std::filesystem;

namespace {
const std::string kProperties =
    "Properties=id:I:1:species:S:1:pos:R:3:orientation:R:4:radius:R:1:shape:S:1:mu:R:1:cluster:I:1:degree:I:1:"
    "velo:R:3:omega:R:1:angle:R:1";

// A one-grain state whose cluster (column 13) and degree (column 14) are given as text.
std::string one_grain_state(const std::string& cluster, const std::string& degree) {
  return "1\nLattice=\"10 0 0 0 10 0 0 0 1\" Origin=\"-5 -5 -0.5\" " + kProperties +
         " pbc=\"F F F\" Time=0.5 step=500 arena_sides=40 arena_circumradius_d=5\n"
         "0 type1 0.25 -1 0 0 0 0 1 0.5 disk 1 " + cluster + " " + degree + " 0 0 0 0 0\n";
}

// The message of the InputError that `f` throws ("" if it throws none).
template <class F>
std::string input_error(F f) {
  try {
    f();
  } catch (const mg::InputError& e) {
    return e.what();
  }
  return "";
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

const fs::path kCorpus = fs::path(MAGRAINS_SOURCE_DIR) / "tests/fuzz/corpus";
}  // namespace

// Found by inspection, confirmed by fuzz_xyz under UBSan: a cluster of 1e300 was cast to
// int ("1e+300 is outside the range of representable values of type 'int'", undefined
// behaviour). Cluster and degree columns must now be integers within int.
TEST(HardeningXyz, ClusterOrDegreeOutsideIntIsRefusedNotCast) {
  const std::vector<std::pair<std::string, std::string>> bad = {
      {"1e300", "0"}, {"0", "-1e300"}, {"2147483648", "0"}, {"0", "-2147483649"}, {"1.5", "0"}};
  for (const auto& [cluster, degree] : bad) {
    const std::string msg = input_error([&] { mg::io::read_xyz_text(one_grain_state(cluster, degree), "s.xyz"); });
    const std::string column = cluster != "0" ? "column 13" : "column 14";
    EXPECT_NE(msg.find("s.xyz:3: " + column + " is not an integer"), std::string::npos)
        << cluster << " " << degree << ": " << msg;
  }
  // The extremes of int are still read exactly.
  mg::io::GrainLabels labels;
  mg::io::read_xyz_text(one_grain_state("2147483647", "-2147483648"), "s.xyz", &labels);
  ASSERT_EQ(labels.cluster.size(), 1u);
  EXPECT_EQ(labels.cluster[0], 2147483647);
  EXPECT_EQ(labels.degree[0], -2147483647 - 1);
}

// Found by fuzz_config (a corpus config mutated to "reverse_type1 = fal"): toml++ quotes the
// raw character it saw, here a newline, so the message spanned two lines. Control characters
// of the input are now shown escaped.
TEST(HardeningConfig, SyntaxErrorQuotingANewlineIsOneLine) {
  const std::string msg = input_error([] { mg::parse_config("[physics]\nsleep = fal\n", "c.toml"); });
  EXPECT_EQ(msg, "c.toml:2: Error while parsing boolean: expected 'false', saw 'fal\\n'");
}

// The same class of defect through a TOML string escape, a quoted key and a --set value.
TEST(HardeningConfig, NewlinesAndTabsInValuesKeysAndSetsAreEscapedInMessages) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"[scene]\nmixture = \"D\\nD\"\n", "c.toml:2: scene.mixture: must be one of \"DD\", \"TT\", \"DT\", \"TD\" (got \"D\\nD\")"},
      {"[scene]\n\"a\\nb\" = 1\n", "c.toml:2: scene.a\\nb: unknown key"},
      {"[physics]\nbase_friction = \"x\\ty\\u0001\"\n", "(got \"x\\ty\\x01\")"},
  };
  for (const auto& [text, expected] : cases) {
    const std::string msg = input_error([&] { mg::parse_config(text, "c.toml"); });
    EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
    EXPECT_NE(msg.find(expected), std::string::npos) << msg;
  }
  const std::string msg = input_error([] { mg::parse_config("", "c.toml", {"scene.mixture=\"T\\tT\""}); });
  EXPECT_EQ(msg, "--set scene.mixture: scene.mixture: must be one of \"DD\", \"TT\", \"DT\", \"TD\" (got \"T\\tT\")");
}

// The seed corpus is real files: every config is accepted and round-trips through to_toml
// exactly, every state is read and round-trips through write_xyz_frame exactly (the
// criteria the fuzz targets check). tests/fuzz/make-corpus.sh regenerates it.
TEST(HardeningCorpus, EverySeedIsAcceptedAndRoundTripsExactly) {
  int configs = 0, states = 0;
  for (const auto& e : fs::directory_iterator(kCorpus / "config")) {
    std::string text = slurp(e.path());
    std::vector<std::string> sets;
    if (const auto m = text.find("\n#--set\n"); m != std::string::npos) {
      std::istringstream rest(text.substr(m + 8));
      for (std::string line; std::getline(rest, line);) sets.push_back(line);
      text.resize(m);
    }
    const mg::SceneConfig c = mg::parse_config(text, e.path().string(), sets);
    const std::string once = mg::to_toml(c);
    EXPECT_EQ(mg::to_toml(mg::parse_config(once, "again")), once) << e.path();
    ++configs;
  }
  for (const auto& e : fs::directory_iterator(kCorpus / "xyz")) {
    mg::io::GrainLabels labels;
    const mg::State s = mg::io::read_xyz_file(e.path(), &labels);
    EXPECT_FALSE(s.grains.empty()) << e.path();
    std::ostringstream once, twice;
    mg::io::write_xyz_frame(once, s, labels);
    mg::io::GrainLabels labels2;
    mg::io::write_xyz_frame(twice, mg::io::read_xyz_text(once.str(), "again", &labels2), labels2);
    EXPECT_EQ(twice.str(), once.str()) << e.path();
    ++states;
  }
  for (const auto& e : fs::directory_iterator(kCorpus / "sweep")) {
    const mg::sweep::SweepSpec spec = mg::sweep::load_sweep_file(e.path().string());
    EXPECT_FALSE(spec.seeds.empty()) << e.path();
  }
  EXPECT_GE(configs, 10);
  EXPECT_GE(states, 6);
}

// Found by fuzz_sweep: the sweep reader quoted input verbatim, so a string with "\n" or a
// syntax error quoting a newline gave a message of several lines. Control characters are
// now shown escaped (mg::one_line), as the scene reader does.
TEST(HardeningSweep, MessagesQuotingNewlinesAreOneLine) {
  const std::vector<std::string> inputs = {
      "[sweep]\nmixture = [\"DD\", \"\\n\"]\n",  // fuzz_sweep: "unknown mixture \n (allowed: ...)"
      "[sweep]\nmixture = n\n",                  // fuzz_sweep: "expected 'nan', saw 'n\n'"
  };
  for (const auto& text : inputs) {
    const std::string msg = input_error([&] { mg::sweep::parse_sweep(text, "s.toml", "."); });
    EXPECT_FALSE(msg.empty()) << text;
    EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
  }
}

// Found by scripts/bad-inputs.sh: `magrains run FOLDER` ran the default scene (exit 0), since
// a folder opens as an empty stream on Linux; a folder as a state said "holds no state".
TEST(HardeningReaders, AFolderGivenAsConfigOrStateIsRefusedByName) {
  const fs::path dir = fs::temp_directory_path() / ("mg_hardening_folder_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  EXPECT_EQ(input_error([&] { mg::load_config_file(dir.string()); }), dir.string() + ": is a folder, not a config file");
  EXPECT_EQ(input_error([&] { mg::io::read_xyz_file(dir); }), dir.string() + ": is a folder, not a state file");
  fs::remove_all(dir);
}

// Found by scripts/bad-inputs.sh: an unknown section that only --set introduced was blamed on
// the config ("default: sceen: unknown section"); the message now names the --set.
TEST(HardeningReaders, UnknownSectionFromSetNamesTheSet) {
  EXPECT_EQ(input_error([] { mg::parse_config("", "default", {"sceen.n_grains=10"}); }),
            "--set sceen.n_grains: sceen: unknown section (allowed: scene, physics, propulsion, stop, output, [[grains]], [[types]])");
  // A section the file already has is still blamed on the file.
  EXPECT_EQ(input_error([] { mg::parse_config("[sceen]\nx = 1\n", "c.toml", {"sceen.n_grains=10"}); }),
            "c.toml:1: sceen: unknown section (allowed: scene, physics, propulsion, stop, output, [[grains]], [[types]])");
}
