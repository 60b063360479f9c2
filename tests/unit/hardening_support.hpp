#pragma once
// Helpers of the hardening tests: run the magrains binary, mount a small tmpfs, and check
// that the files of a run folder are complete.

#include <sys/mount.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli_support.hpp"
#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "io/xyz.hpp"
#include "scene/config.hpp"
#include "sweep/csv_table.hpp"
#include "sweep/series_figure.hpp"

namespace mg::hardening {
namespace fs = std::filesystem;

inline std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// A fresh, empty folder under the temporary directory, unique to this process.
inline fs::path fresh_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("mg_hardening_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

using cli_test::magrains_command;  // `magrains args...`: stdout to /dev/null, stderr captured

struct Outcome {
  int status = -1;   // exit status, or -1 when killed by a signal
  std::string err;   // all of stderr
  std::string last_line;  // its last non-empty line (progress lines come before)
};

// How a child started with magrains_command() ended.
inline Outcome outcome_of(const ChildResult& r) {
  Outcome o;
  o.status = r.status;
  o.err = r.err;
  std::istringstream in(o.err);
  for (std::string line; std::getline(in, line);) {
    const auto cr = line.rfind('\r');  // a progress bar redraws with \r
    if (cr != std::string::npos) line = line.substr(cr + 1);
    if (!line.empty()) o.last_line = line;
  }
  return o;
}

inline Outcome run_magrains(const std::vector<std::string>& args) { return outcome_of(run_child(magrains_command(args))); }

// A tmpfs mounted on `dir` for the lifetime of the object (needs root or CAP_SYS_ADMIN);
// `error` says why not when mounting fails.
class TmpfsMount {
 public:
  TmpfsMount(const fs::path& dir, const std::string& options, unsigned long flags = 0) : dir_(dir) {
    if (::mount("tmpfs", dir.c_str(), "tmpfs", flags, options.c_str()) == 0) mounted_ = true;
    else error = std::string("mount -t tmpfs -o ") + options + " " + dir.string() + ": " + std::strerror(errno);
  }
  ~TmpfsMount() {
    if (mounted_) ::umount2(dir_.c_str(), MNT_DETACH);
  }
  TmpfsMount(const TmpfsMount&) = delete;
  TmpfsMount& operator=(const TmpfsMount&) = delete;
  bool ok() const { return mounted_; }
  std::string error;

 private:
  fs::path dir_;
  bool mounted_ = false;
};

// The names a run folder may hold, and its temporary names ".NAME.tmp.XXXXXXXXXX".
inline const std::vector<std::string>& run_file_names() {
  static const std::vector<std::string> names = {"config.toml", "final.xyz", "summary.json", "trajectory.xyz",
                                                 "series.csv"};
  return names;
}
// Whether a kill test makes another attempt: the planned count first, then more (up to 4x
// planned) until half of the planned kills landed. The kill moments are drawn against the
// first run's time; when the machine's load drops, later runs finish before most of them.
inline bool another_kill(int attempts, int killed, int planned) {
  return (attempts < planned || killed < planned / 2) && attempts < 4 * planned;
}

inline bool is_temporary_name(const std::string& name) {
  static const std::regex tmp(R"(\.(config\.toml|final\.xyz|summary\.json|trajectory\.xyz|series\.csv)\.tmp\.[0-9a-z]{10})");
  return std::regex_match(name, tmp);
}

// "" when `file` (one of run_file_names()) is complete: it parses with the tool's own
// reader; otherwise what is wrong.
inline std::string incomplete_reason(const fs::path& file) {
  const std::string name = file.filename().string();
  try {
    if (name == "config.toml") {
      (void)load_config_file(file.string());
    } else if (name == "final.xyz" || name == "trajectory.xyz") {
      if (io::read_xyz_file(file).grains.empty()) return "no grains";
    } else if (name == "summary.json") {
      const auto j = nlohmann::json::parse(slurp(file));
      if (!j.contains("stop_reason") || !j.contains("analysis")) return "lacks stop_reason or analysis";
    } else if (name == "series.csv") {
      const sweep::CsvTable t = sweep::load_csv(file.string());
      if (!sweep::is_series_table(t) || t.rows.empty()) return "not a series table with rows";
    } else {
      return "not a file of a run folder";
    }
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

}  // namespace mg::hardening
