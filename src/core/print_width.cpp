#include "core/print_width.hpp"

#include <cmath>
#include <cstdlib>

#include "core/error.hpp"

namespace mg {

PrintWidthText read_print_width(const std::string& text) {
  if (text == "column") return {kColumnWidth_cm, ""};
  if (text == "page") return {kPageWidth_cm, ""};
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  if (end == text.c_str()) return {0, "expected column, page or a width such as 12cm or 3.35in"};
  const std::string unit(end);
  const double per_unit_cm = unit == "cm" ? 1.0 : unit == "mm" ? 0.1 : unit == "in" ? kCmPerInch : 0.0;
  if (per_unit_cm == 0) return {0, "give the unit: cm, mm or in (e.g. 8.5cm)"};
  const double cm = value * per_unit_cm;
  if (!std::isfinite(cm) || cm < kMinPrintWidth_cm || cm > kMaxPrintWidth_cm) return {0, "must be between 1 and 50 cm"};
  return {cm, ""};
}

double parse_print_width_cm(const std::string& text, const std::string& option) {
  const PrintWidthText w = read_print_width(text);
  if (!w.problem.empty()) throw InputError(option + " " + excerpt(one_line(text)) + ": " + w.problem);
  return w.cm;
}

}  // namespace mg
