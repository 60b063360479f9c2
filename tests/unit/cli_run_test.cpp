// magrains run end to end: outputs, determinism, and bad input at the command line.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "cli_support.hpp"

namespace fs = std::filesystem;

namespace {
using Result = mg::ChildResult;  // status, and stderr in err
using mg::cli_test::run_magrains;
Result run(const std::vector<std::string>& args) { return run_magrains(args); }
std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}
fs::path fresh_dir(const std::string& name) {
  fs::path d = fs::temp_directory_path() / ("mg_cli_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  return d;
}
// `args` with a short scene: 60 grains in a 20 d arena, propelled for 1 s.
std::vector<std::string> short_scene(std::vector<std::string> args) {
  for (const char* a : {"--set", "scene.n_grains=60", "--set", "scene.arena_diameter_d=20.0", "--set",
                        "propulsion.t_off_s=1.0", "--set", "scene.dipole_ratio=3.0"})
    args.push_back(a);
  return args;
}
}  // namespace

// Two runs of one config and seed give byte-identical final.xyz and identical summaries
// (but for the wall-clock figures).
TEST(CliRun, SameConfigAndSeedGiveIdenticalResults) {
  const fs::path a = fresh_dir("det_a"), b = fresh_dir("det_b");
  ASSERT_EQ(run(short_scene({"run", "--seed", "4", "--out", a.string()})).status, 0);
  ASSERT_EQ(run(short_scene({"run", "--seed", "4", "--out", b.string()})).status, 0);
  EXPECT_EQ(slurp(a / "final.xyz"), slurp(b / "final.xyz"));
  EXPECT_EQ(slurp(a / "config.toml"), slurp(b / "config.toml"));
  auto strip_timing = [](std::string s) {
    std::string out;
    std::istringstream in(s);
    for (std::string line; std::getline(in, line);)
      if (line.find("wall_seconds") == std::string::npos && line.find("cpu_seconds") == std::string::npos &&
          line.find("steps_per_second") == std::string::npos &&
          line.find("box2d_step\"") == std::string::npos && line.find("\"magnetic\"") == std::string::npos &&
          line.find("propulsion_friction") == std::string::npos && line.find("readback") == std::string::npos)
        out += line + "\n";
    return out;
  };
  EXPECT_EQ(strip_timing(slurp(a / "summary.json")), strip_timing(slurp(b / "summary.json")));
  EXPECT_NE(slurp(a / "summary.json").find("\"stop_reason\""), std::string::npos);
  // The resolved config reruns the scene exactly.
  const fs::path c = fresh_dir("det_c");
  ASSERT_EQ(run({"run", (a / "config.toml").string(), "--out", c.string()}).status, 0);
  EXPECT_EQ(slurp(a / "final.xyz"), slurp(c / "final.xyz"));
  fs::remove_all(a), fs::remove_all(b), fs::remove_all(c);
}

// Every class of bad config or flag: one line on stderr naming the problem, exit 2, and no
// output folder.
TEST(CliRun, BadInputGivesOneLineExitTwoAndNoOutput) {
  const fs::path bad = fs::temp_directory_path() / "mg_cli_bad.toml";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"[scene]\nn_grains = 0\n", "scene.n_grains: must be >= 1 and <= 5000 (got 0)"},
      {"[scene]\nunknown = 1\n", "scene.unknown: unknown key"},
      {"[physics]\ndt_s = \"fast\"\n", "physics.dt_s: must be a number"},
      {"[scene]\nn_grains = 2000\n", "cannot place 2000 grains"},
      {"[[grains]]\ntype = 1\nx_d = 100.0\ny_d = 0.0\n", "grains[0]: centre (100.000000, 0.000000) lies outside the arena"},
      {"not toml at all [", "mg_cli_bad.toml:1:"},
  };
  for (const auto& [text, expected] : cases) {
    std::ofstream(bad) << text;
    const fs::path out = fresh_dir("bad");
    const Result r = run({"run", bad.string(), "--out", out.string()});
    EXPECT_EQ(r.status, 2) << text;
    EXPECT_NE(r.err.find(expected), std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_FALSE(fs::exists(out)) << text;
  }
  const fs::path out = fresh_dir("badflag");
  for (const std::vector<std::string>& flags : {std::vector<std::string>{"--set", "physics.dt_s=-1"},
                                                std::vector<std::string>{"--seed", "banana"},
                                                std::vector<std::string>{"/no/such/config.toml"}}) {
    std::vector<std::string> args = {"run"};
    args.insert(args.end(), flags.begin(), flags.end());
    args.insert(args.end(), {"--out", out.string()});
    const Result r = run(args);
    EXPECT_EQ(r.status, 2) << mg::cli_test::shown(flags);
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_FALSE(fs::exists(out));
  }
  fs::remove(bad);
}

