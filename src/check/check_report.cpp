#include "check/check_report.hpp"

#include <algorithm>
#include <cstdio>
#include <sstream>

#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "core/xml_text.hpp"

namespace mg::check {
namespace {

std::string escape_html(std::string_view s) { return escape_xml(s); }

// Text from the inputs (scene names, messages, figures) in Markdown: HTML's & < > as
// entities (Markdown passes raw HTML through) and the marks of links, code, emphasis and table
// cells backslash-escaped, so a scene named "<img src=x onerror=alert(1)>" or
// "[a](javascript:x)" is shown as typed.
std::string escape_md(std::string_view s) {
  std::string out;
  for (char c : s) {
    if (c == '&') out += "&amp;";
    else if (c == '<') out += "&lt;";
    else if (c == '>') out += "&gt;";
    else if (std::string_view("\\`*[]|").find(c) != std::string_view::npos) out += {'\\', c};
    else out += c;
  }
  return out;
}

// A link from the report's folder to `p`, with '/' separators (what browsers expect), as a URL
// (url_of_path: "./" first, unsafe bytes percent-encoded).
std::string link(const std::filesystem::path& p, const std::filesystem::path& report_dir) {
  std::error_code ec;
  const std::filesystem::path abs = std::filesystem::absolute(p, ec);
  const std::filesystem::path base = std::filesystem::absolute(report_dir.empty() ? "." : report_dir, ec);
  std::filesystem::path rel = abs.lexically_normal().lexically_relative(base.lexically_normal());
  if (rel.empty()) rel = abs;
  return url_of_path(rel.generic_string());
}

bool is_bad(Verdict v) { return v == Verdict::Fail || v == Verdict::Missing || v == Verdict::Error; }

std::string counts_line(const std::vector<CaseReport>& cases) {
  int n[7] = {0, 0, 0, 0, 0, 0, 0};
  for (const CaseReport& c : cases) ++n[static_cast<int>(c.verdict)];
  std::string s;
  const Verdict order[] = {Verdict::Pass, Verdict::Fail, Verdict::Missing, Verdict::Error,
                           Verdict::Created, Verdict::Changed, Verdict::Unchanged};
  for (Verdict v : order)
    if (n[static_cast<int>(v)] > 0)
      s += (s.empty() ? "" : ", ") + std::to_string(n[static_cast<int>(v)]) + " " + std::string(verdict_name(v));
  return std::to_string(cases.size()) + " scenes: " + s;
}

std::string tolerances_line(const Tolerances& t) {
  char buf[400];
  std::snprintf(buf, sizeof buf,
                "image %dx%d px, yiq_threshold %g, max_diff_fraction %g, max_diff_grain_fraction %g%s; "
                "k1_abs %g, k2_abs %g, "
                "cluster_count_abs %d, largest_cluster_abs %d, shape_count_abs %d",
                t.image_size_px, t.image_size_px, t.yiq_threshold, t.max_diff_fraction, t.max_diff_grain_fraction,
                t.include_antialiasing ? " (anti-aliasing counted)" : "", t.k1_abs, t.k2_abs,
                t.cluster_count_abs, t.largest_cluster_abs, t.shape_count_abs);
  return buf;
}

const char* kCss = R"(body{font-family:sans-serif;margin:2em;color:#222}
table{border-collapse:collapse}td,th{border:1px solid #ccc;padding:4px 8px;vertical-align:top;text-align:left}
.case{border:1px solid #bbb;border-radius:6px;margin:1em 0;padding:0.6em 1em}
.badge{display:inline-block;padding:2px 8px;border-radius:4px;color:#fff;font-weight:bold;margin-right:0.6em}
.PASS,.UNCHANGED{background:#2a7d2a}.FAIL,.MISSING,.ERROR{background:#b22222}.NEW,.CHANGED{background:#c77c00}
figure{display:inline-block;margin:0.4em 1em 0.4em 0;text-align:center}figure img{width:200px;height:200px;border:1px solid #999}
.msg{font-family:monospace;color:#b22222}.differs{color:#b22222;font-weight:bold}.muted{color:#777}
)";

void html_figure(std::ostringstream& os, const std::filesystem::path& p, const char* caption,
                 const std::filesystem::path& report_dir) {
  if (p.empty()) return;
  const std::string href = escape_html(link(p, report_dir));
  os << "<figure><a href=\"" << href << "\"><img src=\"" << href << "\" alt=\"" << caption
     << "\"></a><figcaption>" << caption << "</figcaption></figure>\n";
}

}  // namespace

std::string_view verdict_name(Verdict v) {
  switch (v) {
    case Verdict::Pass: return "PASS";
    case Verdict::Fail: return "FAIL";
    case Verdict::Missing: return "MISSING";
    case Verdict::Error: return "ERROR";
    case Verdict::Created: return "NEW";
    case Verdict::Changed: return "CHANGED";
    case Verdict::Unchanged: return "UNCHANGED";
  }
  return "?";
}

int exit_status(const std::vector<CaseReport>& cases) {
  if (std::any_of(cases.begin(), cases.end(), [](const CaseReport& c) { return c.verdict == Verdict::Error; }))
    return kExitInputError;
  if (std::any_of(cases.begin(), cases.end(), [](const CaseReport& c) { return is_bad(c.verdict); }))
    return 1;
  return 0;
}

std::string report_html(const std::vector<CaseReport>& cases, const ReportContext& ctx,
                        const std::filesystem::path& report_dir) {
  std::ostringstream os;
  os << "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>magrains check: "
     << escape_html(ctx.dir.string()) << "</title>\n<style>" << kCss << "</style></head><body>\n";
  os << "<h1>magrains check" << (ctx.update ? " --update" : "") << ": " << escape_html(ctx.dir.string())
     << "</h1>\n<p><b>" << escape_html(counts_line(cases)) << "</b></p>\n";
  os << "<p class=\"muted\">Tolerances: " << escape_html(tolerances_line(ctx.tolerances)) << "<br>Renderer: "
     << escape_html(ctx.renderer) << "</p>\n";
  // Summary table first, failures first.
  std::vector<const CaseReport*> order;
  for (const CaseReport& c : cases) order.push_back(&c);
  std::stable_sort(order.begin(), order.end(),
                   [](const CaseReport* a, const CaseReport* b) { return is_bad(a->verdict) && !is_bad(b->verdict); });
  os << "<table><tr><th>scene</th><th>verdict</th><th>picture</th><th>simulated in</th></tr>\n";
  for (const CaseReport* c : order) {
    const std::string v(verdict_name(c->verdict));
    char secs[32];
    std::snprintf(secs, sizeof secs, "%.2f s", c->simulate_s);
    os << "<tr><td><a href=\"#" << escape_html(c->name) << "\">" << escape_html(c->name)
       << "</a></td><td><span class=\"badge " << v << "\">" << v << "</span></td><td>"
       << escape_html(c->image_summary) << "</td><td>" << secs << "</td></tr>\n";
  }
  os << "</table>\n";
  for (const CaseReport* c : order) {
    const std::string v(verdict_name(c->verdict));
    os << "<div class=\"case\" id=\"" << escape_html(c->name) << "\"><h2><span class=\"badge " << v << "\">" << v
       << "</span>" << escape_html(c->name) << "</h2>\n";
    for (const std::string& m : c->messages) os << "<div class=\"msg\">" << escape_html(m) << "</div>\n";
    html_figure(os, c->golden_png, "golden", report_dir);
    html_figure(os, c->actual_png, "actual", report_dir);
    html_figure(os, c->diff_png, "diff (red: differs, yellow: anti-aliasing)", report_dir);
    if (!c->figures.empty()) {
      os << "<table><tr><th>figure</th><th>golden</th><th>actual</th><th>tolerance</th></tr>\n";
      for (const FigureRow& r : c->figures) {
        const char* cls = !r.compared ? " class=\"muted\"" : r.ok ? "" : " class=\"differs\"";
        os << "<tr" << cls << "><td>" << escape_html(r.name) << "</td><td>" << escape_html(r.golden) << "</td><td>"
           << escape_html(r.actual) << "</td><td>" << escape_html(r.tolerance) << "</td></tr>\n";
      }
      os << "</table>\n";
    }
    os << "</div>\n";
  }
  os << "</body></html>\n";
  return os.str();
}

std::string report_markdown(const std::vector<CaseReport>& cases, const ReportContext& ctx,
                            const std::filesystem::path& report_dir) {
  std::ostringstream os;
  os << "# magrains check" << (ctx.update ? " --update" : "") << ": " << escape_md(ctx.dir.string()) << "\n\n"
     << "**" << counts_line(cases) << "**\n\n"
     << "Tolerances: " << tolerances_line(ctx.tolerances) << "  \nRenderer: " << escape_md(ctx.renderer) << "\n\n"
     << "| scene | verdict | picture | messages |\n|---|---|---|---|\n";
  for (const CaseReport& c : cases) {
    std::string msgs;
    for (const std::string& m : c.messages) msgs += (msgs.empty() ? "" : "<br>") + escape_md(m);
    os << "| [" << escape_md(c.name) << "](#" << percent_encode(c.name) << ") | " << verdict_name(c.verdict) << " | "
       << escape_md(c.image_summary) << " | " << msgs << " |\n";
  }
  for (const CaseReport& c : cases) {
    os << "\n## " << escape_md(c.name) << "\n\n**" << verdict_name(c.verdict) << "**\n\n";
    for (const std::string& m : c.messages) os << "- " << escape_md(m) << "\n";
    std::string pics;
    if (!c.golden_png.empty()) pics += "![golden](" + link(c.golden_png, report_dir) + ") ";
    if (!c.actual_png.empty()) pics += "![actual](" + link(c.actual_png, report_dir) + ") ";
    if (!c.diff_png.empty()) pics += "![diff](" + link(c.diff_png, report_dir) + ")";
    if (!pics.empty()) os << "\n" << pics << "\n";
    if (!c.figures.empty()) {
      os << "\n| figure | golden | actual | tolerance |\n|---|---|---|---|\n";
      for (const FigureRow& r : c.figures)
        os << "| " << escape_md(r.name) << " | " << escape_md(r.golden) << " | "
           << (r.ok ? escape_md(r.actual) : "**" + escape_md(r.actual) + "**") << " | " << escape_md(r.tolerance) << " |\n";
    }
  }
  return os.str();
}

void validate_report_path(const std::filesystem::path& path) {
  const std::string ext = path.extension().string();
  if (ext != ".html" && ext != ".htm" && ext != ".md")
    throw InputError("--report " + path.string() + ": the report must end in .html (or .md for Markdown)");
}

void write_report(const std::filesystem::path& path, const std::vector<CaseReport>& cases,
                  const ReportContext& ctx) {
  validate_report_path(path);
  const std::filesystem::path dir = path.parent_path();
  if (!dir.empty()) ensure_directory(dir);
  const bool md = path.extension() == ".md";
  write_file_atomically(path, md ? report_markdown(cases, ctx, dir) : report_html(cases, ctx, dir));
}

}  // namespace mg::check
