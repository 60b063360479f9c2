#include "render/gl/shader_source.hpp"

#include <stdexcept>

#include "core/embedded.hpp"
#include "core/error.hpp"

namespace mg::render {

std::string shader_source(const std::string& name, const std::vector<std::string>& defines) {
  std::string src = kGlslVersionLine;
  for (const std::string& d : defines)
    src += "#define " + d + (d.find(' ') == std::string::npos ? " 1\n" : "\n");
  src += "#line 1\n";
  try {
    src += mg::embedded::file(name);
  } catch (const std::out_of_range&) {
    throw RuntimeFailure("shader " + name + " was not embedded in this build (shaders/" + name + ")");
  }
  return src;
}

}  // namespace mg::render
