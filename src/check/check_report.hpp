#pragma once
// What a check found for each scene, and the report listing it: HTML with thumbnails of the
// golden, actual and diff pictures (opens in any browser), or Markdown. GL-free.

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "check/check_figures.hpp"
#include "check/check_tolerances.hpp"

namespace mg::check {

enum class Verdict {
  Pass,       // picture and figures within tolerance
  Fail,       // something differs (or the run failed)
  Missing,    // no golden to compare with (a failure; --update creates it)
  Error,      // a golden file that cannot be read: bad input
  Created,    // --update: golden written where there was none
  Changed,    // --update: golden rewritten because it differed
  Unchanged,  // --update: golden kept, it still passes
};
std::string_view verdict_name(Verdict v);  // "PASS", "FAIL", "MISSING", "ERROR", "NEW", "CHANGED", "UNCHANGED"

struct CaseReport {
  std::string name;
  Verdict verdict = Verdict::Pass;
  std::vector<std::string> messages;   // one line each: what differs or is wrong
  std::string image_summary;           // "12 of 262144 pixels differ (0.005%), ..." when compared
  std::vector<FigureRow> figures;      // golden and actual side by side, when both exist
  // Pictures to show (empty when there is none): absolute or relative to the working folder.
  std::filesystem::path golden_png, actual_png, diff_png;
  double simulate_s = 0;               // wall seconds of the simulation
};

struct ReportContext {
  std::filesystem::path dir;   // the checked folder
  bool update = false;
  Tolerances tolerances;
  std::string renderer;        // GL version and renderer, e.g. "4.5 ... llvmpipe ..."
};

// Exit status of a whole check: 2 if any Error, else 1 if any Fail or Missing, else 0.
int exit_status(const std::vector<CaseReport>& cases);

// Image links are written relative to `report_dir` (the folder the report is written to).
std::string report_html(const std::vector<CaseReport>& cases, const ReportContext& ctx,
                        const std::filesystem::path& report_dir);
std::string report_markdown(const std::vector<CaseReport>& cases, const ReportContext& ctx,
                            const std::filesystem::path& report_dir);

// Throws InputError unless `path` ends in .html, .htm or .md.
void validate_report_path(const std::filesystem::path& path);
// Writes the report atomically, HTML or Markdown by the file's extension.
void write_report(const std::filesystem::path& path, const std::vector<CaseReport>& cases,
                  const ReportContext& ctx);

}  // namespace mg::check
