#include "sweep/figure_layout.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace mg::sweep {
namespace {

constexpr double kKeyEntry_cm = 5.0;  // the width one key entry takes (line, marker, words)
constexpr double kKeyLine_cm = 0.42;  // the height of a line of text at kFigureTextPt
constexpr double kCharWidth_em = 0.55;  // DejaVu Sans' mean advance, for the heading's length

std::string number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.5g", v);
  return buf;
}

// Characters of UTF-8 text (continuation bytes not counted); gnuplot's markup counted too.
int length_of(const std::string& s) {
  int n = 0;
  for (unsigned char c : s) n += (c & 0xC0) != 0x80;
  return n;
}

}  // namespace

FigureLayout::FigureLayout(double width_cm, int panels, int max_columns, double panel_aspect,
                           const std::string& heading, int key_entries, bool key_titled) {
  grid_ = panel_grid(width_cm, panels, max_columns, panel_aspect);
  panels_ = panels;
  panel_cm_ = (grid_.page.height_cm - kTitleStrip_cm) / grid_.rows;
  // The heading, broken at spaces into lines that fit.
  const double char_cm = kCharWidth_em * kFigureTextPt / 72 * 2.54;
  const auto fits = [&](const std::string& line) { return length_of(line) * char_cm <= width_cm * 0.95; };
  std::string line, word;
  for (std::size_t k = 0; k <= heading.size(); ++k) {
    if (k < heading.size() && heading[k] != ' ') {
      word += heading[k];
      continue;
    }
    if (!line.empty() && !fits(line + " " + word)) heading_lines_.push_back(line), line.clear();
    line += (line.empty() ? "" : " ") + word;
    word.clear();
  }
  if (!line.empty()) heading_lines_.push_back(line);
  heading_cm_ = kTitleStrip_cm + (static_cast<double>(heading_lines_.size()) - 1) * kKeyLine_cm;
  // The key: in an empty cell of the grid, or in a strip of its own.
  key_in_cell_ = key_entries > 0 && grid_.rows * grid_.columns > panels;
  key_columns_ = std::max(1, std::min(key_entries, static_cast<int>(std::floor(width_cm / kKeyEntry_cm))));
  const int key_lines = key_entries > 0 ? (key_entries + key_columns_ - 1) / key_columns_ + (key_titled ? 1 : 0) : 0;
  key_cm_ = key_lines > 0 && !key_in_cell_ ? key_lines * kKeyLine_cm + 0.3 : 0;
  page_ = {width_cm, grid_.rows * panel_cm_ + heading_cm_ + key_cm_};
}

std::string FigureLayout::place(int index, const std::string& xlabel, const std::string& ylabel) const {
  const int r = index / grid_.columns, c = index % grid_.columns;
  const double x = static_cast<double>(c) / grid_.columns, w = 1.0 / grid_.columns;
  const double y = (key_cm_ + (grid_.rows - 1 - r) * panel_cm_) / page_.height_cm, h = panel_cm_ / page_.height_cm;
  const bool bottom = index + grid_.columns >= panels_;  // no panel below it
  std::string s = "set origin " + number(x) + "," + number(y) + "\nset size " + number(w) + "," + number(h) + "\n";
  s += bottom ? "set xlabel " + xlabel + "\n" : "unset xlabel\n";
  s += c == 0 ? "set ylabel " + ylabel + "\n" : "unset ylabel\n";
  return s;
}

std::string FigureLayout::key(const std::vector<KeyEntry>& entries, const std::string& key_title) const {
  if (entries.empty()) return "";
  std::string where;
  if (key_in_cell_) {  // the first empty cell
    const int r = panels_ / grid_.columns, c = panels_ % grid_.columns;
    where = "set origin " + number(static_cast<double>(c) / grid_.columns) + "," +
            number((grid_.rows - 1 - r) * panel_cm_ / page_.height_cm) + "\nset size " + number(1.0 / grid_.columns) +
            "," + number(panel_cm_ / page_.height_cm) + "\nset key center center vertical reverse Left samplen 1.5 width 0";
  } else {
    where = "set origin 0,0\nset size 1," + number(key_cm_ / page_.height_cm) +
            "\nset key center center horizontal maxcols " + std::to_string(key_columns_) + " samplen 2.5 width 1";
  }
  std::string s = where + "\n"
                  "unset border\nunset tics\nunset xlabel\nunset ylabel\nunset grid\nunset title\nunset logscale\n"
                  "set xrange [0:1]\nset yrange [0:1]\n";
  if (!key_title.empty()) s += "set key title " + key_title + "\n";
  for (std::size_t i = 0; i < entries.size(); ++i)
    s += (i == 0 ? "plot " : ", \\\n     ") + std::string("NaN with ") + entries[i].with + " " +
         gnuplot_style(entries[i].style) + " title " + entries[i].title;
  return s + "\n";
}

std::string FigureLayout::heading() const {
  std::string s;
  for (std::size_t i = 0; i < heading_lines_.size(); ++i)
    s += (i == 0 ? "" : ".\"\\n\".") + gnuplot_string(heading_lines_[i]);
  return s.empty() ? "''" : s;
}

std::string ytics_for(double top) {
  const double raw = top / 5;
  const double p = std::pow(10.0, std::floor(std::log10(raw)));
  double step = 10 * p;
  for (double m : {1.0, 2.0, 2.5, 5.0})
    if (m * p >= raw) {
      step = m * p;
      break;
    }
  return "set ytics " + number(step) + "\n";
}

}  // namespace mg::sweep
