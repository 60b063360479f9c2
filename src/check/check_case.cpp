#include "check/check_case.hpp"

#include <optional>

#include "check/check_image.hpp"
#include "core/atomic_file.hpp"
#include "core/error.hpp"

namespace mg::check {
namespace {

bool file_exists(const std::filesystem::path& p) {
  std::error_code ec;
  return std::filesystem::exists(p, ec);
}

void remove_if_present(const std::filesystem::path& p) {
  std::error_code ec;
  std::filesystem::remove(p, ec);
}

// Removes the evidence of an earlier failing run, so the folder only shows current failures.
void remove_evidence(const std::filesystem::path& out_dir, const std::string& name) {
  if (out_dir.empty()) return;
  remove_if_present(actual_png_path(out_dir, name));
  remove_if_present(diff_png_path(out_dir, name));
  remove_if_present(figures_txt_path(out_dir, name));
}

void write_goldens(const CheckCase& c, const Figures& f, const render::Image& img) {
  render::write_png(c.golden_png, img);
  write_file_atomically(c.golden_json, golden_json_text(f));
}

}  // namespace

std::filesystem::path actual_png_path(const std::filesystem::path& out_dir, const std::string& name) {
  return out_dir / (name + ".actual.png");
}
std::filesystem::path diff_png_path(const std::filesystem::path& out_dir, const std::string& name) {
  return out_dir / (name + ".diff.png");
}
std::filesystem::path figures_txt_path(const std::filesystem::path& out_dir, const std::string& name) {
  return out_dir / (name + ".figures.txt");
}

CaseReport judge_case(const CheckCase& c, const Figures& actual_figures, const render::Image& actual_image,
                      double grain_area_px, const Tolerances& t, const JudgeOptions& options) {
  CaseReport r;
  r.name = c.name;
  const bool have_png = file_exists(c.golden_png), have_json = file_exists(c.golden_json);

  // Read what goldens there are; an unreadable one is an error (or, with --update, replaced).
  std::optional<render::Image> golden_image;
  std::optional<Figures> golden_figures;
  std::vector<std::string> read_errors;
  if (have_png) {
    try {
      golden_image = render::read_png(c.golden_png);
    } catch (const InputError& e) {
      read_errors.push_back(e.what());
    }
  }
  if (have_json) {
    try {
      golden_figures = read_golden_json(c.golden_json);
    } catch (const InputError& e) {
      read_errors.push_back(e.what());
    }
  }

  // Compare what can be compared.
  std::optional<ImageVerdict> image;
  if (golden_image) {
    image = compare_with_golden(actual_image, *golden_image, c.golden_png, t, grain_area_px);
    if (image->result.same_size) r.image_summary = image->result.summary();
    if (!image->ok) r.messages.push_back(image->message);
  }
  if (golden_figures) {
    r.figures = compare_figures(actual_figures, *golden_figures, t);
    if (!figures_agree(r.figures)) r.messages.push_back("figures: " + failing_figures_line(r.figures));
  }
  const bool agrees = golden_image && golden_figures && image->ok && figures_agree(r.figures);

  if (options.update) {
    r.golden_png = c.golden_png;
    if (agrees) {
      r.verdict = Verdict::Unchanged;
      return r;
    }
    r.verdict = (have_png || have_json) ? Verdict::Changed : Verdict::Created;
    for (const std::string& e : read_errors) r.messages.push_back("replaced unreadable golden: " + e);
    if (!have_png) r.messages.push_back("created " + c.golden_png.string());
    if (!have_json) r.messages.push_back("created " + c.golden_json.string());
    write_goldens(c, actual_figures, actual_image);
    return r;
  }

  if (have_png) r.golden_png = c.golden_png;
  if (!have_png || !have_json) {
    r.verdict = Verdict::Missing;
    std::string files = !have_png && !have_json ? c.golden_png.string() + " and " + c.golden_json.string()
                        : !have_png            ? c.golden_png.string()
                                               : c.golden_json.string();
    const std::string hint = options.update_hint.empty() ? "--update" : options.update_hint;
    r.messages.insert(r.messages.begin(), "missing golden " + files + " (create with: " + hint + ")");
  } else if (!read_errors.empty()) {
    r.verdict = Verdict::Error;
    r.messages.insert(r.messages.begin(), read_errors.begin(), read_errors.end());
  } else {
    r.verdict = agrees ? Verdict::Pass : Verdict::Fail;
  }
  if (r.verdict == Verdict::Pass) {
    remove_evidence(options.out_dir, c.name);
    return r;
  }
  // Evidence of the failure.
  if (!options.out_dir.empty()) {
    ensure_directory(options.out_dir);
    r.actual_png = actual_png_path(options.out_dir, c.name);
    render::write_png(r.actual_png, actual_image);
    if (image && image->result.same_size) {
      r.diff_png = diff_png_path(options.out_dir, c.name);
      render::write_png(r.diff_png, image->result.diff);
    } else {
      remove_if_present(diff_png_path(options.out_dir, c.name));
    }
    std::string text = c.name + " (" + std::string(verdict_name(r.verdict)) + ")\n";
    for (const std::string& m : r.messages) text += m + "\n";
    if (!r.figures.empty()) text += "\n" + figures_table(r.figures);
    write_file_atomically(figures_txt_path(options.out_dir, c.name), text);
  }
  return r;
}

CaseReport failed_run_case(const CheckCase& c, const std::string& problem, const render::Image* last_image,
                           const JudgeOptions& options) {
  CaseReport r;
  r.name = c.name;
  r.verdict = Verdict::Fail;
  r.messages.push_back(problem);
  if (file_exists(c.golden_png)) r.golden_png = c.golden_png;
  if (!options.out_dir.empty()) {
    ensure_directory(options.out_dir);
    remove_evidence(options.out_dir, c.name);
    if (last_image && last_image->width > 0) {
      r.actual_png = actual_png_path(options.out_dir, c.name);
      render::write_png(r.actual_png, *last_image);
    }
    write_file_atomically(figures_txt_path(options.out_dir, c.name), c.name + " (FAIL)\n" + problem + "\n");
  }
  return r;
}

}  // namespace mg::check
