#include "sweep/gnuplot.hpp"

#include <cstdio>
#include <string>
#include <vector>

#include "core/atomic_file.hpp"
#include "core/child_process.hpp"
#include "core/error.hpp"
#include "core/text_file.hpp"

namespace mg::sweep {
namespace fs = std::filesystem;
namespace {

// Runs gnuplot with `args`; its stdout and stderr, interleaved, in ChildResult::out.
ChildResult run_gnuplot(std::vector<std::string> args) {
  ChildCommand c;
  c.argv = {"gnuplot"};
  c.argv.insert(c.argv.end(), args.begin(), args.end());
  c.err = ChildStream::same_as_out();
  return run_child(c);
}

std::string first_line(const std::string& s) {
  std::string line;
  for (char c : s) {
    if (c == '\n') {
      if (line.find_first_not_of(" \t^") != std::string::npos) return line;
      line.clear();
    } else line += c;
  }
  return line;
}

// gnuplot's SVG gives its root element a width and height in user units (one a point here,
// terminal_line): they become the printed size in cm, the viewBox left as it is, so that a
// reader prints it at that size and its text at its size in points.
void set_svg_page_size(const fs::path& svg, const PrintPage& page) {
  std::string text = read_text_file(svg.string(), "the SVG gnuplot wrote", 64 << 20);
  const auto root = text.find("<svg");
  const auto close = root == std::string::npos ? root : text.find('>', root);
  if (close == std::string::npos) throw RuntimeFailure(svg.string() + ": gnuplot wrote no <svg> element");
  std::string head = text.substr(root, close - root);
  char width[48], height[48];
  std::snprintf(width, sizeof width, "width=\"%.4gcm\"", page.width_cm);
  std::snprintf(height, sizeof height, "height=\"%.4gcm\"", page.height_cm);
  for (const auto& [key, value] : {std::pair{std::string("width=\""), std::string(width)},
                                   std::pair{std::string("height=\""), std::string(height)}}) {
    const auto at = head.find(" " + key);
    if (at == std::string::npos) throw RuntimeFailure(svg.string() + ": gnuplot's <svg> has no " + key + "...\"");
    const auto end = head.find('"', at + 1 + key.size());
    head.replace(at + 1, end + 1 - (at + 1), value);
  }
  text.replace(root, close - root, head);
  write_file_atomically(svg, text);
}

}  // namespace

void render_with_gnuplot(const fs::path& png, PlotFormat format,
                         const std::function<GnuplotFigure(const std::string&, const std::string&)>& make) {
  const std::string terminal = terminal_name(format);
  const ChildResult probe = run_gnuplot({"-e", "set terminal " + terminal});
  if (probe.start_error)
    throw RuntimeFailure("gnuplot not found: `magrains plot` needs gnuplot with the " + terminal +
                         " terminal (Debian/Ubuntu: apt-get install gnuplot-nox)");
  if (probe.status != 0)
    throw RuntimeFailure("gnuplot has no " + terminal + " terminal: " + first_line(probe.out) +
                         " (Debian/Ubuntu: gnuplot-nox provides it)");
  const fs::path dir = png.parent_path().empty() ? fs::path(".") : png.parent_path();
  ensure_directory(dir);
  const std::string stem = png.stem().string();
  // The data is the same in every format; the script names its format ("fig3.png.gp"), so
  // that a PDF drawn beside a PNG keeps the PNG's script.
  const fs::path data = dir / (stem + ".dat"), script = dir / (png.filename().string() + ".gp");
  // The saved script names its neighbours by file name (run it from that folder).
  const GnuplotFigure saved = make(data.filename().string(), png.filename().string());
  write_file_atomically(data, saved.data);
  write_file_atomically(script, saved.script);
  produce_file_atomically(png, [&](const fs::path& tmp) {
    const GnuplotFigure run = make(data.string(), tmp.string());
    TemporaryFile run_script(dir / (stem + ".run.gp"));  // removed when it goes out of scope
    run_script.write(run.script);
    run_script.close();
    const ChildResult drawn = run_gnuplot({run_script.path().string()});
    std::error_code ec;
    if (drawn.status != 0 || fs::file_size(tmp, ec) == 0 || ec)  // created empty: gnuplot wrote nothing
      throw RuntimeFailure("gnuplot failed on " + script.string() + ": " + first_line(drawn.out));
    if (format == PlotFormat::Svg && run.page.width_cm > 0) set_svg_page_size(tmp, run.page);
  });
}

}  // namespace mg::sweep
