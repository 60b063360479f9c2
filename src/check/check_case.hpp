#pragma once
// Judging one scene: its rendered picture and figures against the goldens beside its config,
// writing the evidence of a failure (actual picture, diff picture, figures side by side) to
// the output folder, or new goldens with --update. GL-free: the picture comes in rendered.

#include <filesystem>
#include <string>

#include "check/check_cases.hpp"
#include "check/check_figures.hpp"
#include "check/check_report.hpp"
#include "check/check_tolerances.hpp"
#include "render/image/image.hpp"

namespace mg::check {

struct JudgeOptions {
  std::filesystem::path out_dir;  // failures write NAME.actual.png, NAME.diff.png, NAME.figures.txt here
  bool update = false;            // write goldens that are missing or differ (or cannot be read)
  std::string update_hint;        // how to create goldens, e.g. "magrains check DIR --update"
};

// The evidence files of a case in the output folder.
std::filesystem::path actual_png_path(const std::filesystem::path& out_dir, const std::string& name);
std::filesystem::path diff_png_path(const std::filesystem::path& out_dir, const std::string& name);
std::filesystem::path figures_txt_path(const std::filesystem::path& out_dir, const std::string& name);

// Verdicts: Pass / Fail / Missing / Error without update; Created / Changed / Unchanged with.
// Without update, goldens are only read; with it, the output folder is not touched.
// `grain_area_px`: one grain's area in the picture (check_image.hpp).
CaseReport judge_case(const CheckCase& c, const Figures& actual_figures, const render::Image& actual_image,
                      double grain_area_px, const Tolerances& t, const JudgeOptions& options);

// A case whose run did not finish properly (unstable, or an exception): Fail with `problem`,
// the picture of the last state written as evidence when given (non-empty).
CaseReport failed_run_case(const CheckCase& c, const std::string& problem, const render::Image* last_image,
                           const JudgeOptions& options);

}  // namespace mg::check
