// The check report: every case listed with its verdict and messages, thumbnails linked
// relative to the report's folder ("./" first), HTML-escaped; the exit status 0/1/2.
#include <gtest/gtest.h>

#include "check/check_report.hpp"
#include "check_support.hpp"
#include "core/error.hpp"

namespace mg::check {
namespace {

std::vector<CaseReport> sample_cases(const std::filesystem::path& root) {
  CaseReport pass;
  pass.name = "dd_coulomb";
  pass.verdict = Verdict::Pass;
  pass.golden_png = root / "scenes" / "dd_coulomb.golden.png";
  pass.image_summary = "0 of 262144 pixels differ";
  CaseReport fail;
  fail.name = "tt<seed>";
  fail.verdict = Verdict::Fail;
  fail.messages = {"picture: 412 of 262144 pixels differ", "figures: clusters 30 -> 31 (+-0)"};
  fail.golden_png = root / "scenes" / "tt.golden.png";
  fail.actual_png = root / "out" / "tt.actual.png";
  fail.diff_png = root / "out" / "tt.diff.png";
  fail.figures = {{"clusters", "30", "31", "+-0", true, false}};
  return {pass, fail};
}

TEST(CheckReport, ExitStatusIsZeroOnlyWhenAllPassTwoOnBadGoldens) {
  CaseReport p, f, m, e, n;
  p.verdict = Verdict::Pass, f.verdict = Verdict::Fail, m.verdict = Verdict::Missing;
  e.verdict = Verdict::Error, n.verdict = Verdict::Created;
  EXPECT_EQ(exit_status({p, n}), 0);
  EXPECT_EQ(exit_status({p, f}), 1);
  EXPECT_EQ(exit_status({p, m}), 1);
  EXPECT_EQ(exit_status({f, e}), 2);
}

TEST(CheckReport, HtmlListsCasesWithRelativeThumbnailsAndEscapes) {
  testing::TempDir dir;
  const auto cases = sample_cases(dir.path());
  ReportContext ctx{dir.path() / "scenes", false, Tolerances{}, "llvmpipe"};
  const std::string html = report_html(cases, ctx, dir.path() / "out");
  EXPECT_EQ(html.rfind("<!DOCTYPE html>", 0), 0u);
  EXPECT_NE(html.find("2 scenes: 1 PASS, 1 FAIL"), std::string::npos);
  EXPECT_NE(html.find("tt&lt;seed&gt;"), std::string::npos);
  EXPECT_EQ(html.find("tt<seed>"), std::string::npos);
  EXPECT_NE(html.find("src=\"./tt.actual.png\""), std::string::npos);
  EXPECT_NE(html.find("src=\"./tt.diff.png\""), std::string::npos);
  EXPECT_NE(html.find("src=\"../scenes/dd_coulomb.golden.png\""), std::string::npos);
  EXPECT_NE(html.find("figures: clusters 30 -&gt; 31 (+-0)"), std::string::npos);
  EXPECT_NE(html.find("class=\"differs\""), std::string::npos);
  // Failures come first.
  EXPECT_LT(html.find("id=\"tt&lt;seed&gt;\""), html.find("id=\"dd_coulomb\""));
}

TEST(CheckReport, MarkdownAndFileWrittenByExtension) {
  testing::TempDir dir;
  const auto cases = sample_cases(dir.path());
  ReportContext ctx{dir.path() / "scenes", true, Tolerances{}, "llvmpipe"};
  write_report(dir.path() / "out" / "r.md", cases, ctx);
  const std::string md = testing::read_text(dir.path() / "out" / "r.md");
  EXPECT_EQ(md.rfind("# magrains check --update", 0), 0u);
  EXPECT_NE(md.find("![diff](./tt.diff.png)"), std::string::npos);
  EXPECT_NE(md.find("| clusters | 30 | **31** | +-0 |"), std::string::npos);
  write_report(dir.path() / "r.html", cases, ctx);
  EXPECT_NE(testing::read_text(dir.path() / "r.html").find("<html>"), std::string::npos);
  EXPECT_THROW(validate_report_path("report.pdf"), InputError);
  EXPECT_NO_THROW(validate_report_path("report.htm"));
}

}  // namespace
}  // namespace mg::check
