#pragma once
// `magrains check DIR`: every scene config of DIR simulated (in parallel worker threads),
// rendered (in the calling thread, one GL context) and judged against its goldens; a report
// written. docs/check.md.

#include <atomic>
#include <filesystem>
#include <string>
#include <vector>

#include "check/check_report.hpp"

namespace mg::check {

struct CheckOptions {
  std::filesystem::path dir;
  bool update = false;                // write goldens that are missing or differ
  std::filesystem::path out_dir;      // evidence of failures; empty: DIR/check-out
  std::filesystem::path report;       // .html or .md; empty: OUT/report.html
  int jobs = 0;                       // simulations at once; 0: one per hardware thread
  bool progress = true;               // progress line on stderr
  const std::atomic<bool>* interrupt = nullptr;
};

struct CheckSummary {
  std::vector<CaseReport> cases;      // sorted by name
  std::filesystem::path out_dir, report;
  std::string renderer;               // GL description
  bool interrupted = false;
  int exit_code = 0;                  // 0 all pass, 1 some fail or missing, 2 a bad golden file
};

// Throws InputError before simulating anything when DIR, check.toml, a config or the report
// path is bad; RuntimeFailure when GL is unavailable or an output cannot be written.
CheckSummary run_check(const CheckOptions& options);

// One line per case ("PASS  name (0.42 s)", "FAIL  name: what differs", further lines
// indented) and a last line counting verdicts and naming the report.
std::string summary_text(const CheckSummary& s);

}  // namespace mg::check
