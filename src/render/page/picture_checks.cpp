#include "render/page/picture_checks.hpp"

#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>

#include "core/error.hpp"
#include "core/print_width.hpp"
#include "render/page/picture_file.hpp"

namespace mg::render {

void check_output_extension(const std::filesystem::path& out, const std::string& extension, const std::string& option) {
  std::string ext = out.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  if (ext != extension)
    throw InputError(option + " " + out.string() + ": the file name must end in " + extension + " (the only format written)");
}

namespace {
// "--out .png" names a hidden file with no extension, not a PNG: say so rather than that
// the name does not end in .png.
void check_named(const std::filesystem::path& out, const std::string& option) {
  if (out.empty()) throw InputError(option + ": empty path");
  const std::string name = out.filename().string();
  if (!name.empty() && name.front() == '.' && out.extension().empty() && name.find('.', 1) == std::string::npos)
    throw InputError(option + " " + out.string() + ": no file name before the extension " + name);
}

// The checks of check_output_path that do not depend on the format.
void check_output_location(const std::filesystem::path& out, const std::string& option) {
  if (std::filesystem::is_directory(out))
    throw InputError(option + " " + out.string() + ": is a folder, expected a file name");
  const auto dir = out.parent_path().empty() ? std::filesystem::path(".") : out.parent_path();
  if (!std::filesystem::is_directory(dir))
    throw InputError(option + " " + out.string() + ": folder " + dir.string() + " does not exist");
  if (::access(dir.c_str(), W_OK) != 0)
    throw InputError(option + " " + out.string() + ": folder " + dir.string() + " is not writable");
}
}  // namespace

void check_output_path(const std::filesystem::path& out, const std::string& extension, const std::string& option) {
  check_named(out, option);
  check_output_extension(out, extension, option);
  check_output_location(out, option);
}

void check_picture_output(const std::filesystem::path& out, const std::string& option) {
  check_named(out, option);
  if (!picture_format(out))
    throw InputError(option + " " + out.string() + ": the file name must end in .png, .svg or .pdf");
  check_output_location(out, option);
}

std::pair<int, int> parse_size(const std::string& text) {
  int w = 0, h = 0;
  char x = 0, extra = 0;
  if (std::sscanf(text.c_str(), "%d%c%d%c", &w, &x, &h, &extra) != 3 || (x != 'x' && x != 'X') ||
      w < 16 || h < 16 || w > 16384 || h > 16384)
    throw InputError("--size '" + text + "': expected WxH with 16 <= W, H <= 16384, e.g. 1920x1080");
  return {w, h};
}

std::pair<int, int> print_canvas_size(const std::string& width_text, double width_cm, double dpi, double aspect) {
  const double w = std::round(width_cm / kCmPerInch * dpi), h = std::round(w * aspect);
  if (w < 16 || h < 16 || w > 16384 || h > 16384) {
    char buf[160];
    std::snprintf(buf, sizeof buf, "%.0fx%.0f px at %g dpi; a picture is 16 to 16384 px a side (change --dpi)", w, h, dpi);
    throw InputError("--width " + excerpt(width_text) + ": " + buf);
  }
  return {static_cast<int>(w), static_cast<int>(h)};
}

double print_resolution(const std::string& size_text, int width_px, const std::string& width_text, double width_cm) {
  const double dpi = width_px / (width_cm / kCmPerInch);
  if (dpi < kPtPerInch) {
    char buf[200];
    std::snprintf(buf, sizeof buf, "%.0f dpi at --width %s; must be >= 72 dpi, where 7-pt text is 7 px (a larger size)",
                  dpi, excerpt(width_text).c_str());
    throw InputError("--size '" + size_text + "': " + buf);
  }
  return dpi;
}

void check_msaa(int msaa) {
  if (msaa != 1 && msaa != 2 && msaa != 4 && msaa != 8 && msaa != 16)
    throw InputError("--msaa " + std::to_string(msaa) + ": expected 1, 2, 4, 8 or 16 samples per pixel");
}

}  // namespace mg::render
