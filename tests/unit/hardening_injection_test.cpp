// Injection into the tables and reports: a CSV text cell is quoted by RFC 4180 and a
// formula cell neutralised (numbers untouched); file names become "./"-relative,
// percent-encoded links; Markdown and XML text are escaped; control characters never make
// an SVG that is not well-formed.
#include <gtest/gtest.h>

#include "check/check_report.hpp"
#include "core/xml_text.hpp"
#include "sweep/csv_table.hpp"

namespace mg {
namespace {

TEST(HardeningInjection, CsvFormulaCellsAreNeutralisedNumbersAreNot) {
  EXPECT_EQ(sweep::csv_cell("=cmd|' /C calc'!A0"), "'=cmd|' /C calc'!A0");
  EXPECT_EQ(sweep::csv_cell("@SUM(A1)"), "'@SUM(A1)");
  EXPECT_EQ(sweep::csv_cell("+1+1"), "'+1+1");
  EXPECT_EQ(sweep::csv_cell("-cmd"), "'-cmd");
  EXPECT_EQ(sweep::csv_cell("-0.5"), "-0.5");
  EXPECT_EQ(sweep::csv_cell("+1e3"), "+1e3");
  EXPECT_EQ(sweep::csv_cell("DD_mu1_phi1"), "DD_mu1_phi1");
  EXPECT_EQ(sweep::csv_cell(""), "");
}

TEST(HardeningInjection, CsvCellsWithCommasQuotesAndLineBreaksAreQuotedByRfc4180) {
  EXPECT_EQ(sweep::csv_cell("a,b"), "\"a,b\"");
  EXPECT_EQ(sweep::csv_cell("say \"hi\""), "\"say \"\"hi\"\"\"");
  EXPECT_EQ(sweep::csv_cell("DD\n=cmd|x"), "\"DD\n=cmd|x\"");
  EXPECT_EQ(sweep::csv_cell("a\rb"), "\"a\rb\"");
  EXPECT_EQ(sweep::csv_cell("=1,2"), "\"'=1,2\"");
  // Read back as one cell each.
  const auto t = sweep::parse_csv("a,b\n" + sweep::csv_cell("x,y") + "," + sweep::csv_cell("q\"q") + "\n", "t.csv");
  ASSERT_EQ(t.rows.size(), 1u);
  EXPECT_EQ(t.rows[0], (std::vector<std::string>{"x,y", "q\"q"}));
}

TEST(HardeningInjection, LinksAreDotSlashRelativeAndPercentEncoded) {
  EXPECT_EQ(url_of_path("javascript:alert(document.domain).png"), "./javascript%3Aalert%28document.domain%29.png");
  EXPECT_EQ(url_of_path("../scenes/a b#c?.png"), "../scenes/a%20b%23c%3F.png");
  EXPECT_EQ(url_of_path("/abs/x.png"), "/abs/x.png");
  EXPECT_EQ(url_of_path("tt.diff.png"), "./tt.diff.png");
}

TEST(HardeningInjection, SceneNamesAreEscapedInTheMarkdownAndHtmlReports) {
  check::CaseReport c;
  c.name = "<img src=x onerror=alert(1)>";
  c.verdict = check::Verdict::Fail;
  c.messages = {"[click](javascript:alert(1)) <script>"};
  c.golden_png = "javascript:alert(document.domain).golden.png";
  const check::ReportContext ctx{"scenes", false, check::Tolerances{}, "llvmpipe"};
  const std::string md = check::report_markdown({c}, ctx, ".");
  EXPECT_EQ(md.find("<img"), std::string::npos) << md;
  EXPECT_EQ(md.find("<script>"), std::string::npos) << md;
  EXPECT_EQ(md.find("[click]("), std::string::npos) << md;
  EXPECT_NE(md.find("\\[click\\](javascript:alert(1)) &lt;script&gt;"), std::string::npos) << md;
  EXPECT_NE(md.find("&lt;img src=x onerror=alert(1)&gt;"), std::string::npos) << md;
  const std::string html = check::report_html({c}, ctx, ".");
  EXPECT_EQ(html.find("href=\"javascript:"), std::string::npos) << html;
  EXPECT_NE(html.find("href=\"./javascript%3Aalert"), std::string::npos) << html;
  EXPECT_EQ(html.find("<img src=x"), std::string::npos);
}

TEST(HardeningInjection, ControlCharactersInXmlTextBecomeReplacementCharacters) {
  EXPECT_EQ(escape_xml("a\x01" "b\x1b[31m\x7f<"), "a\xEF\xBF\xBD" "b\xEF\xBF\xBD[31m\xEF\xBF\xBD&lt;");
  EXPECT_EQ(escape_xml("tab\tnew\nline"), "tab\tnew\nline");
}

}  // namespace
}  // namespace mg
