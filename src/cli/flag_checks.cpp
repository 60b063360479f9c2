#include "cli/flag_checks.hpp"

#include <cmath>
#include <cstdint>
#include <string>

#include "core/error.hpp"
#include "core/number_text.hpp"
#include "run/scene_source.hpp"

namespace mg::cli {

CLI::Validator finite_range(double lo, double hi) {
  const std::string range = short_number_text(lo) + " to " + short_number_text(hi);
  return CLI::Validator(
      [lo, hi, range](std::string& text) -> std::string {
        double v = 0;
        try {
          std::size_t used = 0;
          v = std::stod(text, &used);
          if (used != text.size()) return "Value " + text + " is not a number";
        } catch (const std::out_of_range&) {  // 1e400: a number, beyond a double (echoed as typed, not as inf)
          return "Value " + text + " not a finite number in range " + range;
        } catch (const std::exception&) {
          return "Value " + text + " is not a number";
        }
        if (!std::isfinite(v) || v < lo || v > hi) return "Value " + text + " not a finite number in range " + range;
        return std::string();
      },
      "FLOAT in [" + range + "]");
}

CLI::Validator non_empty_path() {
  return CLI::Validator([](std::string& text) { return text.empty() ? std::string("empty path") : std::string(); },
                        "PATH");
}

CLI::Validator one_line_text() {
  return CLI::Validator(
      [](std::string& text) {
        return has_control_character(text) ? std::string("holds a control character (one line of text)") : std::string();
      },
      "TEXT");
}

CLI::Validator seed_check() {
  return CLI::Validator(
      [](std::string& text) -> std::string { return run::seed_problem(text); },
      "SEED in [0 - 2^62]");
}

CLI::Option* add_dpi_option(CLI::App* cmd, double& dpi) {
  return cmd->add_option("--dpi", dpi, "Resolution: PNG pHYs; the PDF/SVG page is the pixel size at this DPI")
      ->check(finite_range(10, 10000));
}

CLI::Option* add_print_width_option(CLI::App* cmd, std::string& width) {
  return cmd->add_option("--width", width,
                         "Printed width: column (8.5 cm), page (17.5 cm) or a length such as 12cm or 3.35in; text is at "
                         "least 7 pt and lines 0.5 pt at that width, PDF and SVG carry it, PNG is it at --dpi (300)");
}

}  // namespace mg::cli
