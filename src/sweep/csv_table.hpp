#pragma once
// A small CSV reader for the tables the sweep writes (header row, quoted cells allowed).

#include <string>
#include <string_view>
#include <vector>

namespace mg::sweep {

struct CsvTable {
  std::string source;                     // file path, for messages
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  // Index of column `name`; throws InputError "<source>: missing column <name>".
  int column(const std::string& name) const;
  bool has_column(const std::string& name) const;
  // The cell as a number (NaN for "nan" or empty: what the tables write for an undefined
  // spread); throws InputError naming the line and column for text or an infinite value.
  double number(std::size_t row, int col) const;
  // The same, refusing "nan" too: for the columns a figure draws as positions (a mean, an
  // axis value), where the tables never write nan; spreads keep number() (a one-seed point
  // has no sd).
  double finite(std::size_t row, int col) const;
};

// A number as the sweep tables write it: "%.10g", "nan" for NaN.
std::string csv_number(double v);
// Whether a text cell would be taken as a formula by a spreadsheet: it starts with = + - @, a
// tab or a carriage return, and is not a number ("-0.5" is one, "-cmd" and "=1+2" are not).
bool is_formula_cell(const std::string& s);
// A text cell as written (RFC 4180): a formula cell neutralised by a leading ' (OWASP's
// advice), then quoted (quotes doubled) when it holds a comma, a quote, a CR or an LF. The
// one way every text cell of a table the tool writes is made.
std::string csv_cell(const std::string& s);

CsvTable parse_csv(std::string_view text, const std::string& source);
CsvTable load_csv(const std::string& path);

}  // namespace mg::sweep
