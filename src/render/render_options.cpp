#include "render/render_options.hpp"

#include <string>

#include "core/error.hpp"

namespace mg::render {

ColorMode parse_color_mode(std::string_view name) {
  if (name == "type") return ColorMode::Type;
  if (name == "cluster") return ColorMode::Cluster;
  if (name == "degree") return ColorMode::Degree;
  throw InputError("unknown colour mode '" + std::string(name) + "' (expected type, cluster or degree)");
}

std::string_view color_mode_name(ColorMode m) {
  switch (m) {
    case ColorMode::Cluster: return "cluster";
    case ColorMode::Degree: return "degree";
    default: return "type";
  }
}

}  // namespace mg::render
