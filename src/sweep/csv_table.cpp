#include "sweep/csv_table.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "core/error.hpp"
#include "core/text_file.hpp"

namespace mg::sweep {

int CsvTable::column(const std::string& name) const {
  for (std::size_t i = 0; i < header.size(); ++i)
    if (header[i] == name) return static_cast<int>(i);
  throw InputError(source + ": missing column " + name);
}

bool CsvTable::has_column(const std::string& name) const {
  for (const auto& h : header)
    if (h == name) return true;
  return false;
}

double CsvTable::finite(std::size_t row, int col) const {
  const double v = number(row, col);
  if (std::isnan(v))
    throw InputError(one_line(source + ":" + std::to_string(row + 2) + ": " + header[col] +
                              ": not a finite number (" + excerpt(rows.at(row).at(static_cast<std::size_t>(col)), 40) + ")"));
  return v;
}

double CsvTable::number(std::size_t row, int col) const {
  const std::string& s = rows.at(row).at(static_cast<std::size_t>(col));
  if (s.empty() || s == "nan") return NAN;
  try {
    std::size_t used = 0;
    const double v = std::stod(s, &used);
    if (used == s.size() && !std::isinf(v)) return v;
    if (used == s.size())  // never written by the tables: an inf would be drawn off the figure
      throw InputError(one_line(source + ":" + std::to_string(row + 2) + ": " + header[col] + ": not a finite number (" +
                                excerpt(s, 40) + ")"));
  } catch (const std::invalid_argument&) {
  } catch (const std::out_of_range&) {
  }
  throw InputError(one_line(source + ":" + std::to_string(row + 2) + ": " + header[col] + ": not a number (" +
                            excerpt(s, 40) + ")"));
}

std::string csv_number(double v) {
  if (std::isnan(v)) return "nan";
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.10g", v);
  return buf;
}

bool is_formula_cell(const std::string& s) {
  if (s.empty() || std::string_view("=+-@\t\r").find(s[0]) == std::string_view::npos) return false;
  char* end = nullptr;
  (void)std::strtod(s.c_str(), &end);  // a number ("-0.5", "+1e3", "-inf") is not a formula
  return end != s.c_str() + s.size();
}

std::string csv_cell(const std::string& s) {
  const std::string text = is_formula_cell(s) ? "'" + s : s;
  if (text.find_first_of(",\"\n\r") == std::string::npos) return text;
  std::string out = "\"";
  for (char c : text) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

CsvTable parse_csv(std::string_view text, const std::string& source) {
  CsvTable t;
  t.source = source;
  std::vector<std::string> row;
  std::string cell;
  bool quoted = false, any = false;
  int line = 1, row_line = 1;  // the line a row starts on
  auto end_row = [&] {
    row.push_back(cell);
    // The tables this reads hold labels and numbers; a control character (a line break in a
    // quoted cell) would reach a gnuplot script or a folder name.
    for (const std::string& c : row)
      if (has_control_character(c))
        throw InputError(source + ":" + std::to_string(row_line) + ": a cell holds a control character: \"" +
                         excerpt(one_line(c), 40) + "\"");
    cell.clear();
    if (t.header.empty()) t.header = row;
    else if (row.size() != t.header.size())
      throw InputError(source + ":" + std::to_string(line) + ": expected " + std::to_string(t.header.size()) +
                       " cells, found " + std::to_string(row.size()));
    else t.rows.push_back(row);
    row.clear();
    any = false;
  };
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (quoted) {
      if (c == '"' && i + 1 < text.size() && text[i + 1] == '"') cell += '"', ++i;
      else if (c == '"') quoted = false;
      else cell += c;
      continue;
    }
    if (c == '"') quoted = true, any = true;
    else if (c == ',') row.push_back(cell), cell.clear(), any = true;
    else if (c == '\n') {
      if (any || !cell.empty()) end_row();
      ++line;
      row_line = line;
    } else if (c != '\r') cell += c, any = true;
  }
  if (any || !cell.empty()) end_row();
  if (t.header.empty()) throw InputError(source + ": empty table");
  return t;
}

CsvTable load_csv(const std::string& path) {
  return parse_csv(read_text_file(path, "table", std::size_t{1} << 30), path);
}

}  // namespace mg::sweep