// An --out that cannot be created or written (a failure of the environment: exit 1, one
// line) is found before the simulation and leaves nothing behind: afterwards it would come
// after the progress line, and the run would be lost.
TEST(CliRun, UnusableOutFolderIsRefusedBeforeSimulating) {
  const fs::path file = fresh_dir("out_is_file");
  std::ofstream(file) << "a file where the folder should be\n";
  for (const fs::path& out : {file, file / "run"}) {
    std::vector<std::string> args = short_scene({"run"});
    args.insert(args.end(), {"--out", out.string()});
    const Result r = run(args);
    EXPECT_EQ(r.status, 1) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_EQ(r.err.rfind("magrains: cannot create folder " + out.string() + ": ", 0), 0u) << r.err;
  }
  fs::remove(file);
}

// Explicit grains that start overlapping are a hard case the solver handles (they are
// pushed apart), so they are accepted, but with a warning naming the overlap: here two
// disks 0.2 d apart overlap by 0.8 d.
TEST(CliRun, OverlappingExplicitGrainsRunWithAWarning) {
  const fs::path cfg = fs::temp_directory_path() / ("mg_cli_overlap_" + std::to_string(::getpid()) + ".toml");
  std::ofstream(cfg) << "[stop]\nt_max_s = 0.05\n[[grains]]\ntype = 1\nx_d = 0.0\ny_d = 0.0\n"
                         "[[grains]]\ntype = 2\nx_d = 0.2\ny_d = 0.0\n";
  const fs::path out = fresh_dir("overlap");
  const Result r = run({"run", cfg.string(), "--out", out.string()});
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.err.rfind("magrains: warning: " + cfg.string() + ": [[grains]] overlap by up to 0.8 d", 0), 0u) << r.err;
  EXPECT_TRUE(fs::exists(out / "final.xyz"));
  fs::remove(cfg), fs::remove_all(out);
}

// magrains analyse on a run folder prints the figures of the run's own summary.json (the
// same analysis of the same final.xyz: equal to 1e-9), and refuses a missing input and
// --json with two inputs in one line with exit 2.
TEST(CliAnalyse, RunFolderGivesTheFiguresOfItsSummary) {
  const fs::path a = fresh_dir("analyse");
  ASSERT_EQ(run(short_scene({"run", "--seed", "2", "--out", a.string()})).status, 0);
  const fs::path csv = a / "analyse.csv";
  mg::ChildCommand analyse = mg::cli_test::magrains_command({"analyse", a.string()});
  analyse.out = mg::ChildStream::into(csv);
  analyse.err = mg::ChildStream::inherit();
  ASSERT_EQ(mg::run_child(analyse).status, 0);
  std::istringstream lines(slurp(csv));
  std::string header, row;
  std::getline(lines, header);
  std::getline(lines, row);
  EXPECT_EQ(header, "source,n_grains,n_type1,k1,k2,k,cluster_count,largest_cluster,monomer_fraction");
  std::vector<std::string> cells;
  std::stringstream ss(row);
  for (std::string c; std::getline(ss, c, ',');) cells.push_back(c);
  ASSERT_EQ(cells.size(), 9u);
  const std::string summary = slurp(a / "summary.json");
  auto json_number = [&](const std::string& key) {
    const auto at = summary.find("\"" + key + "\": ");
    EXPECT_NE(at, std::string::npos) << key;
    return std::stod(summary.substr(at + key.size() + 4));
  };
  EXPECT_NEAR(std::stod(cells[3]), json_number("mean_degree_type1"), 1e-9);
  EXPECT_NEAR(std::stod(cells[6]), json_number("cluster_count"), 1e-9);
  EXPECT_NEAR(std::stod(cells[7]), json_number("largest_cluster"), 1e-9);
  const Result missing = run({"analyse", (a / "nothing.xyz").string()});
  EXPECT_EQ(missing.status, 2);
  EXPECT_NE(missing.err.find("nothing.xyz: no such file"), std::string::npos) << missing.err;
  EXPECT_EQ(std::count(missing.err.begin(), missing.err.end(), '\n'), 1);
  const Result two = run({"analyse", "--json", a.string(), a.string()});
  EXPECT_EQ(two.status, 2);
  EXPECT_NE(two.err.find("--json: takes exactly one input"), std::string::npos) << two.err;
}
